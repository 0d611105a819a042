# The Vulkan runtime and backend, and backend creation: with vkp_engine, vkp_kernels_cpu and
# vkp_shaders the runtime a robot program links.
add_library(vkp_vulkan STATIC
  backend_factory.cpp
  model_paths.cpp
  vulkan/buffer.cpp
  vulkan/command_recorder.cpp
  vulkan/compute_pipeline.cpp
  vulkan/device.cpp
  vulkan/instance.cpp
  vulkan/memory_allocator.cpp
  vulkan/pipeline_cache.cpp
  vulkan/spirv_reflect.cpp
  vulkan/timestamp_queries.cpp
  vulkan/fault_injection.cpp
  vulkan/vk_check.cpp
  vulkan_backend.cpp
  vulkan_backend_background.cpp
  vulkan_backend_stereo_bm.cpp
  vulkan_backend_stereo_sgm.cpp
  vulkan_backend_yd.cpp
  vulkan_backend_plan_view.cpp
  vulkan_backend_slices.cpp
  vulkan_backend_template.cpp
  vulkan_backend_thermal.cpp
  vulkan_backend_segments.cpp
  vulkan_backend_rdsf_search.cpp
  vulkan_options.cpp
)
target_link_libraries(vkp_vulkan PUBLIC vkp_engine vkp_kernels_cpu vkp_shaders Vulkan::Vulkan)

# People tracking on the floor plane: beside the runtime, which does not know it.
add_library(vkp_tracking STATIC
  tracking/colour_tracker.cpp
  tracking/depth_occlusion.cpp
  tracking/fusion.cpp
  tracking/greedy_tracker.cpp
  tracking/hue_histogram.cpp
  tracking/kalman_cv.cpp
  tracking/kalman_tracker.cpp
  tracking/mot_csv.cpp
  tracking/people_tracker.cpp
  tracking/track_frame.cpp
)
target_link_libraries(vkp_tracking PUBLIC vkp_engine)

# The scheduler: streams through detectors on one device, fused and tracked.
add_library(vkp_scheduler STATIC
  scheduler/process_usage.cpp
  scheduler/scheduler.cpp
  scheduler/stage_telemetry.cpp
  scheduler/stream_run.cpp
)
target_link_libraries(vkp_scheduler PUBLIC vkp_tracking vkpeople_lib)

add_executable(vkpeople
  cli/commands.cpp
  cli/depth_drawing.cpp
  cli/detect_command.cpp
  cli/disparity_command.cpp
  cli/eval_command.cpp
  cli/eval_report.cpp
  cli/ground_command.cpp
  cli/histogram_command.cpp
  cli/info_command.cpp
  cli/main.cpp
  cli/perturb_command.cpp
  cli/pr_curve_plot.cpp
  cli/run_command.cpp
  cli/simulate_command.cpp
  cli/track_command.cpp
  cli/tracking_options.cpp
  cli/train_command.cpp
  cli/train_outputs.cpp
  cli/train_planview.cpp
  cli/stereo_source.cpp
  cli/train_slices.cpp
  cli/train_template.cpp
  cli/train_thermal.cpp
  cli/calibrate_command.cpp
  cli/thermal_command.cpp
  cli/thermal_folds.cpp
  cli/written_outputs.cpp
)
target_link_libraries(vkpeople PRIVATE vkpeople_lib vkp_scheduler vkp_tracking vkp_sim vkp_train vkp_eval CLI11::CLI11 opencv_imgproc opencv_imgcodecs)
