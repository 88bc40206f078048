subject: subject.yaml
video: clip.mp4
markers: points.csv
