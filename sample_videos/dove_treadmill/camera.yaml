%YAML:1.0
---
calibration_time: "2026-12-15T08:00:17Z"
image_width: 1280
image_height: 720
board: "checkerboard:9x6:20"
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
   data: [ 1.1495835993765436e+03, 0., 6.4815160091432426e+02, 0.,
       1.1495164468489313e+03, 3.5772742827834020e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -1.0790398337280063e-01, 4.2847985834292564e-02,
       3.5740233431419741e-04, -3.2928281250734604e-04,
       8.6297885476679711e-03 ]
# standard deviations: fx, fy, cx, cy (px), k1, k2, p1, p2, k3
intrinsics_std_dev: !!opencv-matrix
   rows: 9
   cols: 1
   dt: d
   data: [ 1.4524520651727628e+00, 1.3465388774983020e+00,
       1.9163636414954388e+00, 1.5404647929719637e+00,
       3.5990605474322157e-03, 1.9503100734771722e-02,
       3.7886570569014357e-04, 4.8512516808786138e-04,
       3.3924019982144137e-02 ]
avg_reprojection_error: 6.1073203634475576e-02
per_view_reprojection_errors: !!opencv-matrix
   rows: 12
   cols: 1
   dt: d
   data: [ 8.2328460011795751e-02, 6.8042981813677225e-02,
       4.6855778119775926e-02, 6.0905694244529442e-02,
       6.2611661767935922e-02, 3.9952742143844949e-02,
       7.4894040170382092e-02, 4.0037079255432401e-02,
       7.3098423868471388e-02, 4.9426877186779093e-02,
       5.6952001579688230e-02, 6.0728833206158239e-02 ]
image_coverage: 7.7000000000000002e-01
views:
   - "sample_videos/dove_treadmill/calibration/view_00.jpg"
   - "sample_videos/dove_treadmill/calibration/view_01.jpg"
   - "sample_videos/dove_treadmill/calibration/view_02.jpg"
   - "sample_videos/dove_treadmill/calibration/view_03.jpg"
   - "sample_videos/dove_treadmill/calibration/view_04.jpg"
   - "sample_videos/dove_treadmill/calibration/view_05.jpg"
   - "sample_videos/dove_treadmill/calibration/view_06.jpg"
   - "sample_videos/dove_treadmill/calibration/view_07.jpg"
   - "sample_videos/dove_treadmill/calibration/view_08.jpg"
   - "sample_videos/dove_treadmill/calibration/view_09.jpg"
   - "sample_videos/dove_treadmill/calibration/view_10.jpg"
   - "sample_videos/dove_treadmill/calibration/view_11.jpg"
dropped_views:
   []
