# DDS Security between real processes (docs/security.md): the PKI of
# scripts/lauvsim-pki judged by openssl, and lauvsimd, the autopilot, the
# bridge and the console with their identities against participants without
# one or with permissions that do not grant what they try.
lauv_add_test(security_test SOURCES security_test.cpp
  LIBS lauv::topics nlohmann_json::nlohmann_json)
target_compile_definitions(security_test PRIVATE
  LAUVSIMD_EXE="$<TARGET_FILE:lauvsimd>" AUTOPILOT_EXE="$<TARGET_FILE:lauvsim-autopilot>"
  BRIDGE_EXE="$<TARGET_FILE:lauvsim-bridge>" CONSOLE_EXE="$<TARGET_FILE:lauvsim-console>")
add_dependencies(security_test lauvsimd lauvsim-autopilot lauvsim-bridge lauvsim-console)
