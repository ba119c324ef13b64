lauv_add_test(config_key_tables_test SOURCES config_key_tables_test.cpp LIBS lauv::daemon)
lauv_add_test(catalogue_docs_test SOURCES catalogue_docs_test.cpp LIBS lauv::topics)

# The command blocks of README.md and docs/*.md, run with this build's
# binaries on DDS domains 212 and 213 (the pages' 73 and 74), their output
# compared with the pages (tests/docs/README.md). Not in the sanitizer builds:
# the pages show what the release binaries print, and not under the cross
# build, whose binaries do not run here.
if(NOT LAUV_SANITIZER AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME docs.command_blocks_run_as_shown
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_blocks.py
                   --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR} --domain 212
                   --work ${CMAKE_CURRENT_BINARY_DIR}/command-blocks)
  set_tests_properties(docs.command_blocks_run_as_shown PROPERTIES TIMEOUT 300 LABELS docs)
endif()
# The runner itself, on pages written by the test: that it can fail.
add_test(NAME docs.run_doc_blocks_self_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_blocks_test.py)
set_tests_properties(docs.run_doc_blocks_self_test PROPERTIES LABELS docs)
# Every value of the LAUV's device file has its source in docs/drivers.md.
add_test(NAME docs.device_file_values_have_their_sources
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/device_sources_test.py)
set_tests_properties(docs.device_file_values_have_their_sources PROPERTIES LABELS docs)
