# The agoric offload rule (pure, no DDS), a simulated cluster on the same code, and the load
# estimate a node publishes (median CPU time x share of its core) and the per-object costs it
# weighs (the median of each object's last steps).
dsim_add_library(NAME dsim_balancer ALIAS balancer
  SOURCES offload_rule.cc cluster_sim.cc load_estimator.cc object_cost.cc
  HEADERS offload_rule.h cluster_sim.h load_estimator.h object_cost.h)

dsim_add_test(NAME balancer_test
  SOURCES test/offload_rule_test.cc test/cluster_sim_test.cc test/load_estimator_test.cc
    test/object_cost_test.cc
  LIBS dsim::balancer)
