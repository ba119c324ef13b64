# Unit tests of lauv::daemon, in-process.
lauv_add_test(daemon_config_test SOURCES daemon_config_test.cpp LIBS lauv::daemon)
lauv_add_test(daemon_scenario_test SOURCES scenario_test.cpp LIBS lauv::daemon)
lauv_add_test(daemon_simulation_test SOURCES simulation_test.cpp LIBS lauv::daemon)
lauv_add_test(daemon_lockstep_test SOURCES lockstep_test.cpp LIBS lauv::daemon
  LABELS concurrency)
