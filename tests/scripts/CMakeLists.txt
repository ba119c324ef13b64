# The figure scripts' own logic (scripts/), with Debian's python3.
add_test(NAME scripts.mission_track_heading
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mission_track_test.py)
