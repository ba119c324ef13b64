lauv_add_test(platform_clock_test SOURCES clock_test.cpp LIBS lauv::platform)
lauv_add_test(platform_cpu_time_test SOURCES cpu_time_test.cpp LIBS lauv::platform
  LABELS concurrency)
lauv_add_test(platform_kernel_preemption_test SOURCES kernel_preemption_test.cpp LIBS lauv::platform)
lauv_add_test(platform_latency_histogram_test SOURCES latency_histogram_test.cpp
  LIBS lauv::platform nlohmann_json::nlohmann_json)
lauv_add_test(platform_memory_lock_test SOURCES memory_lock_test.cpp LIBS lauv::platform GTest::gmock)
lauv_add_test(platform_periodic_timer_test SOURCES periodic_timer_test.cpp LIBS lauv::platform
  LABELS concurrency)
lauv_add_test(platform_rt_thread_test SOURCES rt_thread_test.cpp LIBS lauv::platform GTest::gmock
  LABELS concurrency)
lauv_add_test(platform_spsc_queue_test SOURCES spsc_queue_test.cpp LIBS lauv::platform
  LABELS concurrency)
lauv_add_test(platform_systemd_notify_test SOURCES systemd_notify_test.cpp LIBS lauv::platform)
lauv_add_test(platform_tick_rate_test SOURCES tick_rate_test.cpp LIBS lauv::platform)
