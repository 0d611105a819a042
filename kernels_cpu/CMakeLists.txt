# The CPU reference of every kernel and the CpuBackend that runs them.
add_library(vkp_kernels_cpu STATIC
  background_classify.cpp
  background_update.cpp
  block_match.cpp
  census_transform.cpp
  cpu_backend.cpp
  cpu_backend_background.cpp
  cpu_backend_stereo_bm.cpp
  cpu_backend_stereo_sgm.cpp
  cpu_backend_yd.cpp
  cpu_backend_plan_view.cpp
  cpu_backend_slices.cpp
  cpu_backend_template.cpp
  cpu_backend_thermal.cpp
  cpu_backend_segments.cpp
  disparity_floor_cut.cpp
  disparity_segment_cut.cpp
  edge_gradients.cpp
  integral_image.cpp
  template_scores.cpp
  thermal_filter.cpp
  cpu_backend_rdsf_search.cpp
  depth_quantize.cpp
  depth_slice_codes.cpp
  disparity_lr_check.cpp
  disparity_to_depth.cpp
  integral_histogram.cpp
  mask_despeckle.cpp
  mask_morphology.cpp
  plan_view_density.cpp
  rdsf_bin_weights.cpp
  rdsf_pair_bins.cpp
  rdsf_score.cpp
  rect_histogram.cpp
  scale_adaptive_filter.cpp
  sgm_aggregate.cpp
  sgm_cost.cpp
  sgm_select.cpp
  slice_histogram.cpp
  slice_masks.cpp
  stereo_prefilter.cpp
  thread_pool.cpp
  yd_histogram.cpp
)
# sqrt without errno: the same IEEE results (the arguments are never negative), and the
# Bhattacharyya loop's square roots vectorise.
set_source_files_properties(rdsf_score.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
find_package(Threads REQUIRED)
target_link_libraries(vkp_kernels_cpu PUBLIC vkp_engine Threads::Threads)
