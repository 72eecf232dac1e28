# The replay page of `jist run --replay`: replay/build.mjs bundles replay/player.js with three.js
# (esbuild) into replay/template.html and writes that page as a C++ source, compiled into
# jist_testbed. Node.js and the npm packages of replay/package-lock.json are needed to build,
# never to run: tools/install-deps.sh installs them (npm ci).
#
# jist_replay_page(TARGET) adds the generated source to TARGET.

set(JIST_REPLAY_SOURCE_DIR "${PROJECT_SOURCE_DIR}/replay")
find_program(JIST_NODE NAMES node nodejs DOC "Node.js, which builds the replay page")
if(NOT JIST_NODE)
  message(FATAL_ERROR "the replay page is built with Node.js, which is not on the PATH: run "
                      "tools/install-deps.sh (it installs nodejs and npm)")
endif()

# The installed packages must be the ones the lockfile pins.
file(READ "${JIST_REPLAY_SOURCE_DIR}/package-lock.json" _jist_lock)
foreach(_jist_package three esbuild)
  string(JSON _jist_pinned GET "${_jist_lock}" packages "node_modules/${_jist_package}" version)
  set(_jist_manifest "${JIST_REPLAY_SOURCE_DIR}/node_modules/${_jist_package}/package.json")
  if(NOT EXISTS "${_jist_manifest}")
    message(FATAL_ERROR "replay/node_modules has no ${_jist_package} (the replay page bundles "
                        "it): run tools/install-deps.sh, which installs replay/package-lock.json "
                        "with npm ci")
  endif()
  file(READ "${_jist_manifest}" _jist_json)
  string(JSON _jist_installed GET "${_jist_json}" version)
  if(NOT _jist_installed STREQUAL _jist_pinned)
    message(FATAL_ERROR "replay/node_modules has ${_jist_package} ${_jist_installed}, "
                        "replay/package-lock.json pins ${_jist_pinned}: run tools/install-deps.sh")
  endif()
endforeach()

function(jist_replay_page target)
  set(out_dir "${PROJECT_BINARY_DIR}/generated/replay")
  add_custom_command(
    OUTPUT "${out_dir}/replay_template.cc" "${out_dir}/replay_template.html"
    COMMAND "${JIST_NODE}" "${JIST_REPLAY_SOURCE_DIR}/build.mjs"
            "${out_dir}/replay_template.html" "${out_dir}/replay_template.cc"
    DEPENDS "${JIST_REPLAY_SOURCE_DIR}/build.mjs" "${JIST_REPLAY_SOURCE_DIR}/player.js"
            "${JIST_REPLAY_SOURCE_DIR}/template.html" "${JIST_REPLAY_SOURCE_DIR}/package-lock.json"
    WORKING_DIRECTORY "${JIST_REPLAY_SOURCE_DIR}"
    COMMENT "Bundling the replay page (three.js, replay/player.js)"
    VERBATIM)
  target_sources(${target} PRIVATE "${out_dir}/replay_template.cc")
endfunction()
