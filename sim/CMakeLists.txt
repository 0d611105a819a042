# The scene simulator: labelled Kinect, ToF, stereo and thermal sequences. Linked by the CLI,
# tests and benchmarks; never by the runtime library.
add_library(vkp_sim STATIC
  background_views.cpp
  body_model.cpp
  calibration_board.cpp
  dataset_writer.cpp
  kinect_model.cpp
  materials.cpp
  motion.cpp
  preview.cpp
  primitives.cpp
  random.cpp
  renderer.cpp
  robot_path.cpp
  scenarios.cpp
  scene.cpp
  scene_objects.cpp
  shading.cpp
  simulator.cpp
  stereo_model.cpp
  synthetic_depth.cpp
  thermal_model.cpp
  tof_model.cpp
  truth.cpp
)
target_link_libraries(vkp_sim PUBLIC vkp_engine PRIVATE opencv_imgproc)
