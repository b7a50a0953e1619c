# The agoric offload rule (pure, no DDS), a simulated cluster on the same code, the load
# estimate a node publishes (median CPU time x share of its core), the per-object costs it
# weighs (the median of each object's last steps) and the meter that measures both on the
# stepping thread (schedstat, CPU clock, the CPU cgroup's quota).
dsim_add_library(NAME dsim_balancer ALIAS balancer
  SOURCES offload_rule.cc cluster_sim.cc load_estimator.cc object_cost.cc load_meter.cc
  HEADERS offload_rule.h cluster_sim.h load_estimator.h object_cost.h load_meter.h
  PUBLIC_LIBS dsim::common
  PRIVATE_LIBS spdlog::spdlog)

dsim_add_test(NAME balancer_test
  SOURCES test/offload_rule_test.cc test/cluster_sim_test.cc test/load_estimator_test.cc
    test/object_cost_test.cc
  LIBS dsim::balancer)

dsim_add_test(NAME load_meter_test SOURCES test/load_meter_test.cc LIBS dsim::balancer)
