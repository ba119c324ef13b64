# recording/: MCAP recordings of the DDS traffic (--record FILE.mcap): our own
# small MCAP writer and tolerant reader (mcap.dev/spec), and the recorder that
# takes every sample of the listed topics as CDR from its own thread.
find_package(ZLIB REQUIRED)  # crc32, the CRC the MCAP spec uses

add_library(lauv_recording
  src/mcap_writer.cpp
  src/mcap_reader.cpp
  src/dds_recorder.cpp
)
add_library(lauv::recording ALIAS lauv_recording)
target_include_directories(lauv_recording PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_definitions(lauv_recording PRIVATE LAUV_VERSION="${PROJECT_VERSION}")
target_link_libraries(lauv_recording PUBLIC lauv::dds lauv::idl
  PRIVATE ZLIB::ZLIB lauv::build_flags)
