#include "lauv/drivers/topic_catalogue.hpp"

#include <cstddef>
#include <vector>

namespace lauv::drivers {
namespace {

using dds::Direction;
using dds::StreamKind;
using dds::topic_spec;

// Every catalogue type starts with its Header (topic_catalogue.hpp): code that
// handles samples without knowing their type reads it at offset 0.
template <class M>
dds::TopicSpec checked(const char* name, StreamKind kind, Direction direction, bool per_vehicle) {
  static_assert(offsetof(M, header) == 0, "a catalogue type does not start with its Header");
  return topic_spec<M>(name, kind, direction, per_vehicle);
}

std::vector<dds::TopicSpec> make_catalogue() {
  std::vector<dds::TopicSpec> c;
  for_each_type(Devices{}, [&]<class D>(std::type_identity<D>) {
    c.push_back(checked<typename D::Message>(D::name, StreamKind::kSensor,
                                             Direction::kDaemonPublishes, true));
  });
  c.push_back(checked<lauv_msg_ThrusterCommand>(topic::kThrusterCommand, StreamKind::kCommand,
                                                Direction::kDaemonSubscribes, true));
  c.push_back(checked<lauv_msg_FinCommand>(topic::kFinCommand, StreamKind::kCommand,
                                           Direction::kDaemonSubscribes, true));
  for_each_type(SimulatorStreams{}, [&]<class S>(std::type_identity<S>) {
    // The clock is latched: a late joiner sees the time at once.
    StreamKind kind = S::per_vehicle ? StreamKind::kSensor : StreamKind::kLatched;
    if constexpr (requires { S::event; })
      kind = StreamKind::kEvent;
    c.push_back(
        checked<typename S::Message>(S::name, kind, Direction::kDaemonPublishes, S::per_vehicle));
  });
  c.push_back(checked<lauv_msg_LockstepAck>(topic::kLockstepAck, StreamKind::kProtocol,
                                            Direction::kDaemonSubscribes, false));
  c.push_back(checked<lauv_msg_DaemonTelemetry>(topic::kTelemetry, StreamKind::kLatched,
                                                Direction::kDaemonPublishes, false));
  // Protocol: none lost, and volatile, so that a daemon started later does
  // not act on faults commanded to an earlier one.
  c.push_back(checked<lauv_msg_FaultCommand>(topic::kFault, StreamKind::kProtocol,
                                             Direction::kDaemonSubscribes, false));
  c.push_back(checked<lauv_msg_Abort>(topic::kAbort, StreamKind::kLatched,
                                      Direction::kDaemonSubscribes, true));
  return c;
}

const std::vector<dds::TopicSpec>& catalogue() {
  static const std::vector<dds::TopicSpec> c = make_catalogue();
  return c;
}

}  // namespace

std::span<const dds::TopicSpec> topic_catalogue() {
  return catalogue();
}

const dds::TopicSpec* find_topic(std::string_view name) {
  for (const dds::TopicSpec& s : catalogue()) {
    if (name == s.name)
      return &s;
  }
  return nullptr;
}

std::string vehicle_name_problem(std::string_view name) {
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  const auto allowed = [&](char c) { return letter(c) || (c >= '0' && c <= '9') || c == '_'; };
  if (name.empty() || name.size() > 31 || !letter(name.front()))
    return "must be 1..31 letters, digits and '_', starting with a letter (it names DDS topics)";
  for (char c : name)
    if (!allowed(c))
      return "must be 1..31 letters, digits and '_', starting with a letter (it names DDS topics)";
  return "";
}

}  // namespace lauv::drivers
