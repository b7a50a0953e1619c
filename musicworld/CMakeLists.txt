# The MusicWorld strike policy (thesis 3.3-3.4), no DDS: strikes, cancellations and re-arms
# of drum sounds scheduled ahead, shared by sim_node and `dsim musicworld-eval`.
dsim_add_library(NAME dsim_musicworld ALIAS musicworld
  SOURCES strike_policy.cc
  HEADERS strike_policy.h
  PUBLIC_LIBS Eigen3::Eigen)

dsim_add_test(NAME musicworld_policy_test
  SOURCES test/strike_policy_test.cc
  LIBS dsim::musicworld)
