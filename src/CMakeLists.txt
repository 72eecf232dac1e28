# One library per folder; the dependency arrows point down (see README "Source layout").
# Each is installed and exported as jist::<folder> (the JIST planner's as jist::planner);
# jist::jist is all of them.
set(JIST_EXPORTED_LIBRARIES "")
function(jist_library name)
  cmake_parse_arguments(ARG "" "EXPORT_NAME" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cc)
  add_library(jist_${name} STATIC ${sources})
  target_include_directories(jist_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/jist>)
  target_link_libraries(jist_${name} PUBLIC ${ARG_DEPS})
  if(NOT ARG_EXPORT_NAME)
    set(ARG_EXPORT_NAME ${name})
  endif()
  set_target_properties(jist_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON
                                                EXPORT_NAME ${ARG_EXPORT_NAME})
  set(JIST_EXPORTED_LIBRARIES ${JIST_EXPORTED_LIBRARIES} jist_${name} PARENT_SCOPE)
endfunction()

jist_library(common DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/common/version.h.in ${PROJECT_BINARY_DIR}/generated/common/version.h)
target_include_directories(jist_common PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_compile_definitions(jist_common PRIVATE
  JIST_SOURCE_DATA_DIR="${JIST_SOURCE_DATA_DIR}"
  JIST_INSTALL_DATA_DIR="${JIST_INSTALL_DATA_DIR}")
jist_library(model DEPS jist_common mujoco::mujoco tinyxml2::tinyxml2 PkgConfig::URDFDOM
             PkgConfig::ASSIMP nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(jist_model PRIVATE JIST_COACD_LIBRARY="${JIST_COACD_LIBRARY}")
jist_library(kinematics DEPS jist_model)
jist_library(collision DEPS jist_kinematics fcl)
jist_library(scene DEPS jist_collision nlohmann_json::nlohmann_json)
jist_library(manipulation DEPS jist_scene)
jist_library(planning DEPS jist_manipulation)
jist_library(jist EXPORT_NAME planner DEPS jist_planning Threads::Threads)
jist_library(baselines DEPS jist_planning ${OMPL_LIBRARIES})
target_include_directories(jist_baselines SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
jist_library(planners DEPS jist_jist jist_baselines)
jist_library(render DEPS jist_model PkgConfig::OSMESA PNG::PNG Threads::Threads)
jist_library(sim DEPS jist_manipulation jist_render)
jist_library(testbed DEPS jist_planners jist_sim jist_render)
include(${PROJECT_SOURCE_DIR}/cmake/ReplayPage.cmake)
jist_replay_page(jist_testbed)
jist_library(benchmark DEPS jist_testbed nlohmann_json::nlohmann_json)

# Everything, for the command-line program, tests, benchmarks and users (jist::jist).
add_library(jist_all INTERFACE)
target_link_libraries(jist_all INTERFACE ${JIST_EXPORTED_LIBRARIES})
set_target_properties(jist_all PROPERTIES EXPORT_NAME jist)
add_library(jist::jist ALIAS jist_all)

if(NOT SKBUILD)
  install(TARGETS ${JIST_EXPORTED_LIBRARIES} jist_all EXPORT jistTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/jist
          FILES_MATCHING PATTERN "*.h")
  install(FILES ${PROJECT_BINARY_DIR}/generated/common/version.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/jist/common)
endif()
set(JIST_EXPORTED_LIBRARIES ${JIST_EXPORTED_LIBRARIES} PARENT_SCOPE)
