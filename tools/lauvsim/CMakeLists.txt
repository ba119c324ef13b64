# lauvsim: the command-line analysis tool. One file per subcommand.
add_executable(lauvsim
  main.cpp
  arguments.cpp
  report_format.cpp
  trim_command.cpp
  stability_command.cpp
  simulate_command.cpp
  record_info_command.cpp
  fault_command.cpp
)
target_link_libraries(lauvsim PRIVATE
  lauv::model lauv::recording lauv::topics lauv::cli nlohmann_json::nlohmann_json lauv::build_flags)
install(TARGETS lauvsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT lauvsim-tools)

