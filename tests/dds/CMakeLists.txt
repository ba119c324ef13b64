lauv_add_test(dds_endpoint_test SOURCES dds_endpoint_test.cpp LIBS lauv::dds)
# eventually(): the polling helper the daemon and bridge tests use too.
target_include_directories(dds_endpoint_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/daemon)
