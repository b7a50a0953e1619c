# DSIM_SANITIZE: build everything (libraries, processes, tests) with sanitizers.
#   address,undefined  AddressSanitizer + UndefinedBehaviorSanitizer; any report fails the run.
#   thread             ThreadSanitizer. Fast DDS is not instrumented, so races it reports
#                      inside itself are silenced by tools/sanitizers/tsan.supp.
# DSIM_FUZZ: the libFuzzer targets of test/fuzz (clang; implies address,undefined).
# The run-time options (halt on error, the suppression files of tools/sanitizers) are compiled
# into every executable (__asan_default_options and friends), so the processes that the tests
# start get them too, and an option set in the environment still overrides them.
option(DSIM_FUZZ "Build the libFuzzer targets (clang; implies DSIM_SANITIZE=address,undefined)" OFF)
set(DSIM_SANITIZE "" CACHE STRING "Sanitizers: empty, address,undefined or thread")
set_property(CACHE DSIM_SANITIZE PROPERTY STRINGS "" "address,undefined" "thread")
if(DSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DSIM_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  set(DSIM_SANITIZE "address,undefined" CACHE STRING "" FORCE)
  # Coverage for the fuzzer in every library of the project; the targets link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(DSIM_SANITIZE STREQUAL "address,undefined")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(DSIM_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT DSIM_SANITIZE STREQUAL "")
  message(FATAL_ERROR "DSIM_SANITIZE must be empty, address,undefined or thread (got '${DSIM_SANITIZE}')")
endif()
if(DSIM_SANITIZE)
  set(DSIM_SANITIZER_DIR ${PROJECT_SOURCE_DIR}/tools/sanitizers)
  configure_file(${PROJECT_SOURCE_DIR}/tools/sanitizers/default_options.cc.in
    ${CMAKE_BINARY_DIR}/gen/sanitizer_default_options.cc @ONLY)
  add_library(dsim_sanitizer_options OBJECT ${CMAKE_BINARY_DIR}/gen/sanitizer_default_options.cc)
endif()

# Links the default options into an executable of a sanitized build (dsim_add_executable,
# dsim_add_test and the fuzz targets call it).
function(dsim_link_sanitizer_options target)
  if(TARGET dsim_sanitizer_options)
    target_link_libraries(${target} PRIVATE dsim_sanitizer_options)
  endif()
endfunction()
