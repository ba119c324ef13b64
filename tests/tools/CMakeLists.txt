# Integration tests: run the real lauvsim binary and read what it prints.
lauv_add_test(tools_lauvsim_cli_test SOURCES lauvsim_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(tools_lauvsim_cli_test PRIVATE LAUVSIM_EXE="$<TARGET_FILE:lauvsim>")
add_dependencies(tools_lauvsim_cli_test lauvsim)
