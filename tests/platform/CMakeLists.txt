lauv_add_test(platform_clock_test SOURCES clock_test.cpp LIBS lauv::platform)
