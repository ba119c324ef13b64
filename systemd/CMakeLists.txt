# systemd/: how lauvsimd runs on the vehicle (docs/deployment.md).
#   lauvsimd.service  the unit; the file here names the Debian paths and is the
#                     one `systemd-analyze verify/security` check (tests/systemd)
#   lauvsim.sysusers  its system user, installed as sysusers.d/lauvsim.conf
#   lauvsimd.default  /etc/default/lauvsimd, extra command-line options
#   lauvsim-bridge.service  the shore bridge's unit (docs/shore.md)
# No tmpfiles.d file: the unit's StateDirectory=/LogsDirectory= create
# /var/lib/lauvsim and /var/log/lauvsim with the right owner at each start.
include(${PROJECT_SOURCE_DIR}/cmake/lauv_install_dirs.cmake)

lauv_install_rendered(${CMAKE_CURRENT_SOURCE_DIR}/lauvsimd.service
  ${LAUV_INSTALL_UNITDIR} lauvsimd.service lauvsim-systemd)
install(FILES lauvsim.sysusers DESTINATION ${LAUV_INSTALL_SYSUSERSDIR}
  RENAME lauvsim.conf COMPONENT lauvsim-systemd)
lauv_install_rendered(${CMAKE_CURRENT_SOURCE_DIR}/lauvsimd.default
  ${LAUV_INSTALL_DEFAULTDIR} lauvsimd lauvsim-systemd)
install(FILES ${PROJECT_SOURCE_DIR}/docs/deployment.md
  DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT lauvsim-systemd)

# The bridge is in the package lauvsim-shore, which can be installed without
# lauvsim: it brings the same user definition (identical lines in two sysusers
# files create one user).
lauv_install_rendered(${CMAKE_CURRENT_SOURCE_DIR}/lauvsim-bridge.service
  ${LAUV_INSTALL_UNITDIR} lauvsim-bridge.service lauvsim-shore
  "/usr/bin/lauvsim-bridge" "${CMAKE_INSTALL_FULL_BINDIR}/lauvsim-bridge")
install(FILES lauvsim.sysusers DESTINATION ${LAUV_INSTALL_SYSUSERSDIR}
  RENAME lauvsim-shore.conf COMPONENT lauvsim-shore)
install(FILES ${PROJECT_SOURCE_DIR}/docs/shore.md
  DESTINATION ${CMAKE_INSTALL_DOCDIR}-shore COMPONENT lauvsim-shore)
