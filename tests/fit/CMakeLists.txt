# lauv::fit (docs/drivers.md, "Fitting a profile from a recording").
lauv_add_test(fit_cdr_test SOURCES cdr_reader_test.cpp LIBS lauv::fit LABELS fit)
lauv_add_test(fit_allan_test SOURCES allan_deviation_test.cpp LIBS lauv::fit lauv::model LABELS fit)
lauv_add_test(fit_timing_test SOURCES timing_fit_test.cpp LIBS lauv::fit LABELS fit)

# Issue 17's round trip: lauvsimd records, lauvsim fit-timing and fit-noise fit it back.
lauv_add_test(fit_round_trip_test SOURCES fit_round_trip_test.cpp
  LIBS lauv::drivers nlohmann_json::nlohmann_json LABELS fit)
target_compile_definitions(fit_round_trip_test PRIVATE
  LAUVSIMD_EXE="$<TARGET_FILE:lauvsimd>" LAUVSIM_EXE="$<TARGET_FILE:lauvsim>")
add_dependencies(fit_round_trip_test lauvsimd lauvsim)

# lauvsim record beside lauvsimd (a pure subscriber), on domain 231.
lauv_add_test(fit_record_command_test SOURCES record_command_test.cpp
  LIBS lauv::fit nlohmann_json::nlohmann_json LABELS fit RESOURCE_LOCK dds_domain_231)
target_compile_definitions(fit_record_command_test PRIVATE
  LAUVSIMD_EXE="$<TARGET_FILE:lauvsimd>" LAUVSIM_EXE="$<TARGET_FILE:lauvsim>")
add_dependencies(fit_record_command_test lauvsimd lauvsim)
