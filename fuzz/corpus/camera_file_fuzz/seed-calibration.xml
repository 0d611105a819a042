<?xml version="1.0"?>
<opencv_storage>
<image_width>4</image_width>
<image_height>3</image_height>
<camera_matrix type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    3.5000000000000000e+00 0. 1.5000000000000000e+00 0.
    3.5000000000000000e+00 1. 0. 0. 1.</data></camera_matrix>
<distortion_coefficients type_id="opencv-matrix">
  <rows>1</rows>
  <cols>5</cols>
  <dt>d</dt>
  <data>
    0. 0. 0. 0. 0.</data></distortion_coefficients>
</opencv_storage>
