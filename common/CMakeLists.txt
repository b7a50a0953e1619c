dsim_add_library(NAME dsim_common ALIAS common
  SOURCES check.cc cpu_clock.cc cpu_quota.cc json_util.cc
  HEADERS check.h claim_order.h cpu_clock.h cpu_quota.h json_util.h latency_histogram.h realtime.h stats.h
  PUBLIC_LIBS nlohmann_json::nlohmann_json)

dsim_add_test(NAME common_test
  SOURCES test/json_util_test.cc test/cpu_clock_test.cc test/cpu_quota_test.cc
    test/latency_histogram_test.cc
  LIBS dsim::common)
