# Which DLTdv point is which marker of pipelines/dove.yaml, and what the xypts file lacks.
format: dltdv
fps: 60
camera: 1
y_origin: top      # DLTdv8
markers:
  hip_L: 1
  knee_L: 2
  ankle_L: 3
