# libFuzzer targets of the file readers (docs/fuzzing.md; scripts/fuzz builds and runs them).
# Only the readers and what they call are compiled, with coverage and AddressSanitizer+UBSan, so
# that the fuzz build stays a few minutes long on two cores. A reader that starts to call code
# outside this list shows as a link error here: add the file.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VKPEOPLE_FUZZ needs Clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(VKP_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

set(reader_sources
  api/sensor_frame.cpp
  core/detections.cpp
  core/error.cpp
  core/log.cpp
  geometry/camera.cpp
  geometry/focal_length_check.cpp
  geometry/intrinsics_recovery.cpp
  io/camera_file.cpp
  io/camera_text_check.cpp
  io/dataset.cpp
  io/depth_png.cpp
  io/file_io.cpp
  io/frame_loader.cpp
  io/frame_source.cpp
  io/image_check.cpp
  io/image_file.cpp
  io/jpeg_check.cpp
  io/json_text.cpp
  io/pcd_header.cpp
  io/pcd_reader.cpp
  io/pcd_writer.cpp
  io/png_check.cpp
  io/pnm_check.cpp
  io/printable_text.cpp
  io/sensor_images.cpp
  kernels/depth_binning.cpp
  planview/planview_model.cpp
  rdsf/rdsf_model.cpp
  slices/slices_model.cpp
  kernels/template_layout.cpp
  template_asc/template_model.cpp
  thermal/thermal_model.cpp
  io/thermal_points_csv.cpp
  rdsf/rdsf_rectangles.cpp
  stereo/stereo_image.cpp
)
list(TRANSFORM reader_sources PREPEND ${PROJECT_SOURCE_DIR}/engine/)
add_library(vkp_fuzz_readers STATIC ${reader_sources} ${PROJECT_SOURCE_DIR}/eval/recorded_truth.cpp fuzz_support.cpp)
target_include_directories(vkp_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(vkp_fuzz_readers PUBLIC opencv_core opencv_imgcodecs Eigen3::Eigen nlohmann_json::nlohmann_json
                                       PRIVATE liblzf::liblzf PNG::PNG JPEG::JPEG)
target_compile_options(vkp_fuzz_readers PUBLIC ${VKP_SANITIZE} PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(vkp_fuzz_readers PUBLIC ${VKP_SANITIZE})

set(VKP_FUZZ_TARGETS
  camera_file_fuzz
  dataset_fuzz
  depth_png_camera_fuzz
  detections_fuzz
  frame_list_fuzz
  pcd_reader_fuzz
  planview_model_fuzz
  rdsf_model_fuzz
  sensor_images_fuzz
  slices_model_fuzz
  stereo_views_fuzz
  template_model_fuzz
  thermal_model_fuzz
  thermal_points_fuzz
)
foreach(target IN LISTS VKP_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE vkp_fuzz_readers)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# Writes the seed corpora with the project's writers (not a fuzz target).
add_executable(make_fuzz_seeds make_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE vkp_fuzz_readers)
target_compile_definitions(make_fuzz_seeds PRIVATE VKP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
