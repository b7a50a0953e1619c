# dsim bridge: the Foxglove WebSocket protocol over Debian's websocketpp on standalone asio.
# bridge_protocol: the protocol state and the scene channels, no sockets and no DDS (unit-tested
# apart from the socket); dsim_bridge: the websocketpp server and the DDS participant.
find_package(websocketpp REQUIRED)  # libwebsocketpp-dev (header-only), with libasio-dev
find_package(Threads REQUIRED)

add_library(dsim_bridge_protocol STATIC
  protocol.cc protocol.h send_queue.cc send_queue.h handoff_queue.cc handoff_queue.h hub.cc hub.h static_files.cc static_files.h
  scene_channels.cc scene_channels.h)
target_compile_features(dsim_bridge_protocol PUBLIC cxx_std_17)
target_compile_options(dsim_bridge_protocol PRIVATE ${DSIM_WARNINGS})
target_include_directories(dsim_bridge_protocol PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dsim_bridge_protocol PUBLIC dsim::physics dsim::common PRIVATE nlohmann_json::nlohmann_json)

add_library(dsim_bridge STATIC bridge.cc bridge.h server.cc server.h process_memory.cc process_memory.h
  client_publisher.cc client_publisher.h)
target_compile_features(dsim_bridge PUBLIC cxx_std_17)
target_compile_options(dsim_bridge PRIVATE ${DSIM_WARNINGS})
target_include_directories(dsim_bridge PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(dsim_bridge SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR})
target_compile_definitions(dsim_bridge PRIVATE ASIO_STANDALONE)
target_link_libraries(dsim_bridge PUBLIC dsim_bridge_protocol dsim::sim_dds dsim::idl
  PRIVATE dsim::common dsim::wire dsim::sound nlohmann_json::nlohmann_json spdlog::spdlog Threads::Threads)

dsim_add_test(NAME bridge_test
  SOURCES test/protocol_test.cc test/send_queue_test.cc test/handoff_queue_test.cc test/hub_test.cc test/static_files_test.cc
    test/scene_channels_test.cc
  LIBS dsim_bridge_protocol nlohmann_json::nlohmann_json)

# Client publishing's checks of SensorSample and Command, and its counted writes on a domain
# of the test's own.
dsim_add_test(NAME bridge_client_publisher_test SOURCES test/client_publisher_test.cc
  LIBS dsim_bridge dsim::dds dsim::idl dsim::wire)

# websocketpp's memory per held frame, against the overhead the send budget counts.
dsim_add_test(NAME bridge_socket_memory_test SOURCES test/socket_frame_memory_test.cc
  LIBS dsim_bridge_protocol)
if(TARGET bridge_socket_memory_test)
  target_include_directories(bridge_socket_memory_test SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR})
  target_compile_definitions(bridge_socket_memory_test PRIVATE ASIO_STANDALONE)
endif()

# The Node client test (test/node/ws_bridge.test.mjs): Foxglove's client library against a
# running bridge on 3-node worlds; skipped only where node is not installed.
if(DSIM_BUILD_TESTS)
  add_test(NAME ws_bridge_node
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/run_node_test.sh ${CMAKE_BINARY_DIR}/test_node
      ${PROJECT_SOURCE_DIR}/test/node/ws_bridge.test.mjs)
  set_tests_properties(ws_bridge_node PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 600
    RESOURCE_LOCK sim_nodes
    ENVIRONMENT "DSIM_BIN_DIR=${CMAKE_BINARY_DIR}/bin;DSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};DSIM_TEST_TMP=${CMAKE_BINARY_DIR}/test_tmp")
endif()

# The latency client of launch_scripts/bridge_bench.sh.
if(DSIM_BUILD_BENCHMARKS)
  dsim_add_executable(NAME bridge_bench_client SOURCES bench_client.cc
    LIBS dsim::common CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
  target_include_directories(bridge_bench_client PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(bridge_bench_client SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR})
  target_compile_definitions(bridge_bench_client PRIVATE ASIO_STANDALONE)
endif()
