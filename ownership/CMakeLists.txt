# The ownership protocol of the nodes as plain logic (no DDS): claims and their order,
# membership and liveness, crash and orphan adoption, migration, the step gate and the freeze
# guard, the quorum guard; and the world checker an outside observer runs on the same claim order.
dsim_add_library(NAME dsim_ownership ALIAS ownership
  SOURCES
    claim_table.cc membership.cc adoption_rule.cc migration.cc step_gate.cc freeze_guard.cc world_checker.cc
    startup_claims.cc quorum_guard.cc
  HEADERS
    claim_table.h membership.h adoption_rule.h migration.h step_gate.h freeze_guard.h
    world_checker.h startup_claims.h quorum_guard.h
  PUBLIC_LIBS Eigen3::Eigen dsim::common dsim::balancer)

dsim_add_test(NAME ownership_test
  SOURCES
    test/claim_table_test.cc test/membership_test.cc test/adoption_rule_test.cc test/migration_test.cc
    test/step_gate_test.cc test/freeze_guard_test.cc test/world_checker_test.cc
    test/startup_claims_test.cc test/quorum_guard_test.cc
  LIBS dsim::ownership)
