# `cmake --install build --prefix P`: headers, the runtime's static libraries (the SPIR-V is
# compiled into vkp_shaders, nothing else to install), the shipped models and the CMake package
# (P/lib/cmake/vkpeople) that find_package(vkpeople) reads.
include(CMakePackageConfigHelpers)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/vkpeople DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/include/vkpeople/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vkpeople)
install(TARGETS vkpeople_lib vkp_vulkan vkp_kernels_cpu vkp_shaders vkp_engine EXPORT vkpeopleTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT vkpeopleTargets NAMESPACE vkpeople:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkpeople)
install(FILES ${PROJECT_SOURCE_DIR}/models/rdsf.json ${PROJECT_SOURCE_DIR}/models/rdsf.report.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/vkpeople/models)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vkpeopleConfig.cmake.in
  ${PROJECT_BINARY_DIR}/vkpeopleConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkpeople
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vkpeopleConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vkpeopleConfig.cmake ${PROJECT_BINARY_DIR}/vkpeopleConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vkpeople)
