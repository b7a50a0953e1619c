# The agoric offload rule (pure, no DDS) and a simulated cluster on the same code.
dsim_add_library(NAME dsim_balancer ALIAS balancer
  SOURCES offload_rule.cc cluster_sim.cc
  HEADERS offload_rule.h cluster_sim.h)

dsim_add_test(NAME balancer_test
  SOURCES test/offload_rule_test.cc test/cluster_sim_test.cc
  LIBS dsim::balancer)
