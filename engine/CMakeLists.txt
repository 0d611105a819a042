# The public C++ API: frames, geometry, readers, the Backend interface, detectors.
file(GLOB_RECURSE VKP_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vkp_engine STATIC ${VKP_ENGINE_SOURCES})
target_include_directories(vkp_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vkp_engine PUBLIC opencv_core opencv_imgcodecs Eigen3::Eigen nlohmann_json::nlohmann_json
                                  PRIVATE liblzf::liblzf)
