#include "lauv/daemon/other_simulators.hpp"

#include <spdlog/spdlog.h>

#include <thread>

#include "lauv/drivers/topic_catalogue.hpp"

namespace lauv::daemon {

std::vector<std::string> daemon_topics(const DaemonConfig& config) {
  std::vector<std::string> topics;
  for (const dds::TopicSpec& spec : drivers::topic_catalogue()) {
    if (spec.direction != dds::Direction::kDaemonPublishes)
      continue;
    if (!spec.per_vehicle) {
      topics.push_back(dds::topic_name(spec, ""));
      continue;
    }
    for (const VehicleConfig& v : config.vehicles)
      topics.push_back(dds::topic_name(spec, v.name));
  }
  return topics;
}

OtherSimulatorWatch::OtherSimulatorWatch(const dds::Participant& participant,
                                         const DaemonConfig& config)
    : watch_(participant, daemon_topics(config)), domain_(config.dds.domain) {
  // Discovery on loopback takes milliseconds; under load and with DDS
  // Security's handshake, a good part of a second.
  std::this_thread::sleep_for(config.dds.discovery_wait);
  const std::vector<std::string> others = newcomers();
  if (others.empty())
    return;
  if (config.dds.refuse_other_publishers)
    throw OtherSimulatorError(
        "another simulator is on DDS domain " + std::to_string(domain_) + ": " + others.front() +
        ", one of this daemon's topics; refusing to start (stop it, use another dds.domain, or "
        "set dds.refuse_other_publishers: false / --allow-other-publishers to run anyway)");
  for (const std::string& o : others)
    spdlog::warn(
        "another simulator is on DDS domain {}: {}, one of this daemon's topics; running anyway "
        "(dds.refuse_other_publishers is false): controllers may mix its samples with ours",
        domain_, o);
}

std::vector<std::string> OtherSimulatorWatch::newcomers() {
  std::vector<std::string> found;
  for (const dds::RemoteWriter& w : watch_.poll())
    found.push_back(w.participant + " writes " + w.topic);
  seen_.store(static_cast<std::uint32_t>(watch_.participants_seen()), std::memory_order_relaxed);
  return found;
}

std::uint32_t OtherSimulatorWatch::poll() {
  for (const std::string& o : newcomers())
    spdlog::error(
        "another simulator appeared on DDS domain {}: {}, one of this daemon's topics; a "
        "controller may follow its clock or mix its samples with ours",
        domain_, o);
  return seen();
}

}  // namespace lauv::daemon
