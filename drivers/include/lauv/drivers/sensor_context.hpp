// What a simulated sensor may look at when it samples: the ground truth of its
// vehicle after the tick's ODE step, and the environment. Only sensors see
// it; they turn it into what the real device would report.
#pragma once

#include <cstdint>

#include "lauv/model/environment.hpp"
#include "lauv/model/types.hpp"
#include "lauv/model/vehicle_params.hpp"

namespace lauv::drivers {

struct SensorContext {
  std::int64_t tick = 0;         // ticks completed (this sample's tick)
  std::int64_t sim_time_ns = 0;  // tick × period
  std::int64_t period_ns = 0;
  int vehicle = 0;                               // index in the configuration
  const char* vehicle_name = "";                 // header.vehicle
  const model::VehicleState* state = nullptr;    // at the CB, after the step
  const model::Vector6* acceleration = nullptr;  // ν̇ of the step (body frame)
  const model::VehicleParams* params = nullptr;
  const model::Environment* environment = nullptr;  // current, surface, seabed
};

}  // namespace lauv::drivers
