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
   : "checkerboard:9x6:20"
nframes: 12
views_used: 12
flags: 0
fix_aspect_ratio: 0
zero_tangential: 0
fix_k3: 0
camera_matrix: !!opencv-matrix
   rows: 6
   cols: 3
   dt: d
   data: [ 1.1498297012494534e+03, 0., 6.5209920868409097e+02, 0.,
       1.1499463593744497e+03, 3.5530195882059172e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: 8.3999999999999997e-01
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
dropped_on/view_00.jpg"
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
