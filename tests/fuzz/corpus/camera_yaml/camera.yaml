%YAML:1.0
---
calibration_time: "2026-12-13T14:34:29Z"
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
   data: [ 1.1498297012494534e+03, 0., 6.5209920868409097e+02, 0.,
       1.1499463593744497e+03, 3.5530195882059172e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -1.1747281743314951e-01, 4.8924415983598611e-02,
       6.7454957492403794e-04, -5.2782425362389552e-04,
       1.3518368615156573e-02 ]
# standard deviations: fx, fy, cx, cy (px), k1, k2, p1, p2, k3
intrinsics_std_dev: !!opencv-matrix
   rows: 9
   cols: 1
   dt: d
   data: [ 1.3465112989675248e+00, 1.4373908112220637e+00,
       1.8602148256853939e+00, 1.3633869876175007e+00,
       3.0616876710450806e-03, 1.6973459873791907e-02,
       3.1886120400142473e-04, 4.5233860501281279e-04,
       3.1003489399799435e-02 ]
avg_reprojection_error: 5.7304346304502381e-02
per_view_reprojection_errors: !!opencv-matrix
   rows: 12
   cols: 1
   dt: d
   data: [ 4.6637690725343205e-02, 7.8368350995814656e-02,
       3.6752433613529242e-02, 6.5429850335245177e-02,
       4.6433805127451613e-02, 4.6694823291160252e-02,
       4.3658493691174374e-02, 6.5616668808122322e-02,
       6.2715492189794178e-02, 7.8797242318564831e-02,
       4.5843043687769834e-02, 5.1624014270386924e-02 ]
image_coverage: 8.3999999999999997e-01
views:
   - "sample_videos/dove_slow/calibration/view_00.jpg"
   - "sample_videos/dove_slow/calibration/view_01.jpg"
   - "sample_videos/dove_slow/calibration/view_02.jpg"
   - "sample_videos/dove_slow/calibration/view_03.jpg"
   - "sample_videos/dove_slow/calibration/view_04.jpg"
   - "sample_videos/dove_slow/calibration/view_05.jpg"
   - "sample_videos/dove_slow/calibration/view_06.jpg"
   - "sample_videos/dove_slow/calibration/view_07.jpg"
   - "sample_videos/dove_slow/calibration/view_08.jpg"
   - "sample_videos/dove_slow/calibration/view_09.jpg"
   - "sample_videos/dove_slow/calibration/view_10.jpg"
   - "sample_videos/dove_slow/calibration/view_11.jpg"
dropped_views:
   []
