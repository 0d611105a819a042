%YAML:1.0
# a hand-written camera
fx: 3.5
fy: 3.5
cx: 1.5
cy: 1
width: 4
height: 3
stereo:
  baseline: 0.1
distortion: [0, 0, 0, 0, 0]
