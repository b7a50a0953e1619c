# A user's own tool built against an installed dsim.
cmake_minimum_required(VERSION 3.22)
project(dsim_consumer LANGUAGES CXX)
find_package(dsim REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE dsim::physics dsim::idl dsim::render)
