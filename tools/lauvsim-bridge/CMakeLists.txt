# lauvsim-bridge: forwards a configured set of topics from the vehicle's DDS
# domain to a shore domain and the abort back, rate-limited, within a
# bandwidth budget (docs/shore.md).
find_package(spdlog REQUIRED)
add_executable(lauvsim-bridge
  main.cpp
  bridge.cpp
  bridge_config.cpp
)
target_link_libraries(lauvsim-bridge PRIVATE
  lauv::topics lauv::model yaml-cpp CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog lauv::build_flags)
install(TARGETS lauvsim-bridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
