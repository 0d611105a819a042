find_package(benchmark REQUIRED)
add_executable(vkpeople_bench bench_main.cpp bench_support.cpp
  background_bench.cpp
  integral_histogram_bench.cpp
  rdsf_detector_bench.cpp
  rect_histogram_bench.cpp
  stereo_bm_bench.cpp
  stereo_sgm_bench.cpp
  yd_plane_bench.cpp
)
target_compile_definitions(vkpeople_bench PRIVATE VKP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(vkpeople_bench PRIVATE vkp_vulkan vkp_sim vkp_eval benchmark::benchmark opencv_core opencv_imgproc opencv_calib3d opencv_video opencv_objdetect)

# CI runs each benchmark's smallest case once (--smoke), so that a benchmark that no longer runs
# or computes a wrong result fails the build; it asserts nothing about speed (numbers go to
# docs/benchmarks.md from full runs).
if(VKPEOPLE_BUILD_TESTS)
  add_test(NAME BenchSmoke COMMAND vkpeople_bench --smoke)
  set_tests_properties(BenchSmoke PROPERTIES TIMEOUT 300)
endif()
