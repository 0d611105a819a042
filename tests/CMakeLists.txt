# One GoogleTest binary; ctest sees each test on its own (gtest_discover_tests).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(vkpeople_tests test_main.cpp test_support.cpp equivalence_support.cpp equivalence_harness.cpp
  rdsf_search_support.cpp
  assignment_test.cpp
  background_equivalence_test.cpp
  background_model_test.cpp
  background_sim_eval_test.cpp
  bad_input_cli_test.cpp
  block_match_equivalence_test.cpp
  camera_file_test.cpp
  census_transform_equivalence_test.cpp
  cli_test.cpp
  colour_tracker_test.cpp
  copy_buffer_equivalence_test.cpp
  depth_png_test.cpp
  depth_quantize_equivalence_test.cpp
  detect_cli_test.cpp
  detections_file_test.cpp
  disparity_cli_test.cpp
  disparity_lr_check_equivalence_test.cpp
  disparity_metric_test.cpp
  disparity_to_depth_equivalence_test.cpp
  equivalence_harness_test.cpp
  eval_cli_test.cpp
  evaluation_test.cpp
  floor_plane_test.cpp
  frame_loader_test.cpp
  geometry_test.cpp
  ground_cli_test.cpp
  hota_test.cpp
  image_file_test.cpp
  integral_histogram_equivalence_test.cpp
  intrinsics_recovery_test.cpp
  kalman_tracker_test.cpp
  kernel_suites_test.cpp
  mask_despeckle_equivalence_test.cpp
  mask_morphology_equivalence_test.cpp
  pcd_reader_test.cpp
  plan_view_density_equivalence_test.cpp
  depth_slices_equivalence_test.cpp
  template_asc_test.cpp
  template_cli_test.cpp
  template_kernels_equivalence_test.cpp
  thermal_filter_equivalence_test.cpp
  thermal_people_test.cpp
  thermal_fusion_test.cpp
  stereo_segments_test.cpp
  stereo_segments_equivalence_test.cpp
  stereo_segments_sim_test.cpp
  stereo_thermal_sim_test.cpp
  stereo_thermal_calibration_test.cpp
  calibrate_cli_test.cpp
  slices_test.cpp
  slices_train_test.cpp
  planview_test.cpp
  planview_train_test.cpp
  public_api_test.cpp
  rdsf_detector_test.cpp
  five_people_robustness_test.cpp
  rdsf_merge_test.cpp
  rdsf_model_test.cpp
  rdsf_bin_weights_equivalence_test.cpp
  rdsf_pair_bins_equivalence_test.cpp
  rdsf_pair_search_test.cpp
  rdsf_score_equivalence_test.cpp
  rdsf_train_boost_test.cpp
  rdsf_train_cascade_test.cpp
  rdsf_train_end_to_end_test.cpp
  rdsf_train_features_test.cpp
  rdsf_train_samples_test.cpp
  recorded_truth_test.cpp
  rect_histogram_equivalence_test.cpp
  scale_adaptive_filter_equivalence_test.cpp
  scheduler_test.cpp
  device_fault_test.cpp
  sgm_accuracy_test.cpp
  sgm_cli_test.cpp
  sgm_equivalence_test.cpp
  shader_interface_test.cpp
  sim_dataset_test.cpp
  sim_geometry_test.cpp
  sim_moving_cameras_test.cpp
  sim_noise_test.cpp
  sim_truth_test.cpp
  stereo_bm_accuracy_test.cpp
  stereo_middlebury_equivalence_test.cpp
  stereo_prefilter_equivalence_test.cpp
  stereo_unseen_pairs_test.cpp
  subtraction_stereo_test.cpp
  thread_pool_test.cpp
  track_cli_test.cpp
  tracking_evaluation_test.cpp
  vulkan_runtime_test.cpp
  yd_histogram_equivalence_test.cpp
  yd_mounds_test.cpp
  yd_params_test.cpp
)
target_link_libraries(vkpeople_tests PRIVATE vkpeople_lib vkp_scheduler vkp_tracking vkp_sim vkp_train vkp_eval GTest::gtest liblzf::liblzf opencv_calib3d)
target_compile_definitions(vkpeople_tests PRIVATE
  VKP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VKP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  VKP_BINARY_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(vkpeople_tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600)
add_dependencies(vkpeople_tests vkpeople)  # the CLI tests run the built binary

# The runtime library alone, through the public headers: proves it links without the
# simulator, the trainers and the evaluator (cmake/RuntimeDependencies.cmake checks the same
# at configure time).
add_executable(vkpeople_runtime_tests runtime_only_test.cpp)
target_link_libraries(vkpeople_runtime_tests PRIVATE vkpeople::vkpeople GTest::gtest_main)
target_compile_definitions(vkpeople_runtime_tests PRIVATE VKP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(vkpeople_runtime_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
