# A subscriber built with Eclipse Cyclone DDS on the project's IDL (Cyclone's idlc generates
# the C types from idl/*.idl): the other vendor of the interoperability test, and an example
# of a user's own DDS tool. Not installed.
idlc_generate(TARGET dsim_cyclone_types
  FILES ${PROJECT_SOURCE_DIR}/idl/ModalState.idl ${PROJECT_SOURCE_DIR}/idl/ObjectSpec.idl)
add_executable(cyclone_echo cyclone_echo.c)
target_link_libraries(cyclone_echo PRIVATE dsim_cyclone_types CycloneDDS::ddsc)
dsim_link_sanitizer_options(cyclone_echo)
