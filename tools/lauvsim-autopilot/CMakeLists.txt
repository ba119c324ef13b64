# lauvsim-autopilot: the example controller, a separate process that flies a
# mission file against the simulator's DDS topics (docs/autopilot.md).
# lauv_autopilot is its DDS-free part (mission and controller files, estimator,
# control laws), unit-tested on its own and against model::World.
add_library(lauv_autopilot
  src/mission.cpp
  src/plant_model.cpp
  src/estimator.cpp
  src/control_laws.cpp
  src/controller_file.cpp
  src/autopilot.cpp
)
add_library(lauv::autopilot ALIAS lauv_autopilot)
target_include_directories(lauv_autopilot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lauv_autopilot PUBLIC lauv::model PRIVATE lauv::build_flags)

add_executable(lauvsim-autopilot
  main.cpp
  autopilot_node.cpp
  summary_report.cpp
)
target_link_libraries(lauvsim-autopilot PRIVATE
  lauv::autopilot lauv::topics lauv::cli nlohmann_json::nlohmann_json lauv::build_flags)
install(TARGETS lauvsim-autopilot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT lauvsim-tools)
