# Programs built against the installed vkpeople package, nothing from the source tree:
#   cmake --install build --prefix P
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=P && cmake --build build-examples
cmake_minimum_required(VERSION 3.25)
project(vkpeople_examples LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(vkpeople REQUIRED)

add_executable(detect_people detect_people.cpp)
target_link_libraries(detect_people PRIVATE vkpeople::vkpeople)

add_executable(stereo_depth stereo_depth.cpp)
target_link_libraries(stereo_depth PRIVATE vkpeople::vkpeople)
