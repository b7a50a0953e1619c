# Benchmark programs: they print figures (JSON) and fail only when they cannot run.
add_executable(physics_bench physics_bench.cc)
target_compile_options(physics_bench PRIVATE ${DSIM_WARNINGS})
target_compile_definitions(physics_bench PRIVATE DSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(physics_bench PRIVATE dsim::physics CLI11::CLI11 nlohmann_json::nlohmann_json)

if(benchmark_FOUND)
  add_executable(predictor_bench predictor_bench.cc)
  target_compile_options(predictor_bench PRIVATE ${DSIM_WARNINGS})
  target_link_libraries(predictor_bench PRIVATE dsim::predictor benchmark::benchmark)
endif()

add_executable(pose_latency pose_latency.cc)
target_compile_options(pose_latency PRIVATE ${DSIM_WARNINGS})
target_link_libraries(pose_latency PRIVATE dsim::predictor_dds CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(render_bench render_bench.cc)
target_compile_options(render_bench PRIVATE ${DSIM_WARNINGS})
target_compile_definitions(render_bench PRIVATE DSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(render_bench PRIVATE dsim::render dsim::physics CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(balance_sim balance_sim.cc)
target_compile_options(balance_sim PRIVATE ${DSIM_WARNINGS})
target_link_libraries(balance_sim PRIVATE dsim::balancer CLI11::CLI11 nlohmann_json::nlohmann_json)
