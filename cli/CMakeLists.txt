dsim_add_executable(NAME dsim SOURCES dsim_main.cc echo_command.cc echo_command.h command_command.cc command_command.h
    predict_commands.cc predict_commands.h check_command.cc check_command.h
  LIBS dsim::physics dsim::sim_dds dsim::predictor dsim::predictor_dds dsim::render dsim::common CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
target_include_directories(dsim PRIVATE ${PROJECT_SOURCE_DIR})
