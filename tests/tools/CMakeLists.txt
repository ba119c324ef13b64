# Integration tests: run the real lauvsim binary and read what it prints.
lauv_add_test(tools_lauvsim_cli_test SOURCES lauvsim_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(tools_lauvsim_cli_test PRIVATE LAUVSIM_EXE="$<TARGET_FILE:lauvsim>")
add_dependencies(tools_lauvsim_cli_test lauvsim)

# Every program against docs/cli.md: the exit code of each bad start, and each --help shown.
add_test(NAME tools.cli_conventions
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_conventions_test.py
                 ${PROJECT_SOURCE_DIR}/docs/cli.md ${PROJECT_SOURCE_DIR}
                 lauvsimd=$<TARGET_FILE:lauvsimd>
                 lauvsim=$<TARGET_FILE:lauvsim>
                 lauvsim-autopilot=$<TARGET_FILE:lauvsim-autopilot>
                 lauvsim-bridge=$<TARGET_FILE:lauvsim-bridge>
                 lauvsim-console=$<TARGET_FILE:lauvsim-console>
                 lauvsim-foxglove=$<TARGET_FILE:lauvsim-foxglove>
                 lauvsim-rt-timer=$<TARGET_FILE:lauvsim-rt-timer>
                 lauvsim-rt-loop=$<TARGET_FILE:lauvsim-rt-loop>
                 lauvsim-rt-dds=$<TARGET_FILE:lauvsim-rt-dds>)
set_tests_properties(tools.cli_conventions PROPERTIES TIMEOUT 300)

# lauvsim fault against a running lauvsimd, over loopback DDS.
# Its domain + 1 (231) is "a domain without a daemon"; tests/fit's recorder test runs one there.
lauv_add_test(tools_lauvsim_fault_test SOURCES lauvsim_fault_test.cpp RESOURCE_LOCK dds_domain_231)
target_compile_definitions(tools_lauvsim_fault_test PRIVATE
  LAUVSIM_EXE="$<TARGET_FILE:lauvsim>" LAUVSIMD_EXE="$<TARGET_FILE:lauvsimd>")
add_dependencies(tools_lauvsim_fault_test lauvsim lauvsimd)
