# Unit tests of lauv::daemon, in-process.
lauv_add_test(daemon_config_test SOURCES daemon_config_test.cpp LIBS lauv::daemon)
lauv_add_test(daemon_scenario_test SOURCES scenario_test.cpp LIBS lauv::daemon)
lauv_add_test(daemon_simulation_test SOURCES simulation_test.cpp LIBS lauv::daemon)
lauv_add_test(daemon_lockstep_test SOURCES lockstep_test.cpp LIBS lauv::daemon
  LABELS concurrency)
lauv_add_test(daemon_loop_runner_test SOURCES loop_runner_test.cpp LIBS lauv::daemon
  LABELS concurrency)
lauv_add_test(daemon_lockstep_coordinator_test SOURCES lockstep_coordinator_test.cpp
  LIBS lauv::daemon)

# Integration tests: run the real lauvsimd binary (fork/exec, output captured
# to files, every wait with a timeout). Those that drive its threads with
# signals and the notify socket are labelled concurrency, so the TSan build
# runs its daemon under TSan too.
function(lauv_add_lauvsimd_test name)
  lauv_add_test(${name} ${ARGN})
  target_compile_definitions(${name} PRIVATE LAUVSIMD_EXE="$<TARGET_FILE:lauvsimd>")
  add_dependencies(${name} lauvsimd)
endfunction()
lauv_add_lauvsimd_test(lauvsimd_config_error_test SOURCES lauvsimd_config_error_test.cpp)
lauv_add_lauvsimd_test(lauvsimd_determinism_test SOURCES lauvsimd_determinism_test.cpp
  LIBS nlohmann_json::nlohmann_json)
lauv_add_lauvsimd_test(lauvsimd_signal_test SOURCES lauvsimd_signal_test.cpp
  LIBS nlohmann_json::nlohmann_json LABELS concurrency)
lauv_add_lauvsimd_test(lauvsimd_notify_test SOURCES lauvsimd_notify_test.cpp
  LIBS nlohmann_json::nlohmann_json LABELS concurrency)
lauv_add_lauvsimd_test(lauvsimd_realtime_refusal_test SOURCES lauvsimd_realtime_refusal_test.cpp
  LIBS nlohmann_json::nlohmann_json)
# Over loopback DDS, from the test process: topics, noise, validity, failsafe,
# rejected commands, recordings (each test its own domain id).
lauv_add_lauvsimd_test(lauvsimd_dds_test SOURCES lauvsimd_dds_test.cpp
  LIBS lauv::topics lauv::recording)
# The example controller and the simulator, two processes in lock-step.
lauv_add_lauvsimd_test(lauvsimd_autopilot_test SOURCES lauvsimd_autopilot_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(lauvsimd_autopilot_test PRIVATE
  AUTOPILOT_EXE="$<TARGET_FILE:lauvsim-autopilot>")
add_dependencies(lauvsimd_autopilot_test lauvsim-autopilot)
lauv_add_test(daemon_fault_injection_test SOURCES fault_injection_test.cpp LIBS lauv::daemon)
# A second lauvsimd on the domain of a lock-step flight: refused, or run with
# the override while the autopilot keeps to its first daemon.
lauv_add_lauvsimd_test(second_simulator_test SOURCES second_simulator_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(second_simulator_test PRIVATE
  AUTOPILOT_EXE="$<TARGET_FILE:lauvsim-autopilot>")
add_dependencies(second_simulator_test lauvsim-autopilot)
