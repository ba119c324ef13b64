lauv_add_test(dds_endpoint_test SOURCES dds_endpoint_test.cpp LIBS lauv::dds)
