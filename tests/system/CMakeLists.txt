# tests/system/: the Debian packages (packaging/) judged by lintian, then
# installed with apt into a booted Debian 12 container with systemd as PID 1
# and checked there (check.sh, docs/deployment.md). Label "system": not part
# of the release preset's run; `ctest --preset system` (make test-system)
# runs them one after the other, in the order below.
add_executable(lauvsim-syscall-probe syscall_probe.c)
target_link_options(lauvsim-syscall-probe PRIVATE -static)
set_target_properties(lauvsim-syscall-probe PROPERTIES OUTPUT_NAME syscall_probe
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/probe)

set(state ${CMAKE_CURRENT_BINARY_DIR}/state)
set(debs ${CMAKE_CURRENT_BINARY_DIR}/debs)
set(upgrade ${CMAKE_CURRENT_BINARY_DIR}/debs-upgrade)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check.sh)

function(lauv_system_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "COMMAND;PROPERTIES" ${ARGN})
  add_test(NAME system.${name} COMMAND ${ARG_COMMAND})
  set_tests_properties(system.${name} PROPERTIES LABELS system RUN_SERIAL ON
    SKIP_RETURN_CODE 77 TIMEOUT ${ARG_TIMEOUT} ${ARG_PROPERTIES})
endfunction()

# The packages of this build tree, and the same again as revision 2 for the upgrade.
lauv_system_test(packages TIMEOUT 300
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_packages.sh ${CMAKE_CPACK_COMMAND}
    ${PROJECT_BINARY_DIR}/CPackConfig.cmake ${debs} ${upgrade}
  PROPERTIES FIXTURES_SETUP system_debs)
lauv_system_test(lintian TIMEOUT 600
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_lintian.sh ${debs}
  PROPERTIES FIXTURES_REQUIRED system_debs)
lauv_system_test(boot TIMEOUT 900
  COMMAND bash ${check} boot ${state} ${debs} ${upgrade} $<TARGET_FILE:lauvsim-syscall-probe>
  PROPERTIES FIXTURES_SETUP system_container FIXTURES_REQUIRED system_debs
    DEPENDS system.lintian)
set(previous system.boot)
foreach(c install ready_after_notify status_line watchdog_restart journal_priorities
    sandbox_writes capabilities syscall_filter realtime_limits stop_clean_recording
    credentials upgrade_keeps_config realtime_60s_figures purge)
  lauv_system_test(${c} TIMEOUT 300 COMMAND bash ${check} ${c} ${state}
    PROPERTIES FIXTURES_REQUIRED system_container DEPENDS ${previous})
  set(previous system.${c})
endforeach()
lauv_system_test(shutdown TIMEOUT 120 COMMAND bash ${check} shutdown ${state}
  PROPERTIES FIXTURES_CLEANUP system_container)
