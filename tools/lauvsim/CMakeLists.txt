# lauvsim: the command-line analysis tool. One file per subcommand.
add_executable(lauvsim
  main.cpp
  arguments.cpp
  report_format.cpp
  trim_command.cpp
  stability_command.cpp
  simulate_command.cpp
  record_info_command.cpp
)
target_link_libraries(lauvsim PRIVATE
  lauv::model lauv::recording lauv::cli nlohmann_json::nlohmann_json lauv::build_flags)
install(TARGETS lauvsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The LAUV's vehicle file used without --vehicle (arguments.hpp): the installed
# one for the installed binary, the tree's for the one in the build folder.
include(${PROJECT_SOURCE_DIR}/cmake/lauv_install_dirs.cmake)
target_compile_definitions(lauvsim PRIVATE
  LAUV_INSTALLED_BINDIR="${CMAKE_INSTALL_FULL_BINDIR}"
  LAUV_INSTALLED_VEHICLE_FILE="${CMAKE_INSTALL_FULL_SYSCONFDIR}/lauvsim/vehicles/lauv.yaml"
  LAUV_SOURCE_VEHICLE_FILE="${PROJECT_SOURCE_DIR}/config/vehicles/lauv.yaml")
