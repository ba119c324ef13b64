lauv_add_test(command_check_test SOURCES command_check_test.cpp LIBS lauv::drivers)
lauv_add_test(actuator_drivers_test SOURCES actuator_drivers_test.cpp LIBS lauv::drivers)
