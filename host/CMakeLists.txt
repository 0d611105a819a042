# The Vulkan runtime and backend, backend choice, and the vkpeople command.
file(GLOB VKP_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/vulkan/*.cpp)
add_library(vkp_host STATIC ${VKP_HOST_SOURCES})
target_link_libraries(vkp_host PUBLIC vkp_engine vkp_kernels_cpu vkp_shaders Vulkan::Vulkan)

file(GLOB VKP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(vkpeople ${VKP_CLI_SOURCES})
target_link_libraries(vkpeople PRIVATE vkp_host CLI11::CLI11 opencv_imgproc opencv_imgcodecs)
