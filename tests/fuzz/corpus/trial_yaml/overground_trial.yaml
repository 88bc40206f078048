subject: subject.yaml
markers: points.csv
fps: 120.5
treadmill: none
incline_deg: -3.5
