%YAML:1.0
---
# walking plane frame: X along the board's rows toward the image's right (levelled onto the floor line if levelling_tilt_deg is set), Y up, Z toward the camera, origin at board corner 0; rvec/tvec map plane coordinates (mm) to camera coordinates (mm)
image_width: 1280
image_height: 720
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1.1498297012494534e+03, 0., 6.5209920868409097e+02, 0.,
       1.1499463593744497e+03, 3.5530195882059172e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -1.1747281743314951e-01, 4.8924415983598611e-02,
       6.7454957492403794e-04, -5.2782425362389552e-04,
       1.3518368615156573e-02 ]
rvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -3.0981010749719498e+00, 2.1474561301558254e-02,
       1.5276316316799202e-04 ]
tvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -8.5869694611263583e+01, -7.3865026804913285e+01,
       4.5718258432529569e+02 ]
origin_in_camera_mm: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -8.5869694611263583e+01, -7.3865026804913285e+01,
       4.5718258432529569e+02 ]
x_axis_in_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 9.9990395298788270e-01, -1.3853709604289109e-02,
       -3.9941132459538059e-04 ]
y_axis_in_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -1.3857989837985082e-02, -9.9896158143913016e-01,
       -4.3401784828306499e-02 ]
z_axis_in_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   : [ 2.0227915485669992e-04, 4.3403151254630595e-02,
       -9.9905761873092747e-01 ]
board_rvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 4.3417497664280338e-02, 9.8600216824132851e-05,
       -1.3860647793791550e-02 ]
board_tvec_mm: !!opencv-matrix
   rows: 3
   cols: 0
   dt: d
   data: [ -1.0614493346778093e+02, -9.3567184241610107e+01,
       4.5632253685522147e+02 ]
reprojection_error: 8.1113086673874596e-02
max_reprojection_error: 1.3541246409191676e-01
corners: 54
bïard: "checkerboard:9x6:20"
image: "sample_videos/dove_slow/plane_board.jpg"
levelling_tilt_deg: 0.
levelling_floor_shift_mm: 0.
