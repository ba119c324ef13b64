# drivers/: the simulated device drivers. Each sensor samples the truth with
# its noise and timing profile; each actuator driver checks commands and has a
# failsafe. They fill the DDS types (idl/) but never touch DDS: the daemon
# publishes what they queue.
add_library(lauv_drivers
  src/outgoing_sample.cpp
  src/noise_model.cpp
  src/timing_model.cpp
  src/geodetic.cpp
  src/sampled_sensor.cpp
  src/imu_driver.cpp
  src/depth_driver.cpp
  src/gps_driver.cpp
  src/lbl_driver.cpp
  src/dvl_driver.cpp
  src/altimeter_driver.cpp
  src/echo_sounder_driver.cpp
  src/ctd_driver.cpp
  src/device_catalogue.cpp
  src/device_profile.cpp
  src/vehicle_sensors.cpp
  src/command_check.cpp
  src/actuator_drivers.cpp
  src/fault.cpp
  src/vehicle_faults.cpp
)
add_library(lauv::drivers ALIAS lauv_drivers)
target_include_directories(lauv_drivers PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lauv_drivers PUBLIC lauv::model lauv::platform lauv::idl
  PRIVATE lauv::build_flags)

# The topic catalogue (topic_catalogue.hpp): the device catalogue as DDS
# topics, for the daemon and every tool that speaks DDS. A library of its own
# because the drivers themselves never touch DDS.
add_library(lauv_topics src/topic_catalogue.cpp src/vehicle_discovery.cpp)
add_library(lauv::topics ALIAS lauv_topics)
target_link_libraries(lauv_topics PUBLIC lauv::drivers lauv::dds PRIVATE lauv::build_flags)
