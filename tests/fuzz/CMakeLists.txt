# The fuzz targets (docs/reliability.md). Each <name>_fuzzer.cpp defines
# LLVMFuzzerTestOneInput. Built two ways:
# - in every build, linked with replay_main.cpp: the ctest test
#   fuzz.<name>.replay runs it on its seeds and regressions/<name>/ (so the
#   release and ASan+UBSan runs replay every finding ever fixed);
# - in the fuzz preset (clang, LAUV_SANITIZER=fuzzer), linked with libFuzzer
#   as fuzz_<name>, run by scripts/run-fuzzers (make fuzz, make test-fuzz).
# The seeds are the shipped configuration files where the input is one, and
# corpus/<name>/ otherwise (corpus/README.md says how each was made).
set(_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(_config ${PROJECT_SOURCE_DIR}/config)
set(_fuzz_table "")

function(lauv_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS;SEEDS" ${ARGN})
  set(seeds ${ARG_SEEDS})
  if(EXISTS ${_fuzz_dir}/corpus/${name})
    list(APPEND seeds ${_fuzz_dir}/corpus/${name})
  endif()
  set(regressions ${_fuzz_dir}/regressions/${name})
  set(common_defs LAUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(LAUV_SANITIZER STREQUAL "fuzzer")
    add_executable(fuzz_${name} ${name}_fuzzer.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS} lauv::build_flags)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(fuzz_${name} PRIVATE ${common_defs})
    add_dependencies(fuzzers fuzz_${name})
    string(REPLACE ";" " " seed_list "${seeds}")
    set(_fuzz_table "${_fuzz_table}${name} $<TARGET_FILE:fuzz_${name}> ${regressions} ${seed_list}\n"
        PARENT_SCOPE)
  else()
    add_executable(fuzz_${name}_replay ${name}_fuzzer.cpp replay_main.cpp)
    target_link_libraries(fuzz_${name}_replay PRIVATE ${ARG_LIBS} lauv::build_flags)
    target_compile_definitions(fuzz_${name}_replay PRIVATE ${common_defs})
    add_test(NAME fuzz.${name}.replay COMMAND fuzz_${name}_replay ${seeds} ${regressions})
    set_tests_properties(fuzz.${name}.replay PROPERTIES TIMEOUT 300)
  endif()
endfunction()

if(LAUV_SANITIZER STREQUAL "fuzzer")
  add_custom_target(fuzzers)
endif()

lauv_add_fuzz_target(vehicle_file LIBS lauv::model SEEDS ${_config}/vehicles)
lauv_add_fuzz_target(device_file LIBS lauv::drivers SEEDS ${_config}/devices)
lauv_add_fuzz_target(world LIBS lauv::model lauv::drivers)
lauv_add_fuzz_target(daemon_config LIBS lauv::daemon SEEDS ${_config}/lauvsimd.yaml)
lauv_add_fuzz_target(scenario LIBS lauv::daemon SEEDS ${_config}/scenarios)
lauv_add_fuzz_target(mission LIBS lauv::autopilot SEEDS ${_config}/missions)
lauv_add_fuzz_target(bridge_config LIBS lauv_bridge_config SEEDS ${_config}/bridge)
lauv_add_fuzz_target(command_cdr LIBS lauv::daemon lauv::drivers lauv::dds)
lauv_add_fuzz_target(mcap_reader LIBS lauv::recording)
lauv_add_fuzz_target(lockstep LIBS lauv::daemon)

# The runner's list: name, program, regressions folder, seeds.
if(LAUV_SANITIZER STREQUAL "fuzzer")
  file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/fuzz_targets.txt CONTENT "${_fuzz_table}")
endif()
