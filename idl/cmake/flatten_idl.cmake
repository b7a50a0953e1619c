# Writes OUT: a C++ source defining dsim::topics::detail::kSchema<Type> for each type of TYPES,
# each the type's IDL file from IDL_DIR with every #include "X.idl" replaced by X.idl's text
# (recursively, each file once), so that the schema is one self-contained text.
# Run as: cmake -DIDL_DIR=.. -DTYPES="A;B" -DOUT=.. -P flatten_idl.cmake
# The file is read whole and only its #include lines are matched: a CMake list of its lines
# would merge every line after a comment with an unbalanced "[" (e.g. "in [0, 0.5)").
function(dsim_flatten file out_var)
  set(seen ${ARGN})
  file(READ ${IDL_DIR}/${file} text)
  string(REGEX MATCHALL "#include \"[A-Za-z0-9_]+\\.idl\"[^\n]*\n" directives "${text}")
  foreach(directive IN LISTS directives)
    string(REGEX REPLACE "^#include \"([A-Za-z0-9_]+\\.idl)\".*$" "\\1" inc "${directive}")
    set(inc_text "")
    list(FIND seen ${inc} found)
    if(found EQUAL -1)
      list(APPEND seen ${inc})
      dsim_flatten(${inc} inc_text ${seen})
    endif()
    string(REPLACE "${directive}" "${inc_text}" text "${text}")
  endforeach()
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

set(src "// Generated from idl/*.idl by idl/cmake/flatten_idl.cmake; do not edit.\n")
string(APPEND src "namespace dsim::topics::detail {\n")
foreach(type IN LISTS TYPES)
  dsim_flatten(${type}.idl text ${type}.idl)
  string(APPEND src "extern const char* const kSchema${type};\n")
  string(APPEND src "const char* const kSchema${type} = R\"dsimidl(${text})dsimidl\";\n")
endforeach()
string(APPEND src "}  // namespace dsim::topics::detail\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
else()
  set(old "")
endif()
if(NOT old STREQUAL src)
  file(WRITE ${OUT} "${src}")
endif()
