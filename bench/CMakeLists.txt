# bench/: Google Benchmark programs (figures, never pass/fail).
add_executable(lauvsim-bench model_bench.cpp)
target_link_libraries(lauvsim-bench PRIVATE lauv::model lauv::build_flags benchmark::benchmark)
target_compile_definitions(lauvsim-bench PRIVATE LAUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The recording path: MCAP writer and DDS recorder throughput.
add_executable(lauvsim-recording-bench recording_bench.cpp)
target_link_libraries(lauvsim-recording-bench PRIVATE lauv::recording lauv::topics lauv::build_flags benchmark::benchmark)

# The sensor drivers: VehicleSensors::sample() per tick and one sample of each sensor.
add_executable(lauvsim-drivers-bench drivers_bench.cpp)
target_link_libraries(lauvsim-drivers-bench PRIVATE lauv::drivers lauv::build_flags benchmark::benchmark)
target_compile_definitions(lauvsim-drivers-bench PRIVATE LAUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
