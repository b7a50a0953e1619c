dsim_add_executable(NAME dsim SOURCES dsim_main.cc echo_command.cc echo_command.h command_command.cc command_command.h
    predict_commands.cc predict_commands.h check_command.cc check_command.h history_log.cc history_log.h status_command.cc status_command.h
    world_status.cc world_status.h topics_command.cc topics_command.h record_commands.cc record_commands.h
  LIBS dsim::physics dsim::sim_dds dsim::predictor dsim::predictor_dds dsim::render dsim::common CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json
    dsim::record dsim_bridge)
target_include_directories(dsim PRIVATE ${PROJECT_SOURCE_DIR})

if(DSIM_BUILD_TESTS)
  dsim_add_test(NAME cli_test SOURCES test/world_status_test.cc world_status.cc
    test/history_log_test.cc history_log.cc
    LIBS dsim::common nlohmann_json::nlohmann_json)
  target_include_directories(cli_test PRIVATE ${PROJECT_SOURCE_DIR})
endif()
