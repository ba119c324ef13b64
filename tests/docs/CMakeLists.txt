lauv_add_test(config_key_tables_test SOURCES config_key_tables_test.cpp LIBS lauv::daemon)
lauv_add_test(catalogue_docs_test SOURCES catalogue_docs_test.cpp LIBS lauv::topics)
