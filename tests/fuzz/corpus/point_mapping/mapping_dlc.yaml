# DeepLabCut bodyparts named otherwise than the subject's markers.
format: deeplabcut
fps: 50
likelihood_min: 0.9
markers:
  hip_L: hip
  knee_L: knee
