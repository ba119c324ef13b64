#include "lauv/drivers/outgoing_sample.hpp"

#include <cstring>

namespace lauv::drivers {

void fill_header(lauv_msg_Header& h, const char* vehicle, std::int64_t sim_time_ns) noexcept {
  std::strncpy(h.vehicle, vehicle, sizeof h.vehicle - 1);
  h.vehicle[sizeof h.vehicle - 1] = '\0';
  h.sim_time_ns = sim_time_ns;
}

}  // namespace lauv::drivers
