%YAML:1.0
---
# walking plane frame: X along the board's rows toward the image's right (levelled onto the floor line if levelling_tilt_deg is set), Y up, Z toward the camera, origin at board corner 0; rvec/tvec map plane coordinates (mm) to camera coordinates (mm)
image_width: 1280
image_height: 720
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 9.9838097507715099e+02, 0., 6.3636706185702099e+02, 0.,
       1.0006854050863691e+03, 3.6233628200753787e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -7.7610504711415770e-02, 2.0369544581672974e-02,
       -7.1167826693724820e-05, 5.2418530655887533e-04,
       1.1341424897464262e-02 ]
rvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -3.1149693213948555e+00, -1.3528947018449283e-02,
       -1.2783104723364654e-04 ]
tvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -1.9884665122299961e+02, -1.8204347764813446e+02,
       1.1438588117151508e+03 ]
origin_in_camera_mm: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -1.9884665122299961e+02, -1.8204347764813446e+02,
       1.1438588117151508e+03 ]
x_axis_in_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 9.9996227717326791e-01, 8.6836170710267932e-03,
       1.9754750383514205e-04 ]
y_axis_in_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 8.6857995000623675e-03, -9.9960868228715283e-01,
       -2.6590208408109842e-02 ]
z_axis_in_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -3.3428987657060187e-05, 2.6590921208295343e-02,
       -9.9964639837884528e-01 ]
board_rvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 2.6594033834059280e-02, -8.2069963603949986e-05,
       8.6858412993717649e-03 ]
board_tvec_mm: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -2.4345409271829385e+02, -2.2741663111925254e+02,
       1.1426533626991131e+03 ]
reprojection_error: 8.1459887810008277e-02
max_reprojection_error: 1.2238098284403545e-01
corners: 54
board: "checkerboard:9x6:45"
image: "sample_videos/robot_walk/plane_board.jpg"
levelling_tilt_deg: 0.
levelling_floor_shift_mm: 0.
scale_relative_sd: 9.8389172816446181e-05
