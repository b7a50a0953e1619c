# dsim bridge: the Foxglove WebSocket protocol over Debian's websocketpp on standalone asio.
# bridge_protocol: the protocol state and the scene channels, no sockets and no DDS (unit-tested
# apart from the socket); dsim_bridge: the websocketpp server and the DDS participant.
find_package(websocketpp REQUIRED)  # libwebsocketpp-dev (header-only), with libasio-dev
find_package(Threads REQUIRED)

add_library(dsim_bridge_protocol STATIC
  protocol.cc protocol.h send_queue.cc send_queue.h hub.cc hub.h static_files.cc static_files.h
  scene_channels.cc scene_channels.h)
target_compile_features(dsim_bridge_protocol PUBLIC cxx_std_17)
target_compile_options(dsim_bridge_protocol PRIVATE ${DSIM_WARNINGS})
target_include_directories(dsim_bridge_protocol PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dsim_bridge_protocol PUBLIC dsim::physics dsim::common PRIVATE nlohmann_json::nlohmann_json)

add_library(dsim_bridge STATIC bridge.cc bridge.h server.cc server.h)
target_compile_features(dsim_bridge PUBLIC cxx_std_17)
target_compile_options(dsim_bridge PRIVATE ${DSIM_WARNINGS})
target_include_directories(dsim_bridge PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(dsim_bridge SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR})
target_compile_definitions(dsim_bridge PRIVATE ASIO_STANDALONE)
target_link_libraries(dsim_bridge PUBLIC dsim_bridge_protocol dsim::sim_dds dsim::idl
  PRIVATE dsim::common nlohmann_json::nlohmann_json spdlog::spdlog Threads::Threads)

dsim_add_test(NAME bridge_test
  SOURCES test/protocol_test.cc test/send_queue_test.cc test/hub_test.cc test/static_files_test.cc
    test/scene_channels_test.cc
  LIBS dsim_bridge_protocol nlohmann_json::nlohmann_json)

# The latency client of launch_scripts/bridge_bench.sh.
if(DSIM_BUILD_BENCHMARKS)
  dsim_add_executable(NAME bridge_bench_client SOURCES bench_client.cc
    LIBS dsim::common CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
  target_include_directories(bridge_bench_client PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(bridge_bench_client SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR})
  target_compile_definitions(bridge_bench_client PRIVATE ASIO_STANDALONE)
endif()
