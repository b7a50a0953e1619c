# Lead-time prediction (thesis chapter 3), no DDS: traces, Kalman filters, the multiple-model
# bank, the baselines, evaluation and Ceres calibration.
find_package(Ceres REQUIRED)

# The shipped default noise model, compiled in from its YAML file.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/default_noise.yaml)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/default_noise.yaml DSIM_DEFAULT_NOISE_YAML)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/gen/predictor/default_noise_yaml.h
  "// Generated from predictor/default_noise.yaml at configure time.\n#pragma once\nnamespace dsim::predictor {\ninline constexpr const char* kDefaultNoiseYaml = R\"dsimyaml(${DSIM_DEFAULT_NOISE_YAML})dsimyaml\";\n}\n")

dsim_add_library(NAME dsim_predictor ALIAS predictor
  SOURCES trace.cc kalman.cc noise_model.cc predictors.cc synthetic.cc evaluate.cc calibrate.cc contact.cc rhythm.cc rhythm_bank.cc stroke_templates.cc hit_eval.cc real_hits.cc lookahead.cc
  HEADERS trace.h kalman.h noise_model.h predictors.h synthetic.h evaluate.h calibrate.h contact.h rhythm.h rhythm_bank.h stroke_templates.h hit_eval.h hit_eval_json.h real_hits.h lookahead.h
  PUBLIC_LIBS Eigen3::Eigen dsim::musicworld
  PRIVATE_LIBS yaml-cpp Ceres::ceres)
target_include_directories(dsim_predictor PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/gen)
install(FILES default_noise.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/dsim)

dsim_add_test(NAME predictor_test
  SOURCES test/kalman_test.cc test/predictors_test.cc test/trace_test.cc test/calibrate_test.cc test/contact_test.cc test/hit_eval_test.cc test/real_hits_test.cc test/lookahead_test.cc test/rhythm_bank_test.cc test/stroke_templates_test.cc
  LIBS dsim::predictor)

# DDS glue and processes: sensor_source -> SensorSample -> predictor_node -> PredictedPose,
# PredictionEvent.
dsim_add_library(NAME dsim_predictor_dds ALIAS predictor_dds
  SOURCES dds/predictor_node.cc dds/prediction_wire.cc
  HEADERS dds/predictor_node.h dds/prediction_wire.h
  PUBLIC_LIBS dsim::predictor dsim::wire dsim::dds dsim::idl nlohmann_json::nlohmann_json
  PRIVATE_LIBS spdlog::spdlog)
dsim_add_executable(NAME predictor_node SOURCES dds/predictor_node_main.cc
  LIBS dsim::predictor_dds dsim::dds_process spdlog::spdlog)
dsim_add_executable(NAME sensor_source SOURCES dds/sensor_source_main.cc
  LIBS dsim::predictor_dds dsim::dds_process spdlog::spdlog)

dsim_add_test(NAME predictor_node_test SOURCES dds/test/predictor_node_test.cc dds/test/prediction_wire_test.cc
  LIBS dsim::predictor_dds)
