// The shipped LAUV vehicle file, for tests that need a real vehicle.
#pragma once

#include "lauv/model/vehicle_file.hpp"

namespace lauv::model::testing {

inline VehicleParams lauv_params() {
  return load_vehicle_file(LAUV_SOURCE_DIR "/config/vehicles/lauv.yaml");
}

}  // namespace lauv::model::testing
