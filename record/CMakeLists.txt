# Recordings of the topics (dsim record / replay / info): SQLite (rosbag2's layout) and MCAP.
# No DDS here: payloads are opaque CDR bytes.
dsim_add_library(NAME dsim_record ALIAS record
  SOURCES recording.cc record_store.cc mcap_format.cc mcap_writer.cc mcap_reader.cc mcap_recording.cc
  HEADERS recording.h record_store.h mcap_format.h mcap_writer.h mcap_reader.h mcap_recording.h
  PRIVATE_LIBS SQLite::SQLite3 PkgConfig::ZSTD PkgConfig::LZ4)
target_compile_definitions(dsim_record PRIVATE DSIM_VERSION="${PROJECT_VERSION}")

dsim_add_test(NAME record_test
  SOURCES test/record_store_test.cc test/mcap_test.cc
  LIBS dsim::record)

# @mcap/core (the MCAP project's TypeScript library) reads dsim record's MCAP files
# (test/node/mcap.test.mjs), with the packages of test/node/package-lock.json installed by
# `npm ci` into the build tree by the Node tests' runner (bridge/test/run_node_test.sh);
# skipped only where node is not installed.
if(DSIM_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/bridge/test/run_node_test.sh)
  add_test(NAME mcap_node
    COMMAND bash ${PROJECT_SOURCE_DIR}/bridge/test/run_node_test.sh ${CMAKE_BINARY_DIR}/test_node
      ${PROJECT_SOURCE_DIR}/test/node/mcap.test.mjs)
  set_tests_properties(mcap_node PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 300
    RESOURCE_LOCK sim_nodes
    ENVIRONMENT "DSIM_BIN_DIR=${CMAKE_BINARY_DIR}/bin;DSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};DSIM_TEST_TMP=${CMAKE_BINARY_DIR}/test_tmp")
endif()
