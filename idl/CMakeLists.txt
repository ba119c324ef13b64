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

# The IDL text itself, for recordings: an MCAP channel carries its schema.
# Preprocessor lines are dropped so the text is one self-contained definition.
set(_schema "")
foreach(_f ${LAUV_IDL_FILES})
  file(STRINGS ${_f} _lines)
  foreach(_l IN LISTS _lines)
    if(NOT _l MATCHES "^#")
      string(APPEND _schema "${_l}\n")
    endif()
  endforeach()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LAUV_IDL_FILES})
set(LAUV_IDL_SCHEMA_TEXT "${_schema}")
configure_file(idl_schema.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/idl_schema.cpp @ONLY)
target_sources(lauv_idl PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/idl_schema.cpp)
target_include_directories(lauv_idl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
