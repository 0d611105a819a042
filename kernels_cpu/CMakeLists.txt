# The CPU reference of every kernel and the CpuBackend that runs them.
file(GLOB VKP_KERNELS_CPU_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vkp_kernels_cpu STATIC ${VKP_KERNELS_CPU_SOURCES})
target_link_libraries(vkp_kernels_cpu PUBLIC vkp_engine)
