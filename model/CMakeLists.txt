# model/: vehicle dynamics, actuators, environment, the ODE world, the RK4
# reference and the analysis. Knows nothing of DDS or threads.
add_library(lauv_model
  src/types.cpp
  src/yaml_reader.cpp
  src/config_reader.cpp
  src/config_validator.cpp
  src/config_key_table.cpp
  src/vehicle_file.cpp
  src/hydrodynamics.cpp
  src/random_stream.cpp
  src/actuator_dynamics.cpp
  src/environment.cpp
  src/seawater.cpp
  src/rk4_integrator.cpp
  src/ode_coupling.cpp
  src/ode_error.cpp
  src/world.cpp
  src/analysis/characteristic_polynomial.cpp
  src/analysis/poles.cpp
  src/analysis/routh_hurwitz.cpp
  src/analysis/vertical_trim.cpp
  src/analysis/vertical_linearisation.cpp
  src/analysis/pitch_loop.cpp
)
add_library(lauv::model ALIAS lauv_model)
target_include_directories(lauv_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lauv_model
  PUBLIC Eigen3::Eigen PkgConfig::ODE yaml-cpp lauv::platform
  PRIVATE lauv::build_flags)
