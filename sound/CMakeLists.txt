# The drum kit's synthesis and the player of SoundEvents (no DDS), and the sound_node process.
dsim_add_library(NAME dsim_sound ALIAS sound
  SOURCES synth.cc player.cc
  HEADERS synth.h player.h
  PUBLIC_LIBS nlohmann_json::nlohmann_json)

dsim_add_test(NAME sound_test SOURCES test/sound_test.cc LIBS dsim::sound)

dsim_add_executable(NAME sound_node SOURCES dds/sound_node_main.cc
  LIBS dsim::sound dsim::sim_dds dsim::idl dsim::common CLI11::CLI11 spdlog::spdlog)
