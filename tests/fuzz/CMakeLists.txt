# libFuzzer targets, one per reader of input from outside (docs/testing.md). Built with
# -DJIST_BUILD_FUZZERS=ON and clang, usually with -DJIST_SANITIZE=address. Each target's seed
# corpus is corpus/<target>/; the ctest fuzz_corpus_<target> replays it (every input once, no
# mutation), tools/fuzz.sh fuzzes from it.
set(_jist_fuzz_targets
  fuzz_scene:jist_scene
  fuzz_plan:jist_planning
  fuzz_records:jist_benchmark
  fuzz_roadmap:jist_jist
  fuzz_model_mjcf:jist_model
  fuzz_urdf:jist_model)
foreach(entry ${_jist_fuzz_targets})
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 library)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc)
  target_link_libraries(${name} PRIVATE ${library})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  if(JIST_BUILD_TESTS)
    add_test(NAME fuzz_corpus_${name}
             COMMAND ${name} -runs=0 -timeout=60 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS fuzz_corpus TIMEOUT 600)
  endif()
endforeach()
