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
  vulkan/vk_check.cpp
  vulkan_backend.cpp
  vulkan_backend_background.cpp
  vulkan_backend_stereo_bm.cpp
  vulkan_backend_stereo_sgm.cpp
  vulkan_backend_yd.cpp
  vulkan_backend_rdsf_search.cpp
  vulkan_options.cpp
)
target_link_libraries(vkp_vulkan PUBLIC vkp_engine vkp_kernels_cpu vkp_shaders Vulkan::Vulkan)

add_executable(vkpeople
  cli/commands.cpp
  cli/detect_command.cpp
  cli/disparity_command.cpp
  cli/eval_command.cpp
  cli/eval_report.cpp
  cli/ground_command.cpp
  cli/histogram_command.cpp
  cli/info_command.cpp
  cli/main.cpp
  cli/pr_curve_plot.cpp
  cli/simulate_command.cpp
  cli/train_command.cpp
)
target_link_libraries(vkpeople PRIVATE vkpeople_lib vkp_sim vkp_train vkp_eval CLI11::CLI11 opencv_imgproc opencv_imgcodecs)
