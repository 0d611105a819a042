find_package(benchmark REQUIRED)
add_executable(vkpeople_bench bench_main.cpp bench_support.cpp
  background_bench.cpp
  integral_histogram_bench.cpp
  rdsf_detector_bench.cpp
  rdsf_search_bench.cpp
  rect_histogram_bench.cpp
  stereo_bm_bench.cpp
  stereo_sgm_bench.cpp
  yd_plane_bench.cpp
)
target_compile_definitions(vkpeople_bench PRIVATE VKP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(vkpeople_bench PRIVATE vkpeople_lib vkp_sim vkp_eval benchmark::benchmark opencv_core opencv_imgproc opencv_calib3d opencv_video opencv_objdetect)

# CI runs each benchmark's smallest case once (--smoke), so that a benchmark that no longer runs
# or computes a wrong result fails the build; it asserts nothing about speed (numbers go to
# docs/benchmarks.md from full runs). The second test reads the smoke run's JSON and fails unless
# it reported every benchmark the program registers (every Family/label), so a benchmark that is
# dropped from the smoke run, or a run cut short, cannot pass unseen.
if(VKPEOPLE_BUILD_TESTS)
  set(smoke_json ${CMAKE_CURRENT_BINARY_DIR}/bench_smoke.json)
  add_test(NAME BenchSmoke COMMAND vkpeople_bench --smoke --benchmark_out=${smoke_json} --benchmark_out_format=json)
  set_tests_properties(BenchSmoke PROPERTIES FIXTURES_SETUP bench_smoke TIMEOUT 300)
  add_test(NAME BenchSmokeRunsEveryBenchmark
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:vkpeople_bench> -DRUN=${smoke_json}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_lists_every_benchmark.cmake)
  set_tests_properties(BenchSmokeRunsEveryBenchmark PROPERTIES FIXTURES_REQUIRED bench_smoke TIMEOUT 120)
endif()
