# End-to-end test scene: the bird-leg robot walking briskly left to right (520 mm strides at
# 1.6 Hz, 60 % contact) seen by a camera from higher up, with a fast 2 ms shutter.
name: robot_brisk
subject:
  file: @PIPELINES@/robot.yaml
  style: robot
  trunk_half_width_mm: 60
gait:
  stride_length_mm: 520
  stride_frequency_hz: 1.6
  duty_factor: 0.60
  strides: 2
  direction: right
  start_x_mm: -640
  posture: {hip_height_mm: 255, clearance_mm: 35, hip_bob_mm: 5, hip_surge_mm: 4}
camera:
  width_px: 1280
  height_px: 720
  fps: 60
  fx: 980
  fy: 981
  cx: 645.0
  cy: 356.0
  distortion: [-0.06, 0.02, 0.0002, -0.0004, 0.0]
  position_mm: [0, 330, 1200]
  look_at_mm: [0, 190, 0]
  roll_deg: 0.4
imaging:
  seed: 53
  noise_sd: 2.0
  exposure_ms: 2
  blur_subframes: 3
  supersample: 6
calibration:
  board: checkerboard:9x6:45
  views: 10
  plane_board_corner0_mm: [-220, 400]
