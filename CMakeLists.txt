cmake_minimum_required(VERSION 3.22)
project(dsim VERSION 0.1.0 LANGUAGES C CXX)

# dsim: distributed, interactive physical simulation over DDS.
# Folders are libraries; processes are thin mains over them (see docs and README).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(DSIM_BUILD_TESTS "Build the tests" ON)
option(DSIM_BUILD_BENCHMARKS "Build the benchmark programs" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(GNUInstallDirs)
include(cmake/dsimSanitizers.cmake)
include(cmake/dsimDependencies.cmake)
include(cmake/dsimHelpers.cmake)

if(DSIM_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(dds)
add_subdirectory(physics)
add_subdirectory(balancer)
add_subdirectory(musicworld)
add_subdirectory(ownership)
add_subdirectory(wire)
add_subdirectory(sim_node)
add_subdirectory(predictor)
add_subdirectory(render_node)
add_subdirectory(sound)
add_subdirectory(record)
add_subdirectory(bridge)
add_subdirectory(cli)
add_subdirectory(viewer)
# Eclipse Cyclone DDS (Debian's cyclonedds-dev): the interoperability test's subscriber.
find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND)
  add_subdirectory(tools/cyclone_echo)
else()
  message(STATUS "Cyclone DDS not found: no cyclone_echo, no interoperability test (install cyclonedds-dev)")
endif()
if(DSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(DSIM_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(DSIM_BUILD_TESTS OR DSIM_FUZZ)
  if(NOT DSIM_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(test/fuzz)
endif()

# Package config so that a user's tool can find_package(dsim) and link dsim::physics etc.
include(CMakePackageConfigHelpers)
install(EXPORT dsimTargets NAMESPACE dsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dsim)
configure_package_config_file(cmake/dsimConfig.cmake.in
  ${CMAKE_BINARY_DIR}/dsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dsim)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/dsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/dsimConfig.cmake ${CMAKE_BINARY_DIR}/dsimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dsim)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dsim/scenes FILES_MATCHING PATTERN "*.yaml")
