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

