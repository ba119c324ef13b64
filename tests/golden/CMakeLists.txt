# Golden values: numbers recorded once per architecture that a build must
# reproduce bit for bit (docs/arm64.md).
lauv_add_test(golden_state_hash_test SOURCES state_hash_golden_test.cpp LIBS lauv::daemon)
target_compile_definitions(golden_state_hash_test PRIVATE
  LAUV_TARGET_PROCESSOR="${CMAKE_SYSTEM_PROCESSOR}")
