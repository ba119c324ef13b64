lauv_add_test(recording_test SOURCES mcap_writer_test.cpp LIBS lauv::recording)
