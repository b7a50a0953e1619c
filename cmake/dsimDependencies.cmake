# The one place where dsim finds its dependencies (all Debian bookworm packages; see
# launch_scripts/install_deps.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(SQLite3 REQUIRED)  # dsim record / replay / info
find_package(ALSA REQUIRED)  # sound_node --play
# MCAP recordings: zstd and lz4 (frame format) chunk compression
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
if(DSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(DSIM_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
endif()
