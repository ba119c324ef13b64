# daemon/: lauvsimd, the process that runs on the vehicle.
find_package(spdlog REQUIRED)

add_library(lauv_daemon
  src/daemon_config.cpp
  src/fault_request.cpp
  src/scenario.cpp
  src/simulation.cpp
  src/lockstep_gate.cpp
  src/telemetry.cpp
  src/trace_writer.cpp
  src/loop_runner.cpp
  src/realtime_setup.cpp
  src/logging.cpp
  src/lockstep_coordinator.cpp
  src/sample_publisher.cpp
  src/command_receiver.cpp
  src/dds_interface.cpp
  src/other_simulators.cpp
  src/output_pump.cpp
  src/supervisor.cpp
  src/run_summary.cpp
  src/daemon.cpp
)
add_library(lauv::daemon ALIAS lauv_daemon)
target_include_directories(lauv_daemon PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lauv_daemon
  PUBLIC lauv::topics lauv::ros2 lauv::recording lauv::model lauv::platform lauv::cli nlohmann_json::nlohmann_json
    spdlog::spdlog
  PRIVATE lauv::build_flags PkgConfig::SYSTEMD)
target_compile_definitions(lauv_daemon PRIVATE LAUVSIM_VERSION="${PROJECT_VERSION}")

add_executable(lauvsimd src/main.cpp)
target_link_libraries(lauvsimd PRIVATE lauv::daemon lauv::cli lauv::build_flags)
install(TARGETS lauvsimd RUNTIME DESTINATION ${CMAKE_INSTALL_SBINDIR} COMPONENT lauvsim-daemon)
