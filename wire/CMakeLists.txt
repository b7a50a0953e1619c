# The wire (namespace dsim::wire): conversions between the physics' structs and the DDS types,
# the validation of everything received (FromModalState, ValidateSensorSample, ...), the world
# as a subscriber of ObjectSpec and ModalState sees it (RemoteWorld: render_node, dsim bridge),
# and the JSON form of every type (dsim echo, record). No DDS entities: only the generated types.
# The predictor's outputs as samples are predictor/dds/'s (prediction_wire.h).
dsim_add_library(NAME dsim_wire ALIAS wire
  SOURCES wire.cc wire_json.cc predictor_wire.cc remote_world.cc
  HEADERS wire.h wire_json.h predictor_wire.h remote_world.h
  PUBLIC_LIBS dsim::physics dsim::idl dsim::common nlohmann_json::nlohmann_json)

dsim_add_test(NAME wire_test
  SOURCES test/predictor_wire_test.cc test/remote_world_test.cc
  LIBS dsim::wire)
