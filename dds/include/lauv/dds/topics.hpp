// What a topic is, to the code that creates readers and writers for topics
// it does not know by type (the recorder, the bridge, the measurement
// programs): its name, its IDL type and descriptor, its kind of QoS, which
// way it goes and whether it is per vehicle. The list of lauvsim's topics is
// the catalogue's (drivers/topic_catalogue.hpp); this layer names none.
// Device topics are per vehicle, "<vehicle>/<device>", as the real drivers of
// each vehicle publish them; daemon-wide topics live under "lauvsim/".
#pragma once

#include <dds/dds.h>

#include <string>
#include <string_view>

#include "lauv/dds/message_types.hpp"
#include "lauv/dds/qos.hpp"

namespace lauv::dds {

enum class Direction { kDaemonPublishes, kDaemonSubscribes };

struct TopicSpec {
  const char* name;  // per vehicle: the part after "<vehicle>/"
  const char* idl_name;
  const dds_topic_descriptor_t* descriptor;
  StreamKind kind;
  Direction direction;
  bool per_vehicle;
};

/// The spec of a topic of message type M.
template <class M>
inline TopicSpec topic_spec(const char* name, StreamKind kind, Direction direction,
                            bool per_vehicle) {
  return {name,       MessageType<M>::idl_name, MessageType<M>::descriptor(), kind, direction,
          per_vehicle};
}

/// "<vehicle>/<name>" for a per-vehicle topic, `name` otherwise.
std::string topic_name(const TopicSpec& spec, std::string_view vehicle);

/// "<vehicle>/<name>" (the per-vehicle form).
std::string vehicle_topic(std::string_view vehicle, std::string_view name);

}  // namespace lauv::dds
