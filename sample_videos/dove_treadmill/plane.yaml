%YAML:1.0
---
# walking plane frame: X along the board's rows toward the image's right (levelled onto the floor line if levelling_tilt_deg is set), Y up, Z toward the camera, origin at board corner 0; rvec/tvec map plane coordinates (mm) to camera coordinates (mm)
image_width: 1280
image_height: 720
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1.1495835993765436e+03, 0., 6.4815160091432426e+02, 0.,
       1.1495164468489313e+03, 3.5772742827834020e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -1.0790398337280063e-01, 4.2847985834292564e-02,
       3.5740233431419741e-04, -3.2928281250734604e-04,
       8.6297885476679711e-03 ]
rvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -3.0983896759806688e+00, 1.3622677512372264e-02,
       -3.8843514925054987e-04 ]
tvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -8.5715033045354431e+01, -7.3869920526991905e+01,
       4.5703524038479520e+02 ]
origin_in_camera_mm: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -8.5715033045354431e+01, -7.3869920526991905e+01,
       4.5703524038479520e+02 ]
x_axis_in_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 9.9996132547042349e-01, -8.7945358155202061e-03,
       6.0854115912815889e-05 ]
y_axis_in_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -8.7837143608225400e-03, -9.9902954741189354e-01,
       -4.3160279888050518e-02 ]
z_axis_in_camera: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 4.4036968716186801e-04, 4.3158076159357593e-02,
       -9.9906815910465374e-01 ]
board_rvec: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ 4.3173145209828852e-02, -2.5069300463601913e-04,
       -8.7919694274660922e-03 ]
board_tvec_mm: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -1.0588993384197936e+02, -9.3674620758919360e+01,
       4.5617081770471594e+02 ]
reprojection_error: 8.0674850993234709e-02
max_reprojection_error: 1.2946448684310324e-01
corners: 54
board: "checkerboard:9x6:20"
image: "sample_videos/dove_treadmill/plane_board.jpg"
levelling_tilt_deg: 0.
levelling_floor_shift_mm: 0.
scale_relative_sd: 6.7504960942787727e-05
