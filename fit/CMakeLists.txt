# fit/: a device profile fitted back from a recording (`lauvsim fit-timing`,
# `lauvsim fit-noise`, docs/drivers.md "Fitting a profile from a recording"):
# a CDR reader for the recorded samples (no DDS participant: it never touches
# the network), the hand-over time of each sample, the timing fit per topic,
# the Allan deviation and its noise terms, and a small SVG writer. It reads
# recordings through recording/; it knows nothing of the daemon or the drivers.
add_library(lauv_fit
  src/cdr_reader.cpp
  src/recorded_messages.cpp
  src/recorded_streams.cpp
  src/hand_over.cpp
  src/timing_fit.cpp
  src/allan_deviation.cpp
  src/loglog_svg.cpp
)
add_library(lauv::fit ALIAS lauv_fit)
target_include_directories(lauv_fit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lauv_fit PUBLIC lauv::recording PRIVATE lauv::build_flags)
