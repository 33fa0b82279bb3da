# MuJoCo: the version pinned in scripts/requirements.txt, from the official
# wheel in .venv/ (scripts/install-deps.sh installs it) or, with
# -DMUJOCO_ROOT=DIR, from a MuJoCo release of the same version unpacked in DIR
# (DIR/include/mujoco/mujoco.h, DIR/lib/libmujoco.so*). Defines the imported
# target mujoco::mujoco and FINWING_MUJOCO_LIBDIR, the folder of libmujoco
# that the RPATHs name.
file(STRINGS ${PROJECT_SOURCE_DIR}/scripts/requirements.txt pin
  REGEX "^mujoco==")
string(REGEX REPLACE "^mujoco==" "" FINWING_MUJOCO_VERSION "${pin}")

# pip install . without .venv/ (scikit-build-core, SKBUILD): the Python of
# the build, whose environment holds the build requirements, mujoco among
# them.
set(python ${PROJECT_SOURCE_DIR}/.venv/bin/python)
if(SKBUILD AND NOT EXISTS ${python})
  set(python ${Python_EXECUTABLE})
endif()
set(FINWING_PYTHON ${python} CACHE FILEPATH
  "The Python of finwing's scripts and tests, with the mujoco wheel")
set(MUJOCO_ROOT "" CACHE PATH
  "A MuJoCo ${FINWING_MUJOCO_VERSION} release (include/, lib/); empty: the wheel in .venv/")
if(MUJOCO_ROOT)
  set(include_dir ${MUJOCO_ROOT}/include)
  file(GLOB libs ${MUJOCO_ROOT}/lib/libmujoco.so.${FINWING_MUJOCO_VERSION}
    ${MUJOCO_ROOT}/lib/libmujoco.so)
  set(origin "MUJOCO_ROOT=${MUJOCO_ROOT}")
else()
  execute_process(
    COMMAND ${FINWING_PYTHON} -c
      "import mujoco, os; print(os.path.dirname(mujoco.__file__))"
    OUTPUT_VARIABLE package_dir OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE status ERROR_QUIET)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "finwing: no mujoco wheel in ${FINWING_PYTHON}. Run "
      "scripts/install-deps.sh (or make demo), or give -DMUJOCO_ROOT=DIR for "
      "a MuJoCo ${FINWING_MUJOCO_VERSION} release.")
  endif()
  set(include_dir ${package_dir}/include)
  file(GLOB libs ${package_dir}/libmujoco.so.${FINWING_MUJOCO_VERSION})
  set(origin "the wheel in ${package_dir}")
endif()

if(NOT EXISTS ${include_dir}/mujoco/mujoco.h OR NOT libs)
  message(FATAL_ERROR "finwing: ${origin} has no include/mujoco/mujoco.h and "
    "libmujoco.so.${FINWING_MUJOCO_VERSION}")
endif()
list(GET libs 0 library)
file(STRINGS ${include_dir}/mujoco/mujoco.h header_line
  REGEX "#define mjVERSION_HEADER")
string(REGEX MATCH "[0-9]+" header_version "${header_line}")
string(REPLACE "." ";" parts ${FINWING_MUJOCO_VERSION})
list(GET parts 0 major)
list(GET parts 1 minor)
list(GET parts 2 patch)
math(EXPR expected "${major} * 1000000 + ${minor} * 1000 + ${patch}")
if(NOT header_version EQUAL expected)
  message(FATAL_ERROR "finwing: ${origin} is MuJoCo ${header_version} "
    "(mjVERSION_HEADER); finwing is pinned to ${FINWING_MUJOCO_VERSION} "
    "(scripts/requirements.txt)")
endif()

add_library(mujoco::mujoco SHARED IMPORTED GLOBAL)
set_target_properties(mujoco::mujoco PROPERTIES
  IMPORTED_LOCATION ${library}
  IMPORTED_SONAME libmujoco.so.${FINWING_MUJOCO_VERSION}
  INTERFACE_INCLUDE_DIRECTORIES ${include_dir})
get_filename_component(FINWING_MUJOCO_LIBDIR ${library} DIRECTORY)
set(FINWING_MUJOCO_LIBRARY ${library})
set(FINWING_MUJOCO_INCLUDE_DIR ${include_dir})
# Programs and libraries find libmujoco and libfinwing without environment
# variables, in the build tree and once installed.
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../lib;${FINWING_MUJOCO_LIBDIR}")
message(STATUS "finwing: MuJoCo ${FINWING_MUJOCO_VERSION} from ${origin}")
