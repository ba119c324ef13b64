# Components: lauvsim-config (the daemon's files, package lauvsim), lauvsim-shore
# (the bridge's), lauvsim-tools (the autopilot's missions, the Foxglove layout):
# packaging/CMakeLists.txt.
# config/: the daemon's default configuration, the LAUV vehicle file and the
# example scenarios, installed as
#   <sysconfdir>/lauvsim/lauvsimd.yaml       (/etc/lauvsim/ for the prefix /usr)
#   <sysconfdir>/lauvsim/vehicles/lauv.yaml  (lauvsimd.yaml names it relative to itself)
#   <sysconfdir>/lauvsim/devices/lauv.yaml   (the LAUV's sensor and actuator driver profiles)
#   <sysconfdir>/lauvsim/cyclonedds/*.xml    (Cyclone DDS profiles for dds.profile)
#   <sysconfdir>/lauvsim/fastdds/*.xml       (Fast DDS profiles for ROS 2 nodes: docs/ros2.md)
#   <datadir>/lauvsim/scenarios/*.yaml       (/usr/share/lauvsim/scenarios/)
include(${PROJECT_SOURCE_DIR}/cmake/lauv_install_dirs.cmake)

# The scenarios are not next to the installed configuration: its commented
# example `scenario: scenarios/...` is given their installed folder.
lauv_install_rendered(${CMAKE_CURRENT_SOURCE_DIR}/lauvsimd.yaml
  ${LAUV_INSTALL_CONFIGDIR} lauvsimd.yaml lauvsim-config
  "scenario: scenarios/" "scenario: ${CMAKE_INSTALL_FULL_DATADIR}/lauvsim/scenarios/")
install(DIRECTORY vehicles/ DESTINATION ${LAUV_INSTALL_CONFIGDIR}/vehicles
  COMPONENT lauvsim-config FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY devices/ DESTINATION ${LAUV_INSTALL_CONFIGDIR}/devices
  COMPONENT lauvsim-config FILES_MATCHING PATTERN "*.yaml" PATTERN "*.hist")
install(FILES cyclonedds/vehicle-local.xml DESTINATION ${LAUV_INSTALL_CONFIGDIR}/cyclonedds
  COMPONENT lauvsim-config)
install(FILES cyclonedds/shore-link.xml DESTINATION ${LAUV_INSTALL_CONFIGDIR}/cyclonedds
  COMPONENT lauvsim-shore)
install(DIRECTORY fastdds/ DESTINATION ${LAUV_INSTALL_CONFIGDIR}/fastdds
  COMPONENT lauvsim-config FILES_MATCHING PATTERN "*.xml")
# lauvsim-bridge's profiles: <sysconfdir>/lauvsim/bridge/*.yaml (they name ../cyclonedds/)
install(DIRECTORY bridge/ DESTINATION ${LAUV_INSTALL_CONFIGDIR}/bridge
  COMPONENT lauvsim-shore FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY scenarios/ DESTINATION ${LAUV_INSTALL_SCENARIODIR}
  COMPONENT lauvsim-config FILES_MATCHING PATTERN "*.yaml")
# lauvsim-autopilot's example missions: <datadir>/lauvsim/missions/*.yaml
install(DIRECTORY missions/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lauvsim/missions
  COMPONENT lauvsim-tools FILES_MATCHING PATTERN "*.yaml")
# The Foxglove layout (docs/foxglove.md): data, not configuration.
install(FILES foxglove/lauvsim-layout.json DESTINATION ${CMAKE_INSTALL_DATADIR}/lauvsim/foxglove
  COMPONENT lauvsim-tools)
