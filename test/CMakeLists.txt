# Tests that run the project's processes and scripts (multi-process tests live here).

# Every C++ source formatted as .clang-format says (Google style, 100 columns).
add_test(NAME format_check COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_format.sh)
set_tests_properties(format_check PROPERTIES LABELS lint)
add_library(dsim_test_util STATIC support/process_util.cc support/process_util.h
  support/sim_node_args.cc support/sim_node_args.h)
target_include_directories(dsim_test_util PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dsim_test_util PUBLIC GTest::gtest nlohmann_json::nlohmann_json)
target_compile_definitions(dsim_test_util PUBLIC
  DSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")

dsim_add_test(NAME dsim_cli_test SOURCES dsim_cli_test.cc
  LIBS dsim_test_util nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(dsim_cli_test dsim)

# The installed package: cmake --install into a scratch prefix, then configure, build and
# run a small consumer project that uses find_package(dsim).
set(consumer_flags "")
if(DSIM_SANITIZE)
  set(consumer_flags "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=${DSIM_SANITIZE}")
endif()
add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DDSIM_BUILD=${CMAKE_BINARY_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/package_consumer
    -DWORK=${CMAKE_BINARY_DIR}/test_tmp/package_consumer
    -DSCENE=${PROJECT_SOURCE_DIR}/scenes/bench_25.yaml
    -DSANITIZER_FLAGS=${consumer_flags}
    -DSANITIZER_DIR=${PROJECT_SOURCE_DIR}/tools/sanitizers
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer/run.cmake)
# Not beside the multi-process timing tests: compiling loads both cores.
set_tests_properties(package_consumer PROPERTIES LABELS integration TIMEOUT 600 RESOURCE_LOCK sim_nodes)

dsim_add_test(NAME distributed_test LOCK sim_nodes SOURCES distributed_test.cc
  LIBS dsim_test_util dsim::record nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(distributed_test sim_node dsim render_node)

dsim_add_test(NAME own_start_test LOCK sim_nodes SOURCES own_start_test.cc
  LIBS dsim_test_util nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(own_start_test sim_node dsim)

dsim_add_test(NAME mcap_record_test LOCK sim_nodes SOURCES mcap_record_test.cc
  LIBS dsim_test_util dsim::record nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(mcap_record_test sim_node dsim)

# Three SimNodes in one binary (the class's in-process lifecycle) on one domain.
dsim_add_test(NAME inprocess_nodes_test LOCK sim_nodes SOURCES inprocess_nodes_test.cc
  LIBS dsim_test_util dsim::sim_dds dsim::physics nlohmann_json::nlohmann_json LABELS integration)

dsim_add_test(NAME foreign_input_test LOCK sim_nodes SOURCES foreign_input_test.cc
  LIBS dsim_test_util dsim::sim_dds nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(foreign_input_test sim_node dsim)

dsim_add_test(NAME security_test LOCK sim_nodes SOURCES security_test.cc
  LIBS dsim_test_util dsim::record nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(security_test sim_node dsim)

if(TARGET cyclone_echo)
  dsim_add_test(NAME interop_test LOCK sim_nodes SOURCES interop_test.cc
    LIBS dsim_test_util nlohmann_json::nlohmann_json LABELS integration)
  add_dependencies(interop_test sim_node dsim cyclone_echo)
endif()

dsim_add_test(NAME multihost_test LOCK sim_nodes SOURCES multihost_test.cc
  LIBS dsim_test_util nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(multihost_test sim_node)

dsim_add_test(NAME predictor_pipeline_test LOCK sim_nodes SOURCES predictor_pipeline_test.cc
  LIBS dsim_test_util nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(predictor_pipeline_test predictor_node sensor_source dsim)

dsim_add_test(NAME musicworld_test LOCK sim_nodes SOURCES musicworld_test.cc
  LIBS dsim_test_util nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(musicworld_test sim_node predictor_node sensor_source sound_node dsim)

dsim_add_test(NAME render_node_test LOCK sim_nodes SOURCES render_node_test.cc
  LIBS dsim_test_util dsim::render dsim::sim_dds nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(render_node_test render_node sim_node dsim)

dsim_add_test(NAME scripts_test LOCK sim_nodes SOURCES scripts_test.cc
  LIBS dsim_test_util dsim::render dsim::predictor dsim::sound nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(scripts_test sim_node dsim predictor_node sensor_source render_node sound_node)

# The 2-minute soak (launch_scripts/soak.sh: kills, freezes, 10 % loss and 2 +- 1 ms delay on
# 4 nodes, dsim check watching): alone, as its faults are timed and it loads both cores.
add_test(NAME soak_two_minutes
  COMMAND bash ${PROJECT_SOURCE_DIR}/launch_scripts/soak.sh --minutes 2 --out ${CMAKE_BINARY_DIR}/test_tmp/soak)
set_tests_properties(soak_two_minutes PROPERTIES LABELS "integration;soak" TIMEOUT 300 RUN_SERIAL TRUE
  ENVIRONMENT "DSIM_BUILD_DIR=${CMAKE_BINARY_DIR};DSIM_SKIP_INSTALL=1")

# The balance report's wait-based judgement on synthetic metrics (tools/balance_report_test.py).
add_test(NAME BalanceReport.WaitJudgementOnSyntheticMetrics
         COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/balance_report_test.py)

# The partition history checker's properties on synthetic histories (tools/partition_check_test.py).
add_test(NAME PartitionCheck.PropertiesOnSyntheticHistories
         COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/partition_check_test.py)
set_tests_properties(PartitionCheck.PropertiesOnSyntheticHistories PROPERTIES LABELS unit)

# Network partitions of a world of 4 sim_nodes in network namespaces, checked from a history
# (test/partition/partition_test.py; needs root and ip netns, skipped otherwise).
foreach(scenario two_two three_one one_one_two one_way flapping during_migration heal_after_adoption)
  string(REPLACE "_" ";" words ${scenario})
  set(name "")
  foreach(w ${words})
    string(SUBSTRING ${w} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${w} 1 -1 rest)
    string(APPEND name ${first}${rest})
  endforeach()
  add_test(NAME Partition.${name}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/partition/partition_test.py
             --bin ${CMAKE_BINARY_DIR}/bin --scenario ${scenario}
             --work ${CMAKE_BINARY_DIR}/test_tmp/partition/${scenario})
  set_tests_properties(Partition.${name} PROPERTIES LABELS integration RESOURCE_LOCK sim_nodes
                       TIMEOUT 150 SKIP_RETURN_CODE 77)
endforeach()
# The wrapper for people (launch_scripts/partition.sh), once on one scenario.
add_test(NAME PartitionScript.RunsOneScenarioAndPrintsItsReport
  COMMAND bash ${PROJECT_SOURCE_DIR}/launch_scripts/partition.sh --scenario three_one --runs 1
    --out ${CMAKE_BINARY_DIR}/test_tmp/partition_script)
set_tests_properties(PartitionScript.RunsOneScenarioAndPrintsItsReport PROPERTIES
  LABELS integration RESOURCE_LOCK sim_nodes TIMEOUT 150 SKIP_RETURN_CODE 77
  ENVIRONMENT "DSIM_BUILD_DIR=${CMAKE_BINARY_DIR};DSIM_SKIP_INSTALL=1")
