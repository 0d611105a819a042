%YAML:1.0
---
image_width: 4
image_height: 3
camera_matrix: !!opencv-matrix
   rows: 20000
   cols: 20000
   dt: d
   data: [ 3.5, 0., 1.5, 0., 3.5, 1., 0., 0., 1. ]
