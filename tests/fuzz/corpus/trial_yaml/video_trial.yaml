# A video trial on a belt of known speed, a frame range and notes.
subject: subject.yaml
camera: camera.yaml
plane: plane.yaml
video: clip.mp4
treadmill: {belt_speed_mm_s: 480}
incline_deg: 5
frames: [10, 250]
notes: "walkway, indoor light"
