cmake_minimum_required(VERSION 3.25)
project(lauvsim VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Deterministic real-time simulator daemon for LAUV-class AUVs")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LAUV_WERROR "Treat compiler warnings as errors" OFF)
option(LAUV_BUILD_TESTS "Build the unit and integration tests" ON)
option(LAUV_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(LAUV_SANITIZER "" CACHE STRING
  "Sanitizer build: '', 'address' (ASan+UBSan), 'thread' (TSan) or 'fuzzer' (libFuzzer, clang)")

include(GNUInstallDirs)
include(cmake/lauv_build_flags.cmake)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode>=0.16)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CycloneDDS 0.10 REQUIRED)

# Dependencies point one way: platform <- model <- drivers <- daemon (design.md);
# idl (the DDS types) and dds (the Cyclone wrappers) serve drivers, daemon and tools.
add_subdirectory(platform)
add_subdirectory(model)
add_subdirectory(idl)
add_subdirectory(dds)
add_subdirectory(recording)  # MCAP recordings of the DDS traffic
add_subdirectory(fit)        # device profiles fitted back from recordings (docs/drivers.md)
add_subdirectory(drivers)
add_subdirectory(ros2)       # the ROS 2 dialect of the streams (docs/ros2.md)
add_subdirectory(cli)        # the command-line conventions of every program (docs/cli.md)
add_subdirectory(daemon)
add_subdirectory(campaign)   # many reproducible runs, locally or on Slurm (docs/campaigns.md)
add_subdirectory(tools)
add_subdirectory(rt_tests)  # real-time measurement programs (docs/realtime.md)
add_subdirectory(config)   # installs the default configuration and scenarios
add_subdirectory(systemd)  # installs the unit and its companions

if(LAUV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(LAUV_BUILD_BENCH AND NOT LAUV_SANITIZER)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Last: CPack packages the install components that exist by now (`make package`).
add_subdirectory(packaging)
