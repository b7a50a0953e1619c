dsim_add_executable(NAME dsim SOURCES dsim_main.cc
  LIBS dsim::physics dsim::common CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
