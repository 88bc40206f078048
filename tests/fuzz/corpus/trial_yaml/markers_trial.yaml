subject: subject.yaml
markers: points.csv
mapping: mapping.yaml
camera: camera.yaml
plane: plane.yaml
fps: 60
treadmill: auto
