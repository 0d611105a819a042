# One compute shader per kernel; the file name is the kernel's name everywhere
# (kernels_cpu/<name>.cpp, tests/, bench/) and, without .comp, its ShaderId enumerator.
vkp_embed_shaders(vkp_shaders
  copy_buffer.comp
  depth_quantize.comp
  integral_histogram_rows.comp
  integral_histogram_cols.comp
  rect_histogram.comp
  rdsf_score.comp
  rdsf_pair_bins.comp
  rdsf_bin_weights.comp
  background_classify.comp
  background_update.comp
  mask_morphology.comp
  mask_despeckle.comp
  census_transform.comp
  sgm_cost.comp
  sgm_aggregate.comp
  sgm_select.comp
  yd_histogram.comp
  scale_adaptive_filter_depth.comp
  scale_adaptive_filter_columns.comp
  stereo_prefilter.comp
  block_match.comp
  disparity_lr_check.comp
  disparity_to_depth.comp
)
