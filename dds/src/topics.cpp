#include "lauv/dds/topics.hpp"

namespace lauv::dds {

std::string vehicle_topic(std::string_view vehicle, std::string_view name) {
  std::string t(vehicle);
  t += '/';
  t += name;
  return t;
}

std::string topic_name(const TopicSpec& spec, std::string_view vehicle) {
  return spec.per_vehicle ? vehicle_topic(vehicle, spec.name) : std::string(spec.name);
}

}  // namespace lauv::dds
