# The example controller: its mission and controller files, control laws and the closed loop
# against model::World (in process); the process itself over DDS against a
# stand-in for the daemon's side of the lock-step protocol.
lauv_add_test(autopilot_mission_test SOURCES mission_test.cpp LIBS lauv::autopilot)
lauv_add_test(autopilot_controller_file_test SOURCES controller_file_test.cpp LIBS lauv::autopilot)
lauv_add_test(autopilot_control_laws_test SOURCES control_laws_test.cpp LIBS lauv::autopilot)
lauv_add_test(autopilot_estimator_test SOURCES estimator_test.cpp LIBS lauv::autopilot)
lauv_add_test(autopilot_sequencing_test SOURCES autopilot_test.cpp LIBS lauv::autopilot)
lauv_add_test(autopilot_closed_loop_test SOURCES closed_loop_test.cpp LIBS lauv::autopilot)
lauv_add_test(autopilot_process_test SOURCES autopilot_process_test.cpp
  LIBS lauv::autopilot lauv::topics nlohmann_json::nlohmann_json)
target_compile_definitions(autopilot_process_test PRIVATE
  LAUVSIM_AUTOPILOT_EXE="$<TARGET_FILE:lauvsim-autopilot>")
add_dependencies(autopilot_process_test lauvsim-autopilot)
