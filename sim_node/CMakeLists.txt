# The physics library (no DDS): modal dynamics of superquadrics, implicit-function
# collision, constraints, scenes.
dsim_add_library(NAME dsim_physics ALIAS physics
  SOURCES
    superquadric.cc hex27_element.cc modal_basis.cc object_model.cc modal_integrator.cc
    broadphase.cc scene.cc world.cc state_io.cc world_checker.cc
  HEADERS
    superquadric.h hex27_element.h modal_basis.h object_model.h modal_integrator.h
    broadphase.h scene.h world.h state_io.h world_checker.h claim_order.h
  PUBLIC_LIBS Eigen3::Eigen dsim::common
  PRIVATE_LIBS fcl yaml-cpp)

dsim_add_test(NAME physics_test
  SOURCES
    test/superquadric_test.cc test/hex27_element_test.cc test/modal_basis_test.cc
    test/object_model_test.cc test/modal_integrator_test.cc test/scene_test.cc
    test/world_test.cc test/narrowphase_fcl_test.cc test/scenes_test.cc test/world_checker_test.cc
  LIBS dsim::physics fcl)

# DDS glue of the physics: wire conversions and the node (the participant seam is dsim::dds, in
# dds/; its old headers here forward to it).
dsim_add_library(NAME dsim_sim_dds ALIAS sim_dds
  SOURCES dds/wire.cc dds/wire_json.cc dds/sim_node.cc dds/musicworld_glue.cc
  HEADERS dds/participant.h dds/fault_injection.h dds/wire.h dds/wire_json.h dds/sim_node.h
  PUBLIC_LIBS dsim::dds dsim::physics dsim::idl nlohmann_json::nlohmann_json
  PRIVATE_LIBS dsim::balancer dsim::musicworld spdlog::spdlog)

dsim_add_executable(NAME sim_node SOURCES sim_node_main.cc
  LIBS dsim::sim_dds dsim::dds_process spdlog::spdlog)
