# MuJoCo as the `mujoco` distribution on PyPI ships it: libmujoco and its C headers inside the
# Python package, the very library that `import mujoco` loads. Defines the imported target
# mujoco::mujoco and JIST_MUJOCO_VERSION / JIST_MUJOCO_LIBRARY_DIR.
#
# The interpreter is JIST_PYTHON: the project's virtual environment (.venv, made by
# tools/install-deps.sh) when it exists, else the interpreter scikit-build-core runs the build
# with, else python3 on the PATH.

set(_jist_default_python "python3")
if(DEFINED Python_EXECUTABLE)
  set(_jist_default_python "${Python_EXECUTABLE}")
elseif(EXISTS "${PROJECT_SOURCE_DIR}/.venv/bin/python")
  set(_jist_default_python "${PROJECT_SOURCE_DIR}/.venv/bin/python")
endif()
set(JIST_PYTHON "${_jist_default_python}" CACHE FILEPATH
    "Python interpreter whose `mujoco` package provides libmujoco and its headers")

execute_process(
  COMMAND "${JIST_PYTHON}" -c
    "import glob, os, mujoco; d = os.path.dirname(mujoco.__file__); libs = sorted(glob.glob(os.path.join(d, 'libmujoco.so.*'))); print(mujoco.__version__); print(mujoco.HEADERS_DIR); print(libs[0] if libs else '')"
  RESULT_VARIABLE _jist_status
  OUTPUT_VARIABLE _jist_out
  ERROR_VARIABLE _jist_err
  OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _jist_status EQUAL 0)
  message(FATAL_ERROR
    "JIST_PYTHON='${JIST_PYTHON}' cannot import mujoco (${_jist_err}). Run tools/install-deps.sh, "
    "which makes .venv with the pinned mujoco from requirements.txt, or point JIST_PYTHON at an "
    "interpreter that has it.")
endif()
string(REPLACE "\n" ";" _jist_lines "${_jist_out}")
list(GET _jist_lines 0 JIST_MUJOCO_VERSION)
list(GET _jist_lines 1 _jist_headers)
list(GET _jist_lines 2 _jist_library)
if(JIST_MUJOCO_VERSION VERSION_LESS 4.2)
  message(FATAL_ERROR "mujoco ${JIST_MUJOCO_VERSION} from '${JIST_PYTHON}' is older than 4.2, "
                      "which this project is written against (requirements.txt pins it)")
endif()
if(NOT EXISTS "${_jist_headers}/mujoco.h" OR NOT EXISTS "${_jist_library}")
  message(FATAL_ERROR "the mujoco package of '${JIST_PYTHON}' lacks its C headers "
                      "('${_jist_headers}/mujoco.h') or libmujoco.so ('${_jist_library}')")
endif()
get_filename_component(_jist_include "${_jist_headers}" DIRECTORY)
get_filename_component(JIST_MUJOCO_LIBRARY_DIR "${_jist_library}" DIRECTORY)
get_filename_component(_jist_soname "${_jist_library}" NAME)

add_library(mujoco::mujoco SHARED IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES
  IMPORTED_LOCATION "${_jist_library}"
  IMPORTED_SONAME "${_jist_soname}"
  INTERFACE_INCLUDE_DIRECTORIES "${_jist_include}")
message(STATUS "MuJoCo ${JIST_MUJOCO_VERSION}: ${_jist_library}")
# For the installed CMake package and jist.pc.
set(JIST_MUJOCO_LIBRARY "${_jist_library}")
set(JIST_MUJOCO_INCLUDE_DIR "${_jist_include}")
set(JIST_MUJOCO_SONAME "${_jist_soname}")
