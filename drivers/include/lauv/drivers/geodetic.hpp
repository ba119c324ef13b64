// The vehicle's local NED frame tied to the Earth: the WGS-84 position of its
// origin, from which the GPS driver reports latitude and longitude.
#pragma once

namespace lauv::drivers {

struct GeodeticOrigin {  // WGS-84 position of the NED origin
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;
};

}  // namespace lauv::drivers
