# The public API (include/vkpeople/) over the runtime: detectors by name, stereo matchers, and
# backend creation. The library a robot program links, as vkpeople::vkpeople.
add_library(vkpeople_lib STATIC
  frame_floor.cpp
  people_detector.cpp
  planview_people_detector.cpp
  rdsf_people_detector.cpp
  slices_people_detector.cpp
  stereo_segments_people_detector.cpp
  stereo_thermal_people_detector.cpp
  template_people_detector.cpp
  thermal_people_detector.cpp
  sensor_frame.cpp
  stereo_matcher.cpp
)
target_link_libraries(vkpeople_lib PUBLIC vkp_engine vkp_vulkan)
target_include_directories(vkpeople_lib PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Programs that leave DetectorParams::models_dir as it is find the shipped models: the source
# tree's models/ in the build, the installed copy after `cmake --install`.
target_compile_definitions(vkpeople_lib INTERFACE
  $<BUILD_INTERFACE:VKPEOPLE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models">
  $<INSTALL_INTERFACE:VKPEOPLE_MODELS_DIR="$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/vkpeople/models">)
# The command is build/bin/vkpeople; the library is libvkpeople.a, exported as vkpeople::vkpeople.
set_target_properties(vkpeople_lib PROPERTIES OUTPUT_NAME vkpeople EXPORT_NAME vkpeople)
add_library(vkpeople::vkpeople ALIAS vkpeople_lib)
