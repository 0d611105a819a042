# The runtime library: what a robot program needs at run time (frames, geometry, the floor, the
# kernels' contract, detectors, stereo, io). It knows nothing of the simulator, the trainers or
# the evaluator (sim/, train/, eval/), nor of Vulkan (host/).
add_library(vkp_engine STATIC
  background/background_model.cpp
  background/background_params.cpp
  background/blob_filter.cpp
  core/assignment.cpp
  core/detections.cpp
  core/error.cpp
  core/log.cpp
  core/timing_stats.cpp
  floor/depth_samples.cpp
  floor/floor_plane_estimator.cpp
  floor/floor_tracker.cpp
  floor/plane_band.cpp
  geometry/camera.cpp
  geometry/floor_plane.cpp
  geometry/focal_length_check.cpp
  geometry/intrinsics_recovery.cpp
  geometry/projection.cpp
  histograms/depth_histograms.cpp
  io/camera_file.cpp
  io/camera_text_check.cpp
  io/dataset.cpp
  io/depth_png.cpp
  io/file_io.cpp
  io/frame_loader.cpp
  io/frame_source.cpp
  io/image_check.cpp
  io/image_file.cpp
  io/jpeg_check.cpp
  io/json_text.cpp
  io/pcd_header.cpp
  io/pcd_reader.cpp
  io/pcd_writer.cpp
  io/png_check.cpp
  io/pnm_check.cpp
  io/printable_text.cpp
  io/sensor_images.cpp
  kernels/backend.cpp
  kernels/backend_background.cpp
  kernels/backend_stereo_bm.cpp
  kernels/backend_stereo_sgm.cpp
  kernels/backend_yd.cpp
  kernels/backend_rdsf_search.cpp
  kernels/block_matching.cpp
  kernels/depth_binning.cpp
  kernels/integral_histogram.cpp
  kernels/yd_plane_layout.cpp
  kernels/backend_plan_view.cpp
  kernels/plan_view_layout.cpp
  planview/density_blobs.cpp
  planview/fourier_descriptors.cpp
  planview/planview_detector.cpp
  planview/planview_model.cpp
  planview/plan_view_params.cpp
  planview/silhouette.cpp
  rdsf/mean_shift.cpp
  rdsf/rdsf_detector.cpp
  rdsf/rdsf_model.cpp
  rdsf/rdsf_rectangles.cpp
  rdsf/rdsf_window.cpp
  rdsf/vote_position.cpp
  stereo/block_matcher.cpp
  stereo/sgm_matcher.cpp
  stereo/stereo_depth.cpp
  stereo/stereo_image.cpp
  stereo/subtraction_stereo.cpp
  stereo/yd_mounds.cpp
  stereo/yd_params.cpp
  stereo/yd_plane.cpp
)
target_include_directories(vkp_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(vkp_engine PUBLIC opencv_core opencv_imgcodecs opencv_imgproc Eigen3::Eigen nlohmann_json::nlohmann_json
                                  PRIVATE liblzf::liblzf PNG::PNG JPEG::JPEG)
