%YAML:1.0
---
# walking plane frame: X along the board's rows toward the image's right (levelled onto the floor line if levelling_tilt_deg is set), Y up, Z toward the camera, origin at board corner 0; rvec/tvec map plane coordinates (mm) to camera coordinates (mm)
image_width: 1280
image_height: 720
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1.0468354968966471e+03, 0., 6.4407343703311346e+02, 0.,
       1.0443091719874867e+03, 3.6526286772669761e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -1.4187736171008752e-01, 5.9388665841020004e-02,
       -4.8232189178815978e-04, 1.0549108412071506e-03,
       1.9350826603467174e-02 ]
rvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -2.9748262823834986e+00, -1.9962708009836977e-04,
       -2.7317604858670365e-03 ]
tvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -9.1520806489814760e+01, -8.8380382827278396e+01,
       5.1092411641676671e+02 ]
origin_in_camera_mm: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -9.1520806489814760e+01, -8.8380382827278396e+01,
       5.1092411641676671e+02 ]
x_axis_in_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 9.9999831623425195e-01, -1.9150404544507913e-05,
       1.8349828127588834e-03 ]
y_axis_in_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 2.8571008841702007e-04, -9.8612688643410684e-01,
       -1.6599301859270993e-01 ]
z_axis_in_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 1.8127047212636313e-03, 1.6599326337245246e-01,
       -9.8612522055596830e-01 ]
board_rvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 1.6676513375020061e-01, -1.8323260102477304e-03,
       1.3389969329538569e-04 ]
board_tvec_mm: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -1.1151505861273145e+02, -1.0810253754786963e+02,
       5.0756755638865735e+02 ]
reprojection_error: 8.0611233008951969e-02
max_reprojection_error: 1.2839557902163259e-01
corners: 54
board: "checkerboard:9x6:20"
image: "sample_videos/dove_moderate/plane_board.jpg"
levelling_tilt_deg: 0.
levelling_floor_shift_mm: 0.
scale_relative_sd: 7.7608947834133452e-05
