# cli/: the command-line conventions every lauvsim program shares (exit codes,
# parsing and its errors, the domain-id, vehicle-name and input-file checks).
add_library(lauv_cli src/command_line.cpp)
add_library(lauv::cli ALIAS lauv_cli)
target_include_directories(lauv_cli PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lauv_cli PUBLIC CLI11::CLI11 PRIVATE lauv::topics lauv::dds lauv::build_flags)
