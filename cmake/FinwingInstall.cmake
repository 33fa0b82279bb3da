include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS finwing finwing_config finwing_gait EXPORT finwingTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS finwing_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The wheel's libmujoco lives in the Python environment of the build; an
# install gets its own copy beside libfinwing ($ORIGIN/../lib), so that it
# runs without the source tree and its .venv/.
if(NOT MUJOCO_ROOT)
  install(FILES ${FINWING_MUJOCO_LIBRARY} DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/plugins/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/finwing/plugins
  FILES_MATCHING PATTERN "*.h")
# The program finds its data in ../share/finwing (runner/output/paths.h).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/
  DESTINATION share/finwing/models
  FILES_MATCHING PATTERN "*.xml" PATTERN "*.obj" PATTERN "*.stl"
  PATTERN "generator" EXCLUDE)
install(EXPORT finwingTargets NAMESPACE finwing::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/finwing)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/finwingConfig.cmake.in
  ${CMAKE_BINARY_DIR}/finwingConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/finwing)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/finwingConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/finwingConfig.cmake
  ${CMAKE_BINARY_DIR}/finwingConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/finwing)
