# lauvsim-bridge's configuration file, read and validated in process.
lauv_add_test(bridge_config_test SOURCES bridge_config_test.cpp LIBS lauv_bridge_config)

# lauvsim-bridge between real processes: lauvsimd on a vehicle domain, the
# bridge to a shore domain, the test reading and writing on both.
lauv_add_test(lauvsim_bridge_test SOURCES lauvsim_bridge_test.cpp
  LIBS lauv::topics nlohmann_json::nlohmann_json)
target_compile_definitions(lauvsim_bridge_test PRIVATE
  LAUVSIMD_EXE="$<TARGET_FILE:lauvsimd>" BRIDGE_EXE="$<TARGET_FILE:lauvsim-bridge>")
add_dependencies(lauvsim_bridge_test lauvsimd lauvsim-bridge)
