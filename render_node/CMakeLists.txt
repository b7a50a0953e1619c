# The OSMesa off-screen renderer (no DDS) and the render_node process.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

dsim_add_library(NAME dsim_render ALIAS render
  SOURCES renderer.cc offline.cc
  HEADERS renderer.h offline.h
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS dsim::physics PkgConfig::OSMESA PNG::PNG nlohmann_json::nlohmann_json)

dsim_add_test(NAME render_test
  SOURCES test/renderer_test.cc
  LIBS dsim::render dsim::physics)

# DDS glue: the render_node process.
dsim_add_library(NAME dsim_render_dds ALIAS render_dds
  SOURCES dds/render_node.cc
  HEADERS dds/render_node.h
  PUBLIC_LIBS dsim::render
  PRIVATE_LIBS dsim::dds dsim::wire dsim::physics dsim::idl spdlog::spdlog nlohmann_json::nlohmann_json)
dsim_add_executable(NAME render_node SOURCES dds/render_node_main.cc
  LIBS dsim::render_dds dsim::dds_process spdlog::spdlog)
