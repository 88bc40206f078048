%YAML:1.0
---
calibration_time: "2026-12-13T14:34:58Z"
image_width: 1280
image_height: 720
board: "checkerboard:9x6:45"
nframes: 12
views_used: 12
flags: 0
fix_aspect_ratio: 0
zero_tangential: 0
fix_k3: 0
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
# standard deviations: fx, fy, cx, cy (px), k1, k2, p1, p2, k3
intrinsics_std_dev: !!opencv-matrix
   rows: 9
   cols: 1
   dt: d
   data: [ 1.5340564116448148e+00, 1.4248568069850536e+00,
       1.4732243367449549e+00, 1.3540234645440816e+00,
       2.9517060552428096e-03, 1.2313534725569770e-02,
       3.9293352357841526e-04, 5.3201928985097493e-04,
       1.6700867053473869e-02 ]
avg_reprojection_error: 6.6730663845123009e-02
per_view_reprojection_errors: !!opencv-matrix
   rows: 12
   cols: 1
   dt: d
   data: [ 7.3084325203128450e-02, 6.8919213089771517e-02,
       5.2936778134279071e-02, 6.4285743368152501e-02,
       3.8863083431914455e-02, 7.8188374481561351e-02,
       6.2244773396093009e-02, 6.4027232350289565e-02,
       5.9557953134767014e-02, 5.2144210430953027e-02,
       4.8979670274309134e-02, 1.1021254985191774e-01 ]
image_coverage: 7.9000000000000004e-01
views:
   - "sample_videos/robot_walk/calibration/view_00.jpg"
   - "sample_videos/robot_walk/calibration/view_01.jpg"
   - "sample_videos/robot_walk/calibration/view_02.jpg"
   - "sample_videos/robot_walk/calibration/view_03.jpg"
   - "sample_videos/robot_walk/calibration/view_04.jpg"
   - "sample_videos/robot_walk/calibration/view_05.jpg"
   - "sample_videos/robot_walk/calibration/view_06.jpg"
   - "sample_videos/robot_walk/calibration/view_07.jpg"
   - "sample_videos/robot_walk/calibration/view_08.jpg"
   - "sample_videos/robot_walk/calibration/view_09.jpg"
   - "sample_videos/robot_walk/calibration/view_10.jpg"
   - "sample_videos/robot_walk/calibration/view_11.jpg"
dropped_views:
   []
