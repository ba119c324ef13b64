lauv_add_test(config_key_tables_test SOURCES config_key_tables_test.cpp LIBS lauv::daemon)
lauv_add_test(catalogue_docs_test SOURCES catalogue_docs_test.cpp LIBS lauv::topics)

# The runner itself, on pages written by the test: that it can fail.
add_test(NAME docs.run_doc_blocks_self_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_blocks_test.py)
set_tests_properties(docs.run_doc_blocks_self_test PROPERTIES LABELS docs)
