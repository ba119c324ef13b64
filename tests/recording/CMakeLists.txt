lauv_add_test(recording_mcap_test SOURCES mcap_writer_test.cpp LIBS lauv::recording)
lauv_add_test(recording_dds_recorder_test SOURCES dds_recorder_test.cpp LIBS lauv::recording
  LABELS concurrency)

# @mcap/core (the official TypeScript reader) checks our files; scripts/install-deps
# puts it in build/npm of the source tree (LAUV_NPM_DIR in the environment overrides).
lauv_add_test(recording_mcap_validation_test SOURCES mcap_validation_test.cpp
  LIBS lauv::recording nlohmann_json::nlohmann_json)
target_compile_definitions(recording_mcap_validation_test PRIVATE
  LAUV_NPM_DIR="${PROJECT_SOURCE_DIR}/build/npm")
