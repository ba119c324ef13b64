lauv_add_test(rt_tests_test SOURCES rt_tests_test.cpp
  LIBS lauv::rt_stats lauv::rt_alloc_counter)
