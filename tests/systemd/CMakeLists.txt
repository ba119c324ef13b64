# tests/systemd/: the unit, its user, its system call filter, the rlimits it
# relies on instead of capabilities, and the installed layout
# (docs/deployment.md). Shell scripts: exit 77 = skipped, with the reason on
# stdout (a tool missing, or not root).
function(lauv_add_script_test name script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS systemd)
endfunction()

set(unit ${PROJECT_SOURCE_DIR}/systemd/lauvsimd.service)
set(config ${PROJECT_SOURCE_DIR}/config/lauvsimd.yaml)
lauv_add_script_test(systemd.unit_verify_and_security check_unit.sh
  ${unit} $<TARGET_FILE:lauvsimd> ${config} ${PROJECT_SOURCE_DIR}/systemd/lauvsimd-security.conf)
lauv_add_script_test(systemd.sysusers_creates_the_unit_user check_sysusers.sh
  ${PROJECT_SOURCE_DIR}/systemd/lauvsim.sysusers ${unit})
# The filter is about the production binary: a sanitizer runtime makes system
# calls of its own, and LeakSanitizer aborts under ptrace (strace), so this
# runs in the release build only.
if(NOT LAUV_SANITIZER)
  lauv_add_script_test(systemd.syscalls_within_the_filter check_syscalls.sh
    ${unit} $<TARGET_FILE:lauvsimd> ${config})
endif()
if(NOT LAUV_SANITIZER)  # the system call trace, as for lauvsimd above
  lauv_add_script_test(systemd.bridge_unit check_bridge_unit.sh
    ${PROJECT_SOURCE_DIR}/systemd/lauvsim-bridge.service $<TARGET_FILE:lauvsim-bridge> ${unit}
    ${PROJECT_SOURCE_DIR})
endif()
lauv_add_script_test(systemd.realtime_without_capabilities check_unprivileged_realtime.sh
  $<TARGET_FILE:lauvsimd> ${PROJECT_SOURCE_DIR}/config)
lauv_add_script_test(systemd.install_layout check_install.sh
  ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${CMAKE_INSTALL_PREFIX})
lauv_add_script_test(systemd.install_layout_prefix_usr check_install_usr.sh
  ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR} ${CMAKE_GENERATOR} $<TARGET_FILE:lauvsimd>)
