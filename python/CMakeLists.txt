# jist._core, the Python module on the C++ core (built by `pip install .`, scikit-build-core).
# It links the libmujoco of the `mujoco` package, found again at run time beside it in
# site-packages ($ORIGIN/../mujoco), the library `import mujoco` has already loaded.
find_package(Python 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE nanobind_status)
if(NOT nanobind_status EQUAL 0)
  message(FATAL_ERROR "nanobind is not installed for ${Python_EXECUTABLE} (requirements.txt)")
endif()
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_core NB_STATIC src/core_module.cc)
target_link_libraries(_core PRIVATE jist_cli)
set_target_properties(_core PROPERTIES INSTALL_RPATH "$ORIGIN/../mujoco")

install(TARGETS _core LIBRARY DESTINATION jist COMPONENT python)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/scenes
        DESTINATION jist/data COMPONENT python)
install(FILES ${PROJECT_SOURCE_DIR}/tools/bench_plots.py DESTINATION jist/data/tools
        COMPONENT python)
