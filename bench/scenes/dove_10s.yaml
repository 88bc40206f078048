# The speed bench's long clip (bench/speed.sh): 10 s of a dove walking slowly past a camera
# far enough back to keep ten short strides in view, 1280×720 at 60 fps (600 frames). The
# bench re-encodes it with sensor noise at CRF 18 (~20 Mbit/s, like a real camera's file).
name: dove_10s
subject:
  file: ../../pipelines/dove.yaml
  style: bird
gait:
  stride_length_mm: 80
  stride_frequency_hz: 1.0
  duty_factor: 0.7
  strides: 10
  direction: right
  start_x_mm: -430
  posture: {hip_height_mm: 100, clearance_mm: 12}
camera:
  width_px: 1280
  height_px: 720
  fps: 60
  fx: 1150
  fy: 1150
  cx: 652.5
  cy: 355.0
  distortion: [-0.12, 0.06, 0.0006, -0.0004, 0.0]
  position_mm: [0, 95, 900]
  look_at_mm: [0, 75, 0]
  roll_deg: 0.8
imaging:
  seed: 14
  noise_sd: 2.0
  exposure_ms: 4
  blur_subframes: 2
  supersample: 2
calibration:
  board: checkerboard:9x6:20
  views: 12
  plane_board_corner0_mm: [-85, 150]
