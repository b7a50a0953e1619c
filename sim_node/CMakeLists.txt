# The node's components that need no DDS: each a class with its unit test in test/.
dsim_add_library(NAME dsim_sim_components ALIAS sim_components
  SOURCES music_agent.cc remote_states.cc command_book.cc ownership_agent.cc
  HEADERS music_agent.h remote_states.h command_book.h ownership_agent.h
  PUBLIC_LIBS dsim::musicworld dsim::ownership dsim::balancer dsim::physics dsim::wire dsim::idl)

dsim_add_test(NAME sim_components_test
  SOURCES test/music_agent_test.cc test/command_book_test.cc test/remote_states_test.cc
    test/ownership_agent_test.cc
  LIBS dsim::sim_components)

# DDS glue of the physics: the node (the physics is dsim::physics, in physics/; the
# participant seam is dsim::dds, in dds/).
dsim_add_library(NAME dsim_sim_dds ALIAS sim_dds
  SOURCES
    dds/sim_node.cc dds/endpoints.cc dds/publish.cc dds/receive.cc dds/ownership_glue.cc
    dds/commands.cc dds/lifecycle.cc dds/metrics.cc dds/musicworld_glue.cc
  HEADERS dds/sim_node.h
  PUBLIC_LIBS dsim::sim_components dsim::dds dsim::ownership dsim::physics dsim::wire dsim::idl nlohmann_json::nlohmann_json
  PRIVATE_LIBS dsim::balancer dsim::musicworld spdlog::spdlog)

# The endpoints open a participant on a domain of the test's own.
dsim_add_test(NAME sim_endpoints_test
  SOURCES test/endpoints_test.cc
  LIBS dsim::sim_dds dsim_test_util)

dsim_add_executable(NAME sim_node SOURCES sim_node_main.cc
  LIBS dsim::sim_dds dsim::dds_process spdlog::spdlog)
