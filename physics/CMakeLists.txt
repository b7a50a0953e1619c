# The physics library (no DDS): modal dynamics of superquadrics, implicit-function
# collision, constraints, scenes.
dsim_add_library(NAME dsim_physics ALIAS physics
  SOURCES
    superquadric.cc hex27_element.cc modal_basis.cc object_model.cc modal_integrator.cc
    broadphase.cc scene.cc partition.cc world.cc state_io.cc cost_timer.cc
  HEADERS
    superquadric.h hex27_element.h modal_basis.h object_model.h modal_integrator.h
    broadphase.h scene.h partition.h world.h state_io.h ballistic.h cost_timer.h
  PUBLIC_LIBS Eigen3::Eigen dsim::common
  PRIVATE_LIBS fcl yaml-cpp)

dsim_add_test(NAME physics_test
  SOURCES
    test/superquadric_test.cc test/hex27_element_test.cc test/modal_basis_test.cc
    test/object_model_test.cc test/modal_integrator_test.cc test/scene_test.cc
    test/world_test.cc test/narrowphase_fcl_test.cc test/scenes_test.cc test/broadphase_test.cc
    test/cost_timer_test.cc test/remote_culling_test.cc test/partition_test.cc
  LIBS dsim::physics fcl)
