# The wire: conversions between the physics' and the predictor's structs and the DDS types,
# the validation of everything received (ValidateModalState, ValidatePredictedPose, ...), and
# the JSON form of every type (dsim echo, record). No DDS entities: only the generated types.
dsim_add_library(NAME dsim_wire ALIAS wire
  SOURCES wire.cc wire_json.cc predictor_wire.cc
  HEADERS wire.h wire_json.h predictor_wire.h
  PUBLIC_LIBS dsim::physics dsim::predictor dsim::idl nlohmann_json::nlohmann_json)

dsim_add_test(NAME wire_test
  SOURCES test/predictor_wire_test.cc
  LIBS dsim::wire)
