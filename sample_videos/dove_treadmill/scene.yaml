# A dove walking on a treadmill: the belt runs at 480 mm/s (the issue's example) and the bird
# walks at the belt's speed relative to it (200 mm strides at 2.4 Hz, 63 % contact), so it
# stays in view while every stance foot rides the belt backward. 60 fps, 1280×720, real lens
# distortion, 6.25 s (15 strides). Regenerate with:
#   gaitkit synth --scene sample_videos/dove_treadmill/scene.yaml -o sample_videos/dove_treadmill --force
name: dove_treadmill
subject:
  file: ../../pipelines/dove.yaml
  style: bird
gait:
  stride_length_mm: 200
  stride_frequency_hz: 2.4
  duty_factor: 0.63
  strides: 15
  direction: right
  start_x_mm: -40
  posture: {hip_height_mm: 100, clearance_mm: 14}
  treadmill: {belt_speed_mm_s: 480}
camera:
  width_px: 1280
  height_px: 720
  fps: 60
  fx: 1150
  fy: 1150
  cx: 648.0
  cy: 358.5
  distortion: [-0.11, 0.05, 0.0004, -0.0003, 0.0]
  position_mm: [0, 95, 460]
  look_at_mm: [0, 75, 0]
  roll_deg: 0.5
imaging:
  seed: 13
  noise_sd: 2.0
  exposure_ms: 4
  blur_subframes: 3
  supersample: 3
calibration:
  board: checkerboard:9x6:20
  views: 12
  plane_board_corner0_mm: [-85, 150]
