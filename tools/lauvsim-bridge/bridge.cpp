#include "bridge.hpp"

#include <dds/ddsi/ddsi_serdata.h>

#include <cmath>
#include <cstring>

#include "lauv/dds/message_types.hpp"

namespace lauv::bridge {

struct Bridge::Link {
  const dds::TopicSpec* spec = nullptr;
  dds::Entity source_topic, reader, sink_topic, writer;
  void* latest = nullptr;      // one sample of the descriptor's size
  bool fresh = false;          // latest not yet sent
  bool stamp_vehicle = false;  // a daemon-wide topic going to the shore
  std::uint32_t latest_bytes = 0;
  Clock::duration period{};
  Clock::time_point next_send{};

  ~Link() {
    if (latest != nullptr)
      dds_sample_free(latest, spec->descriptor, DDS_FREE_ALL);
  }
};

namespace {

dds::Qos far_qos(FarQos q) {
  return q == FarQos::kLatched ? dds::make_qos(dds::StreamKind::kLatched)
                               : dds::make_qos(dds::StreamKind::kSensor);
}

dds::Entity topic(const dds::Participant& p, const Route& r) {
  return dds::Entity(dds::check(
      dds_create_topic(p.handle(), r.spec->descriptor, r.topic.c_str(), nullptr, nullptr),
      ("create topic " + r.topic).c_str()));
}

// Every lauv message starts with its Header (idl/lauv/msg/header.idl), so
// the sample's first member is one. A daemon-wide sample (telemetry, clock)
// has an empty vehicle; on the shore, where several vehicles' bridges meet,
// the bridge names the vehicle it came from.
// True if it filled the name in.
bool stamp_vehicle(void* sample, const std::string& vehicle) noexcept {
  auto* header = static_cast<lauv_msg_Header*>(sample);
  if (header->vehicle[0] != '\0')
    return false;
  std::strncpy(header->vehicle, vehicle.c_str(), sizeof header->vehicle - 1);
  return true;
}

}  // namespace

Bridge::Bridge(const BridgeConfig& config)
    : config_(config), vehicle_(config.vehicle_side), shore_(config.shore_side) {
  for (const Route& r : routes(config_)) {
    auto l = std::make_unique<Link>();
    l->spec = r.spec;
    const bool to_shore = r.to == ToWhere::kShore;
    const dds::Participant& src = to_shore ? vehicle_ : shore_;
    const dds::Participant& dst = to_shore ? shore_ : vehicle_;
    // The vehicle side speaks the catalogue's QoS (what the daemon offers or
    // requests); the shore side the configured one.
    const dds::Qos vehicle_qos = dds::make_qos(r.spec->kind);
    const dds::Qos shore_qos = far_qos(r.far_qos);
    l->source_topic = topic(src, r);
    l->sink_topic = topic(dst, r);
    l->reader = dds::Entity(
        dds::check(dds_create_reader(src.handle(), l->source_topic.handle(),
                                     (to_shore ? vehicle_qos : shore_qos).get(), nullptr),
                   ("create reader " + r.topic).c_str()));
    l->writer = dds::Entity(
        dds::check(dds_create_writer(dst.handle(), l->sink_topic.handle(),
                                     (to_shore ? shore_qos : vehicle_qos).get(), nullptr),
                   ("create writer " + r.topic).c_str()));
    l->latest = dds_alloc(r.spec->descriptor->m_size);
    l->stamp_vehicle = to_shore && !r.spec->per_vehicle;
    l->period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / r.rate_hz));
    links_.push_back(std::move(l));
    RouteStats s;
    s.topic = r.topic;
    s.to = r.to;
    s.rate_hz = r.rate_hz;
    stats_.push_back(s);
  }
}

Bridge::~Bridge() = default;

void Bridge::poll(Clock::time_point now) noexcept {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    Link& l = *links_[i];
    RouteStats& s = stats_[i];
    // Keep the newest: every sample taken replaces the one before.
    for (;;) {
      ddsi_serdata* sd = nullptr;
      dds_sample_info_t info;
      const int n = dds_takecdr(l.reader.handle(), &sd, 1, &info, DDS_ANY_STATE);
      if (n <= 0)
        break;
      if (info.valid_data) {
        dds_sample_free(l.latest, l.spec->descriptor, DDS_FREE_CONTENTS);
        if (ddsi_serdata_to_sample(sd, l.latest, nullptr, nullptr)) {
          l.latest_bytes = ddsi_serdata_size(sd);
          if (l.stamp_vehicle && stamp_vehicle(l.latest, config_.vehicle)) {
            // The name lengthens the sample: count what will be sent.
            if (ddsi_serdata* sent = ddsi_serdata_from_sample(sd->type, SDK_DATA, l.latest)) {
              l.latest_bytes = ddsi_serdata_size(sent);
              ddsi_serdata_unref(sent);
            }
          }
          l.fresh = true;
          ++s.received;
        }
      }
      ddsi_serdata_unref(sd);
    }
    if (!l.fresh || now < l.next_send)
      continue;
    if (dds_write(l.writer.handle(), l.latest) < 0) {
      ++s.write_errors;
    } else {
      ++s.sent;
      s.bytes += l.latest_bytes;
      s.window_bytes += l.latest_bytes;
      s.last_sample_bytes = l.latest_bytes;
    }
    l.fresh = false;
    // The next slot one period on; after an idle stretch, one period from now
    // (no catch-up burst).
    l.next_send += l.period;
    if (l.next_send <= now)
      l.next_send = now + l.period;
  }
}

void Bridge::reset_window() noexcept {
  for (RouteStats& s : stats_)
    s.window_bytes = 0;
}

}  // namespace lauv::bridge
