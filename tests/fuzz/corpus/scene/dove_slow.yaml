# The dove's slow walk of Table 7 (182 mm strides at 2.27 Hz, 65 % contact), filmed at 60 fps
# and 1280×720 by a slightly tilted camera with real lens distortion. Regenerate with:
#   gaitkit synth --scene sample_videos/dove_slow/scene.yaml -o sample_videos/dove_slow --force
name: dove_slow
subject:
  file: @PIPELINES@/dove.yaml
  style: bird
gait:
  preset: slow
  strides: 3
  direction: right
  start_x_mm: -330
  posture: {hip_height_mm: 100, clearance_mm: 14}
camera:
  width_px: 1280
  height_px: 720
  fps: 60
  fx: 1150
  fy: 1150
  cx: 652.5
  cy: 355.0
  distortion: [-0.12, 0.06, 0.0006, -0.0004, 0.0]
  position_mm: [0, 95, 460]
  look_at_mm: [0, 75, 0]
  roll_deg: 0.8
imaging:
  seed: 11
  noise_sd: 2.0
  exposure_ms: 4
  blur_subframes: 4
  supersample: 4
calibration:
  board: checkerboard:9x6:20
  views: 12
  plane_board_corner0_mm: [-85, 150]
