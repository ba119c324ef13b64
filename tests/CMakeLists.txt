# lauv_add_test(NAME SOURCES file... [LIBS lib...] [LABELS label...] [RESOURCE_LOCK lock...])
# One GoogleTest executable; each TEST becomes its own ctest entry. Every test
# sees tests/support/ (processes, DDS collectors, configuration texts).
# Label "concurrency" marks tests that the tsan preset runs too. RESOURCE_LOCK
# (e.g. dds_domain_231): executables that share a DDS domain, one of them
# needing it without a daemon, never run at the same time under ctest -j.
function(lauv_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;RESOURCE_LOCK" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} lauv::build_flags GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    LAUV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LAUV_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(props TIMEOUT 300)
  if(ARG_LABELS)
    list(APPEND props LABELS "${ARG_LABELS}")
  endif()
  if(ARG_RESOURCE_LOCK)
    list(APPEND props RESOURCE_LOCK "${ARG_RESOURCE_LOCK}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES ${props})
endfunction()

add_subdirectory(platform)
add_subdirectory(model)
add_subdirectory(dds)
add_subdirectory(recording)
add_subdirectory(fit)
add_subdirectory(drivers)
add_subdirectory(cli)
add_subdirectory(tools)
add_subdirectory(autopilot)
add_subdirectory(daemon)
add_subdirectory(systemd)
# The packages under a real systemd in a container (label system: ctest --preset system)
if(NOT LAUV_SANITIZER AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(system)
endif()
add_subdirectory(rt_tests)
add_subdirectory(bridge)
add_subdirectory(security)  # DDS Security between real processes
add_subdirectory(golden)  # golden values per architecture (docs/arm64.md)
add_subdirectory(console)
add_subdirectory(foxglove)
add_subdirectory(ros2)     # the ROS 2 topics, judged by ROS 2 serialisation from npm
add_subdirectory(docs)     # the key tables of docs/ against the declarations
add_subdirectory(scripts)  # the figure scripts
add_subdirectory(campaign) # lauvsim campaign, locally and on a real Slurm
add_subdirectory(fuzz)     # the fuzz targets, and the replay of their seeds and regressions
