# How this sample was recorded, for `gaitkit run --trial sample_videos/dove_treadmill/trial.yaml -o OUT`.
# The treadmill is left to the detector (auto); the truth's belt speed is 480 mm/s.
subject: ../../pipelines/dove.yaml
camera: camera.yaml
plane: plane.yaml
video: video.mp4
treadmill: auto
notes: "rendered treadmill, belt 480 mm/s, the bird walking at the belt's speed"
