cmake_minimum_required(VERSION 3.25)
project(vkpeople VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(VKPEOPLE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(VKPEOPLE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VKPEOPLE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(VKPEOPLE_FUZZ "Build only the libFuzzer targets of the file readers (needs Clang; scripts/fuzz)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
# Quantisation must give the same bin on CPU and GPU: no contraction of a*b+c into fma.
add_compile_options(-ffp-contract=off)
if(VKPEOPLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs ml)  # ml: the plan-view trainer only
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(liblzf REQUIRED)
find_package(PNG REQUIRED)   # images are checked by their own libraries before OpenCV decodes them
find_package(JPEG REQUIRED)
if(VKPEOPLE_FUZZ)
  # The readers and their fuzz targets alone: no Vulkan, shaders, CLI, tests or benchmarks.
  add_subdirectory(fuzz)
  return()
endif()
find_package(Vulkan REQUIRED)
find_package(CLI11 REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

include(GNUInstallDirs)
include(cmake/EmbedShaders.cmake)
configure_file(include/vkpeople/version.hpp.in ${PROJECT_BINARY_DIR}/include/vkpeople/version.hpp @ONLY)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(kernels_cpu)
add_subdirectory(host)
add_subdirectory(engine/api)
# Beside the runtime: only the CLI, tests and benchmarks link these.
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(train)
include(cmake/RuntimeDependencies.cmake)
include(cmake/Install.cmake)
if(VKPEOPLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VKPEOPLE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
