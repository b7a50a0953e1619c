# dsim_add_library(NAME <target> ALIAS <alias> SOURCES ... HEADERS ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# A library target with warnings on, the repository root as include root, an alias
# dsim::<alias>, and install rules for it and its headers.
set(DSIM_WARNINGS -Wall -Wextra -Wpedantic -Wnon-virtual-dtor)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND DSIM_WARNINGS -Wshadow=local)
else()
  list(APPEND DSIM_WARNINGS -Wshadow-uncaptured-local)
endif()

function(dsim_add_library)
  cmake_parse_arguments(ARG "" "NAME;ALIAS" "SOURCES;HEADERS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${ARG_NAME} ${ARG_SOURCES} ${ARG_HEADERS})
  add_library(dsim::${ARG_ALIAS} ALIAS ${ARG_NAME})
  set_target_properties(${ARG_NAME} PROPERTIES EXPORT_NAME ${ARG_ALIAS})
  target_compile_features(${ARG_NAME} PUBLIC cxx_std_17)
  target_compile_options(${ARG_NAME} PRIVATE ${DSIM_WARNINGS})
  target_include_directories(${ARG_NAME} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/dsim>)
  target_link_libraries(${ARG_NAME} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
  install(TARGETS ${ARG_NAME} EXPORT dsimTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  install(FILES ${ARG_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dsim/${rel})
endfunction()

# dsim_add_executable(NAME <target> SOURCES ... LIBS ...): a process, installed to bin/.
function(dsim_add_executable)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_compile_options(${ARG_NAME} PRIVATE ${DSIM_WARNINGS})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS})
  dsim_link_sanitizer_options(${ARG_NAME})
  install(TARGETS ${ARG_NAME} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# dsim_add_test(NAME <target> SOURCES ... LIBS ... [LABELS ...] [LOCK name]): one GoogleTest
# binary, its cases registered with CTest through gtest_discover_tests. Tests sharing a LOCK
# never run at the same time (multi-process tests that load the CPUs with several nodes).
function(dsim_add_test)
  cmake_parse_arguments(ARG "" "NAME;LOCK" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT DSIM_BUILD_TESTS)
    return()
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_compile_options(${ARG_NAME} PRIVATE ${DSIM_WARNINGS})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  dsim_link_sanitizer_options(${ARG_NAME})
  set_target_properties(${ARG_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${ARG_NAME} PRIVATE
    DSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set(labels unit)
  if(ARG_LABELS)
    set(labels ${ARG_LABELS})
  endif()
  set(props LABELS "${labels}")
  if(ARG_LOCK)
    list(APPEND props RESOURCE_LOCK ${ARG_LOCK})
  endif()
  gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endfunction()
