find_package(benchmark REQUIRED)
file(GLOB VKP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(vkpeople_bench bench_main.cpp ${VKP_BENCH_SOURCES})
target_compile_definitions(vkpeople_bench PRIVATE VKP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(vkpeople_bench PRIVATE vkp_host vkp_kernels_cpu vkp_engine benchmark::benchmark opencv_core opencv_imgproc opencv_calib3d opencv_video opencv_objdetect)

# CI runs the smallest size once so a benchmark that no longer runs is caught; it asserts nothing
# about speed (numbers go to docs/benchmarks.md from full runs).
if(VKPEOPLE_BUILD_TESTS)
  add_test(NAME BenchSmoke COMMAND vkpeople_bench --benchmark_filter=176x144)
endif()
