# The drum kit's synthesis and the player of SoundEvents (no DDS), and the sound_node process.
dsim_add_library(NAME dsim_sound ALIAS sound
  SOURCES synth.cc player.cc
  HEADERS synth.h player.h
  PUBLIC_LIBS nlohmann_json::nlohmann_json)

dsim_add_test(NAME sound_test SOURCES test/sound_test.cc LIBS dsim::sound)

# Real-time playback of a timeline on an ALSA device (no DDS).
dsim_add_library(NAME dsim_sound_alsa ALIAS sound_alsa
  SOURCES alsa_output.cc
  HEADERS alsa_output.h
  PUBLIC_LIBS dsim::sound
  PRIVATE_LIBS ALSA::ALSA)
dsim_add_test(NAME alsa_output_test SOURCES test/alsa_output_test.cc LIBS dsim::sound_alsa)

# The sound_node process as a class (dds/sound_node.h) and its thin main.
dsim_add_library(NAME dsim_sound_dds ALIAS sound_dds
  SOURCES dds/sound_node.cc
  HEADERS dds/sound_node.h
  PUBLIC_LIBS dsim::sound dsim::dds
  PRIVATE_LIBS dsim::sound_alsa dsim::idl dsim::wire dsim::common spdlog::spdlog)
dsim_add_executable(NAME sound_node SOURCES dds/sound_node_main.cc
  LIBS dsim::sound_dds dsim::dds_process spdlog::spdlog)

dsim_add_test(NAME sound_node_test SOURCES dds/test/sound_node_test.cc LIBS dsim::sound_dds dsim::idl dsim::common)
