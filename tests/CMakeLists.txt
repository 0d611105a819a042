# One GoogleTest binary; ctest sees each test on its own (gtest_discover_tests).
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB VKP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(vkpeople_tests test_main.cpp test_support.cpp equivalence_support.cpp ${VKP_TEST_SOURCES})
target_link_libraries(vkpeople_tests PRIVATE vkp_host vkp_kernels_cpu vkp_engine GTest::gtest liblzf::liblzf opencv_calib3d)
target_compile_definitions(vkpeople_tests PRIVATE
  VKP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  VKP_BINARY_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(vkpeople_tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600)
add_dependencies(vkpeople_tests vkpeople)  # the CLI tests run the built binary
