# lauvsim-console: its view model and text in-process; then the real console
# with lauvsimd and lauvsim-bridge as processes, in its script form and,
# driven through tmux, its screen.
lauv_add_test(console_view_test SOURCES console_view_test.cpp LIBS lauv::console_view)

foreach(t console_lines_test console_tmux_test)
  lauv_add_test(${t} SOURCES ${t}.cpp LIBS lauv::topics)
  target_compile_definitions(${t} PRIVATE LAUVSIMD_EXE="$<TARGET_FILE:lauvsimd>"
    BRIDGE_EXE="$<TARGET_FILE:lauvsim-bridge>" CONSOLE_EXE="$<TARGET_FILE:lauvsim-console>")
  add_dependencies(${t} lauvsimd lauvsim-bridge lauvsim-console)
endforeach()
