# The extension module finwing._finwing (nanobind, from the pinned package in
# FINWING_PYTHON's environment) and the Python package's install component
# `python`, which `pip install .` (scikit-build-core, pyproject.toml) puts in
# the wheel: the module, the plugin library with the libraries it links, the
# pure-Python package and the bundled models. A plain `cmake --install`
# leaves the component out.
execute_process(
  COMMAND ${FINWING_PYTHON} -m nanobind --cmake_dir
  OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE status ERROR_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "finwing: no nanobind in ${FINWING_PYTHON}. Run "
    "scripts/install-deps.sh, or configure with -DFINWING_PYTHON_MODULE=OFF.")
endif()
set(Python_EXECUTABLE ${FINWING_PYTHON})
find_package(Python 3.10 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(finwing_python NB_STATIC
  bindings/module.cc
  bindings/models.cc
  bindings/runs.cc
  bindings/sweeps.cc
  bindings/live.cc
  bindings/attach.cc
)
# finwing_flags: the libraries' instruction set (-mavx), which sets Eigen's
# alignment and so the layout of the types the bindings share with them.
target_link_libraries(finwing_python PRIVATE
  finwing_requests finwing_attach finwing_tunnel finwing_optimize finwing_sweep finwing_compare finwing_run
  finwing_model_files finwing_output finwing_flags)
target_include_directories(finwing_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(finwing_python PRIVATE
  FINWING_MUJOCO_VERSION="${FINWING_MUJOCO_VERSION}")
# Inside the package the libraries sit beside the module; libmujoco is the
# user's mujoco package's, loaded by `import mujoco` before the module.
set_target_properties(finwing_python PROPERTIES
  OUTPUT_NAME _finwing
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/finwing
  INSTALL_RPATH "$ORIGIN;$ORIGIN/../mujoco")

install(TARGETS finwing_python LIBRARY DESTINATION finwing
  COMPONENT python EXCLUDE_FROM_ALL)
install(TARGETS finwing finwing_config finwing_gait LIBRARY DESTINATION finwing
  COMPONENT python EXCLUDE_FROM_ALL NAMELINK_SKIP)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION finwing/models
  COMPONENT python EXCLUDE_FROM_ALL
  FILES_MATCHING PATTERN "*.xml" PATTERN "*.obj" PATTERN "*.stl"
  PATTERN "generator" EXCLUDE PATTERN "files" EXCLUDE)

# Type stubs of the extension module (nanobind's stubgen imports the built
# module), installed beside it.
nanobind_add_stub(finwing_python_stub
  MODULE _finwing
  OUTPUT ${CMAKE_BINARY_DIR}/python/finwing/_finwing.pyi
  PYTHON_PATH ${CMAKE_BINARY_DIR}/python/finwing
  DEPENDS finwing_python)
install(FILES ${CMAKE_BINARY_DIR}/python/finwing/_finwing.pyi DESTINATION finwing
  COMPONENT python EXCLUDE_FROM_ALL)
