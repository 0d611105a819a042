# One compute shader per kernel; the file name is the kernel's name everywhere
# (kernels_cpu/<name>.cpp, tests/, bench/).
vkp_embed_shaders(vkp_shaders
  copy_buffer.comp
  depth_quantize.comp
  integral_histogram_rows.comp
  integral_histogram_cols.comp
  rect_histogram.comp
  rdsf_score.comp
)
