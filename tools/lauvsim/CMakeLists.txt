# lauvsim: the command-line analysis tool. One file per subcommand.
add_executable(lauvsim
  main.cpp
  arguments.cpp
  report_format.cpp
  trim_command.cpp
  stability_command.cpp
  simulate_command.cpp
  record_command.cpp
  record_info_command.cpp
  recording_input.cpp
  fit_timing_command.cpp
  fit_noise_command.cpp
  fault_command.cpp
  campaign_command.cpp
)
target_link_libraries(lauvsim PRIVATE
  lauv::model lauv::recording lauv::fit lauv::topics lauv::cli lauv::campaign lauv::platform
  nlohmann_json::nlohmann_json lauv::build_flags)
# What `lauvsim campaign` starts and runs: this build's programs and report
# script while the trees are there, else the installed ones (lauvsim-tools).
target_compile_definitions(lauvsim PRIVATE
  LAUV_BUILT_LAUVSIMD="$<TARGET_FILE:lauvsimd>"
  LAUV_BUILT_AUTOPILOT="$<TARGET_FILE:lauvsim-autopilot>"
  LAUV_INSTALLED_LAUVSIMD="${CMAKE_INSTALL_FULL_SBINDIR}/lauvsimd"
  LAUV_INSTALLED_AUTOPILOT="${CMAKE_INSTALL_FULL_BINDIR}/lauvsim-autopilot"
  LAUV_SOURCE_REPORT="${PROJECT_SOURCE_DIR}/scripts/campaign-report"
  LAUV_INSTALLED_REPORT="${CMAKE_INSTALL_FULL_LIBEXECDIR}/lauvsim/campaign-report")
install(TARGETS lauvsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT lauvsim-tools)

install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/campaign-report
  DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/lauvsim COMPONENT lauvsim-tools)
