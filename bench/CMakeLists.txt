find_package(benchmark REQUIRED)
add_executable(vkpeople_bench bench_main.cpp bench_support.cpp
  background_bench.cpp
  integral_histogram_bench.cpp
  planview_detector_bench.cpp
  rdsf_detector_bench.cpp
  rdsf_search_bench.cpp
  rect_histogram_bench.cpp
  scheduler_bench.cpp
  slices_detector_bench.cpp
  stereo_bm_bench.cpp
  stereo_sgm_bench.cpp
  stereo_thermal_bench.cpp
  template_detector_bench.cpp
  yd_plane_bench.cpp
)
target_compile_definitions(vkpeople_bench PRIVATE VKP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(vkpeople_bench PRIVATE vkpeople_lib vkp_scheduler vkp_sim vkp_eval vkp_hog_peer benchmark::benchmark opencv_core opencv_imgproc opencv_calib3d opencv_video opencv_objdetect)

# OpenCV's HOG people detector, seed 000's reference, shared by the benchmark and the table.
add_library(vkp_hog_peer STATIC hog_people_peer.cpp)
target_link_libraries(vkp_hog_peer PUBLIC vkp_engine opencv_objdetect opencv_imgproc)
# Seed 000's Table 1 in one run (docs/methods/template_asc.md).
add_executable(vkpeople_template_table template_table.cpp)
target_link_libraries(vkpeople_template_table PRIVATE vkpeople_lib vkp_eval vkp_hog_peer vkp_vulkan CLI11::CLI11)

# PCL's people detector, the RDSF benchmark's peer, when PCL is installed (Debian: libpcl-dev,
# not in scripts/setup: it pulls in VTK, Qt and Boost). Its headers stay in one library of their
# own; without it the peer's benchmark skips and says what to install (docs/benchmarks.md).
# Debian's VTK, which PCL's config loads, links MPI::MPI_C without finding MPI itself, and
# finding MPI's C part needs the C language.
find_file(VKP_PCL_CONFIG PCLConfig.cmake PATH_SUFFIXES lib/cmake/pcl lib/x86_64-linux-gnu/cmake/pcl share/pcl)
if(VKP_PCL_CONFIG)
  enable_language(C)
  find_package(MPI QUIET COMPONENTS C)
endif()
find_package(PCL QUIET COMPONENTS common io people)
if(PCL_FOUND)
  add_library(vkp_pcl_peer STATIC pcl_people_peer.cpp)
  target_include_directories(vkp_pcl_peer SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(vkp_pcl_peer PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(vkp_pcl_peer PRIVATE ${PCL_LIBRARIES})
  target_link_libraries(vkpeople_bench PRIVATE vkp_pcl_peer)
  target_compile_definitions(vkpeople_bench PRIVATE VKP_HAVE_PCL=1)
  message(STATUS "PCL ${PCL_VERSION}: vkpeople_bench measures PCL's people detector as the RDSF peer")
else()
  message(STATUS "PCL's people module not found: vkpeople_bench skips the PCL peer (docs/benchmarks.md)")
endif()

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
