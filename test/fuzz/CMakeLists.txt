# Fuzz targets of what comes from outside: the scene parser, the trace parser, the sensor
# sample front end and the wire validators. Each target is built two ways:
#  - <name>_replay (every build with tests): runs the shipped corpus test/fuzz/corpus/<name>
#    once, as a CTest regression (label unit);
#  - <name> with libFuzzer (-DDSIM_FUZZ=ON, clang only): CTest runs it for a few seconds from
#    the corpus (label fuzz); run it longer by hand, e.g.
#      build-fuzz/bin/fuzz_scene -max_total_time=600 /tmp/new test/fuzz/corpus/fuzz_scene
set(DSIM_FUZZ_SECONDS 5 CACHE STRING "Seconds each libFuzzer target runs under CTest")
set(targets
  "fuzz_scene\;dsim::physics"
  "fuzz_trace\;dsim::predictor"
  "fuzz_samples\;dsim::predictor"
  "fuzz_wire\;dsim::sim_dds\;dsim::predictor_dds")
add_custom_target(dsim_fuzzers)
foreach(entry ${targets})
  list(GET entry 0 name)
  list(SUBLIST entry 1 -1 libs)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(DSIM_BUILD_TESTS)
    add_executable(${name}_replay ${name}.cc replay_main.cc)
    target_compile_options(${name}_replay PRIVATE ${DSIM_WARNINGS})
    target_include_directories(${name}_replay PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name}_replay PRIVATE ${libs})
    dsim_link_sanitizer_options(${name}_replay)
    set_target_properties(${name}_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    add_test(NAME ${name}_corpus COMMAND ${name}_replay ${corpus})
    set_tests_properties(${name}_corpus PROPERTIES LABELS unit)
  endif()
  if(DSIM_FUZZ)
    add_executable(${name} ${name}.cc)
    target_compile_options(${name} PRIVATE ${DSIM_WARNINGS} -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE ${libs})
    dsim_link_sanitizer_options(${name})
    add_dependencies(dsim_fuzzers ${name})
    # New inputs go to a scratch folder, never into the source tree.
    set(scratch ${CMAKE_BINARY_DIR}/fuzz_tmp/${name})
    add_test(NAME ${name}_libfuzzer
      COMMAND sh -c "mkdir -p '${scratch}' && exec '$<TARGET_FILE:${name}>' -max_total_time=${DSIM_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 -artifact_prefix='${scratch}/' '${scratch}' '${corpus}'")
    set_tests_properties(${name}_libfuzzer PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
endforeach()
