# idl/: the DDS message types, compiled with Cyclone's idlc into plain C
# structs (bounded strings and fixed arrays only: they cross threads by copy).

set(LAUV_IDL_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/lauv/msg/header.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/lauv/msg/sensors.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/lauv/msg/actuators.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/lauv/msg/simulation.idl)

idlc_generate(TARGET lauv_idl_generated FILES ${LAUV_IDL_FILES}
  BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR}
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}
  DEFAULT_EXTENSIBILITY final)

# One compiled copy of the generated code: idlc_generate's INTERFACE target
# would hand its .c files to every consumer to compile again.
get_target_property(_generated lauv_idl_generated INTERFACE_SOURCES)
add_library(lauv_idl STATIC ${_generated})
add_dependencies(lauv_idl lauv_idl_generated_generate)
target_include_directories(lauv_idl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
target_link_libraries(lauv_idl PUBLIC CycloneDDS::ddsc)
add_library(lauv::idl ALIAS lauv_idl)

# Which C struct, descriptor and scoped IDL name belong together, for every
# struct of the IDL files (lauv/idl/message_types.hpp): generated, so that no
# hand-kept list names the message types. Every lauvsim IDL file declares its
# structs at the start of a line inside module lauv { module msg { ... } }.
set(_traits "")
set(_includes "")
foreach(_f ${LAUV_IDL_FILES})
  file(READ ${_f} _text)
  if(NOT _text MATCHES "module lauv {[ \t\r\n]*module msg {")
    message(FATAL_ERROR "${_f}: lauvsim's IDL types live in module lauv::msg")
  endif()
  file(RELATIVE_PATH _rel ${CMAKE_CURRENT_SOURCE_DIR} ${_f})
  string(REGEX REPLACE "\\.idl$" ".h" _header ${_rel})
  string(APPEND _includes "#include \"${_header}\"\n")
  file(STRINGS ${_f} _structs REGEX "^struct [A-Za-z_][A-Za-z0-9_]*")
  foreach(_s IN LISTS _structs)
    string(REGEX REPLACE "^struct ([A-Za-z_][A-Za-z0-9_]*).*" "\\1" _name "${_s}")
    string(APPEND _traits "LAUV_IDL_MESSAGE_TYPE(${_name});\n")
  endforeach()
endforeach()
set(LAUV_IDL_INCLUDES "${_includes}")
set(LAUV_IDL_TRAITS "${_traits}")
configure_file(message_types.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/lauv/idl/message_types.hpp @ONLY)

# The IDL text itself, for recordings: an MCAP channel carries its schema.
# Preprocessor lines are dropped so the text is one self-contained definition;
# everything else is the files' bytes as idlc read them. The text is read
# whole and only ever used quoted: file(STRINGS) and list iteration would
# split it at every ';' and mangle non-ASCII bytes (the ², ρ, π of comments).
set(_schema "")
foreach(_f ${LAUV_IDL_FILES})
  file(READ ${_f} _text)
  string(REGEX REPLACE "\r\n" "\n" _text "${_text}")
  string(PREPEND _text "\n")
  string(REGEX REPLACE "\n#[^\n]*" "" _text "${_text}")
  string(REGEX REPLACE "^\n" "" _text "${_text}")
  string(APPEND _schema "${_text}")
endforeach()
if(_schema MATCHES "\\)lauvidl\"")
  message(FATAL_ERROR "the IDL text holds the raw-string delimiter of idl_schema.cpp.in")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LAUV_IDL_FILES})
set(LAUV_IDL_SCHEMA_TEXT "${_schema}")
configure_file(idl_schema.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/idl_schema.cpp @ONLY)
target_sources(lauv_idl PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/idl_schema.cpp)
target_include_directories(lauv_idl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
