# `cmake --install`: the omnigen and omnisim programs, the runtime headers and the CMake package
# (find_package(omnigen CONFIG) -> omnigen::runtime, omnigen::omnigen, omnigen_add_model()).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(OMNIGEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/omnigen)

set_target_properties(omnigen_runtime PROPERTIES EXPORT_NAME runtime)
install(TARGETS omnigen omnisim omnigen_runtime EXPORT omnigenTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/omnigen DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")
install(EXPORT omnigenTargets NAMESPACE omnigen:: DESTINATION ${OMNIGEN_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/omnigenConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/omnigenConfig.cmake INSTALL_DESTINATION ${OMNIGEN_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/omnigenConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/omnigenConfig.cmake ${PROJECT_BINARY_DIR}/cmake/omnigenConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/omnigen_add_model.cmake DESTINATION ${OMNIGEN_INSTALL_CMAKEDIR})
