# The physics library lives in physics/; its old headers here forward to it.
# The world checker and the claim order live in ownership/; their old headers here forward.
install(FILES world_checker.h claim_order.h superquadric.h hex27_element.h modal_basis.h
  object_model.h modal_integrator.h broadphase.h scene.h world.h state_io.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dsim/sim_node)

# DDS glue of the physics: the node (the participant seam is dsim::dds, in dds/; its old
# headers here forward to it).
dsim_add_library(NAME dsim_sim_dds ALIAS sim_dds
  SOURCES
    dds/sim_node.cc dds/endpoints.cc dds/publish.cc dds/receive.cc dds/ownership_glue.cc
    dds/commands.cc dds/lifecycle.cc dds/metrics.cc dds/musicworld_glue.cc
  HEADERS dds/participant.h dds/fault_injection.h dds/wire.h dds/wire_json.h dds/sim_node.h
  PUBLIC_LIBS dsim::dds dsim::ownership dsim::physics dsim::wire dsim::idl nlohmann_json::nlohmann_json
  PRIVATE_LIBS dsim::balancer dsim::musicworld spdlog::spdlog)

dsim_add_executable(NAME sim_node SOURCES sim_node_main.cc
  LIBS dsim::sim_dds dsim::dds_process spdlog::spdlog)
