# The DDS seam every process shares: the participant (RAII over Fast DDS, QoS by intent, DDS
# Security), the checked and counted write (Writer<T>), fault injection in its transport,
# waiting for samples, and the counting of what is rejected from the wire. No dsim types: the
# nodes' glue builds on it.
dsim_add_library(NAME dsim_dds ALIAS dds
  SOURCES participant.cc writer.cc fault_injection.cc wait_set.cc reject_counter.cc
  HEADERS participant.h writer.h fault_injection.h wait_set.h reject_counter.h discovery_options.h
  PUBLIC_LIBS fastrtps fastcdr
  PRIVATE_LIBS spdlog::spdlog)
target_compile_definitions(dsim_dds PRIVATE
  DSIM_QOS_SOURCE="${PROJECT_SOURCE_DIR}/idl/dsim_qos.xml"
  DSIM_QOS_INSTALLED="${CMAKE_INSTALL_FULL_DATADIR}/dsim/dsim_qos.xml")

# The skeleton of the process mains (flags, security, signals, exit codes). Not installed: it
# needs CLI11, which the package does not export.
add_library(dsim_dds_process STATIC process.cc process.h process_flags.h)
add_library(dsim::dds_process ALIAS dsim_dds_process)
target_compile_options(dsim_dds_process PRIVATE ${DSIM_WARNINGS})
target_link_libraries(dsim_dds_process PUBLIC dsim::dds CLI11::CLI11 PRIVATE spdlog::spdlog)

dsim_add_test(NAME dds_test
  SOURCES test/fault_injection_test.cc test/participant_test.cc test/reject_counter_test.cc test/process_test.cc
    test/writer_test.cc
  LIBS dsim::dds dsim::dds_process dsim::idl spdlog::spdlog)
