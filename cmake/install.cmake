# `cmake --install`: the omnigen and omnisim programs, the runtime headers, the generator library with its headers
# and the CMake package (find_package(omnigen CONFIG) -> omnigen::runtime, omnigen::core, omnigen::fit,
# omnigen::omnigen, omnigen::omnisim, omnigen_add_model()).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(OMNIGEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/omnigen)

set_target_properties(omnigen_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(omnigen_core PROPERTIES EXPORT_NAME core)
set_target_properties(omnigen_fit PROPERTIES EXPORT_NAME fit)
set_target_properties(omnigen_common PROPERTIES EXPORT_NAME common)
# The generator's headers keep their layout (spec/, emit/, ...: #include "generate.hpp", "cache/model_cache.hpp").
set(OMNIGEN_CORE_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/omnigen/core)
target_include_directories(omnigen_core INTERFACE $<INSTALL_INTERFACE:${OMNIGEN_CORE_INCLUDEDIR}>)
install(TARGETS omnigen omnisim omnigen_runtime omnigen_core omnigen_fit omnigen_common EXPORT omnigenTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The runtime's headers and the fit library's public ones (runtime/fit/, its sources and private headers, stay out).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/omnigen DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/generator/ DESTINATION ${OMNIGEN_CORE_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp" PATTERN "cli" EXCLUDE)
install(EXPORT omnigenTargets NAMESPACE omnigen:: DESTINATION ${OMNIGEN_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/omnigenConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/omnigenConfig.cmake INSTALL_DESTINATION ${OMNIGEN_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/omnigenConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/omnigenConfig.cmake ${PROJECT_BINARY_DIR}/cmake/omnigenConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/omnigen_add_model.cmake DESTINATION ${OMNIGEN_INSTALL_CMAKEDIR})
