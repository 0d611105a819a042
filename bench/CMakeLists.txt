find_package(benchmark REQUIRED)
file(GLOB VKP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(vkpeople_bench bench_main.cpp ${VKP_BENCH_SOURCES})
target_link_libraries(vkpeople_bench PRIVATE vkp_host vkp_kernels_cpu vkp_engine benchmark::benchmark opencv_core opencv_imgproc)
