# The figure scripts' own logic (scripts/), with Debian's python3.
add_test(NAME scripts.mission_track_heading
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mission_track_test.py)


# make run's script on a domain of its own (DOMAIN), in lock-step (a few
# seconds): the daemon and the autopilot meet there and the mission completes.
add_test(NAME scripts.run_mission_on_its_own_domain
         COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/run_mission_test.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/run-mission 194)
set_tests_properties(scripts.run_mission_on_its_own_domain PROPERTIES TIMEOUT 300)
