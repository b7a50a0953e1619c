# Benchmark programs: they print figures (JSON) and fail only when they cannot run. Not
# installed; in a sanitized build they get the sanitizers' options as every program does.
function(dsim_add_bench name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_compile_options(${name} PRIVATE ${DSIM_WARNINGS})
  target_compile_definitions(${name} PRIVATE DSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  dsim_link_sanitizer_options(${name})
endfunction()

dsim_add_bench(physics_bench LIBS dsim::physics CLI11::CLI11 nlohmann_json::nlohmann_json)
if(benchmark_FOUND)
  dsim_add_bench(predictor_bench LIBS dsim::predictor benchmark::benchmark)
endif()
dsim_add_bench(pose_latency LIBS dsim::predictor_dds CLI11::CLI11 nlohmann_json::nlohmann_json)
# Fast DDS's own round trip on the same type and QoS (launch_scripts/predictor_latency.sh --peers).
dsim_add_bench(dds_ping LIBS dsim::predictor_dds CLI11::CLI11 nlohmann_json::nlohmann_json)
# Fast DDS alone on sim_node's pattern of ModalStateBatch messages (launch_scripts/data_plane.sh).
dsim_add_bench(dds_mesh LIBS dsim::dds_process dsim::idl dsim::common CLI11::CLI11 nlohmann_json::nlohmann_json)
dsim_add_bench(render_bench LIBS dsim::render dsim::physics CLI11::CLI11 nlohmann_json::nlohmann_json)
dsim_add_bench(balance_sim LIBS dsim::balancer CLI11::CLI11 nlohmann_json::nlohmann_json)
# MCAP and SQLite write throughput of ModalState recordings (launch_scripts/bridge_bench.sh prints it).
dsim_add_bench(mcap_bench LIBS dsim::record dsim::idl CLI11::CLI11 nlohmann_json::nlohmann_json)
# MusicWorld on real drumming: sounds a lead ahead against a kit's MIDI hits, per method.
dsim_add_bench(musicworld_bench LIBS dsim::predictor CLI11::CLI11 nlohmann_json::nlohmann_json)
# The bank's RMS error over the best fixed baseline's on recorded traces (test/data, ARDrum takes).
dsim_add_bench(prediction_bench LIBS dsim::predictor CLI11::CLI11 nlohmann_json::nlohmann_json)
# The machine's own noise in the CPU time of fixed work (launch_scripts/balance_experiment.sh --noise-floor).
dsim_add_bench(work_noise LIBS dsim::common CLI11::CLI11 nlohmann_json::nlohmann_json)
