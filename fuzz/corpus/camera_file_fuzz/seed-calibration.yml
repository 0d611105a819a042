%YAML:1.0
---
image_width: 4
image_height: 3
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 3.5000000000000000e+00, 0., 1.5000000000000000e+00, 0.,
       3.5000000000000000e+00, 1., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
