# End-to-end test scene: a robot of another build (tests/data/subjects/robot_other_build.yaml)
# seen from further away than robot_walk, so its tags are 17-27 px across: 2 strides left,
# 960x540 at 50 fps, a 6 ms shutter, noise and CRF 26.
name: robot_other_build
subject:
  file: ../subjects/robot_other_build.yaml
  style: robot
  trunk_half_width_mm: 60
gait:
  stride_length_mm: 430
  stride_frequency_hz: 1.4
  duty_factor: 0.63
  strides: 2
  direction: left
  start_x_mm: 520
  posture: {hip_height_mm: 240, clearance_mm: 30, hip_bob_mm: 4, hip_surge_mm: 3}
camera:
  width_px: 960
  height_px: 540
  fps: 50
  fx: 760
  fy: 760
  cx: 482.0
  cy: 268.0
  distortion: [-0.09, 0.03, 0.0001, 0.0003, 0.0]
  position_mm: [40, 300, 1250]
  look_at_mm: [0, 170, 0]
  roll_deg: -1.2
imaging:
  seed: 77
  noise_sd: 3.0
  exposure_ms: 6
  blur_subframes: 5
  supersample: 3
  crf: 26
calibration:
  board: checkerboard:9x6:45
  views: 8
  plane_board_corner0_mm: [-220, 400]
