lauv_add_test(rt_tests_test SOURCES rt_tests_test.cpp
  LIBS lauv::rt_stats lauv::rt_alloc_counter)

# The security cost measurement, one short turn each way: it runs, and every
# lock-step run, plain or secured, gives the same state hash (its exit code).
# The figures are printed, never judged (docs/security.md has a full run's).
if(NOT LAUV_SANITIZER AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME rt_tests.security_cost_runs
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/rt_tests/security_cost
                   --rounds 1 --duration 2 --domain 79 --build ${PROJECT_BINARY_DIR})
  set_tests_properties(rt_tests.security_cost_runs PROPERTIES TIMEOUT 300)
endif()
