lauv_add_test(command_line_test SOURCES command_line_test.cpp LIBS lauv::cli)
