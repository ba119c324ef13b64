# dds/: small RAII wrappers over the Cyclone DDS C API, the QoS of each kind
# of stream and the topic catalogue, shared by the daemon and every tool.
add_library(lauv_dds
  src/dds_error.cpp
  src/domain.cpp
  src/qos.cpp
  src/topics.cpp
  src/endpoint.cpp
  src/serialized_reader.cpp
  src/security.cpp
  src/discovery.cpp
)
add_library(lauv::dds ALIAS lauv_dds)
target_include_directories(lauv_dds PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lauv_dds PUBLIC lauv::idl lauv::platform CycloneDDS::ddsc
  PRIVATE lauv::build_flags)

# Debian's libddsc0debian installs Cyclone's security plugins in a folder of
# their own, outside the library path: they are loaded by full name.
set(LAUV_DDS_SECURITY_PLUGIN_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian"
  CACHE PATH "where libdds_security_auth.so and its siblings are")
target_compile_definitions(lauv_dds PRIVATE
  LAUV_DDS_SECURITY_PLUGIN_DIR="${LAUV_DDS_SECURITY_PLUGIN_DIR}")
