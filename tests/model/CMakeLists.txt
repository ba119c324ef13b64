lauv_add_test(model_actuator_dynamics_test SOURCES actuator_dynamics_test.cpp LIBS lauv::model)
lauv_add_test(model_random_stream_test SOURCES random_stream_test.cpp LIBS lauv::model)
lauv_add_test(model_environment_test SOURCES environment_test.cpp LIBS lauv::model)
lauv_add_test(model_world_test SOURCES world_test.cpp LIBS lauv::model)
