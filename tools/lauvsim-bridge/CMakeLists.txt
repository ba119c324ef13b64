# lauvsim-bridge: forwards a configured set of topics from the vehicle's DDS
# domain to a shore domain and the abort back, rate-limited, within a
# bandwidth budget (docs/shore.md). lauv_bridge_config is its configuration
# file (declared once, read through the model's configuration archives), a
# library of its own so that tests/bridge can check it without processes.
find_package(spdlog REQUIRED)
add_library(lauv_bridge_config STATIC bridge_config.cpp)
target_include_directories(lauv_bridge_config PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(lauv_bridge_config PUBLIC lauv::topics lauv::model PRIVATE lauv::build_flags)

add_executable(lauvsim-bridge
  main.cpp
  bridge.cpp
)
target_link_libraries(lauvsim-bridge PRIVATE
  lauv_bridge_config lauv::topics lauv::cli nlohmann_json::nlohmann_json spdlog::spdlog
  lauv::build_flags)
install(TARGETS lauvsim-bridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT lauvsim-shore)
