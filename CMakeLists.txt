cmake_minimum_required(VERSION 3.25)
project(jist VERSION 0.2.0 DESCRIPTION "JIST: fast, anytime pick-and-place planning in clutter, on MuJoCo" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ON or "address": AddressSanitizer and UndefinedBehaviorSanitizer (float-cast overflow too,
# which -fsanitize=undefined leaves out in GCC); "thread": ThreadSanitizer. tools/sanitize.sh
# runs both builds (docs/testing.md).
set(JIST_SANITIZE OFF CACHE STRING "Sanitizers: OFF, ON or address (ASan + UBSan), thread (TSan)")
option(JIST_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
option(JIST_BUILD_TESTS "Build the GoogleTest suite" ON)
option(JIST_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(JIST_BUILD_PYTHON "Build the Python module jist._core (pip install . turns it on)" OFF)

add_compile_options(-Wall -Wextra)
# GCC 12 reports -Wrestrict false positives inside std::string (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(JIST_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(JIST_SANITIZE)
  set(_jist_sanitizers -fsanitize=address,undefined,float-cast-overflow)
  add_compile_options(${_jist_sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(${_jist_sanitizers})
endif()
if(JIST_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "JIST_BUILD_FUZZERS needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
  endif()
  # Coverage feedback for the fuzzers from every library they call into.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# --- dependencies: MuJoCo from PyPI (requirements.txt) and Debian 12 packages, both installed
# by tools/install-deps.sh ---
include(cmake/MuJoCoFromPython.cmake)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(ompl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
include(cmake/CoacdFromPython.cmake)

# Where the binaries find models/ and scenes/ when JIST_DATA_DIR is not set: the source tree
# for a build tree, the share directory for an installed copy.
include(GNUInstallDirs)
set(JIST_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(JIST_INSTALL_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/jist")

add_subdirectory(src)
add_subdirectory(tools)

if(JIST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(JIST_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(JIST_BUILD_BENCHMARKS)
  add_subdirectory(bench/micro)
endif()
if(JIST_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(NOT SKBUILD)
  # The data the library and the command read (DataDir), and the benchmark's plot script.
  install(DIRECTORY models scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/jist)
  install(PROGRAMS tools/bench_plots.py DESTINATION ${CMAKE_INSTALL_DATADIR}/jist/tools)

  # The CMake package (find_package(jist), target jist::jist) and jist.pc.
  include(CMakePackageConfigHelpers)
  set(JIST_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/jist)
  set(JIST_PACKAGE_DATA_DIR ${CMAKE_INSTALL_DATADIR}/jist)
  install(EXPORT jistTargets NAMESPACE jist:: DESTINATION ${JIST_CMAKE_DIR})
  configure_package_config_file(cmake/jistConfig.cmake.in
    ${PROJECT_BINARY_DIR}/jistConfig.cmake INSTALL_DESTINATION ${JIST_CMAKE_DIR}
)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/jistConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/jistConfig.cmake ${PROJECT_BINARY_DIR}/jistConfigVersion.cmake
          DESTINATION ${JIST_CMAKE_DIR})
  # Static libraries in dependency order, the most dependent first, for the linker.
  set(JIST_PC_LIBS "")
  foreach(lib IN LISTS JIST_EXPORTED_LIBRARIES)
    set(JIST_PC_LIBS "-l${lib} ${JIST_PC_LIBS}")
  endforeach()
  configure_file(cmake/jist.pc.in ${PROJECT_BINARY_DIR}/jist.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/jist.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
