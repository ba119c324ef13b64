#include "shore_subscriber.hpp"

#include <spdlog/spdlog.h>

#include "lauv/dds/discovery.hpp"
#include "lauv/drivers/topic_catalogue.hpp"

namespace lauv::console {

namespace topic = drivers::topic;
namespace devices = drivers::devices;  // the console shows these sensors by name, on purpose

struct ShoreSubscriber::VehicleReaders {
  VehicleReaders(const dds::Participant& p, const std::string& v)
      : truth(p, dds::vehicle_topic(v, topic::kGroundTruth), dds::StreamKind::kSensor),
        depth(p, dds::vehicle_topic(v, devices::Depth::name), dds::StreamKind::kSensor),
        gps(p, dds::vehicle_topic(v, devices::Gps::name), dds::StreamKind::kSensor),
        dvl(p, dds::vehicle_topic(v, devices::Dvl::name), dds::StreamKind::kSensor),
        lbl(p, dds::vehicle_topic(v, devices::Lbl::name), dds::StreamKind::kSensor),
        ctd(p, dds::vehicle_topic(v, devices::Ctd::name), dds::StreamKind::kSensor),
        thruster(p, dds::vehicle_topic(v, topic::kThrusterState), dds::StreamKind::kSensor),
        fins(p, dds::vehicle_topic(v, topic::kFinState), dds::StreamKind::kSensor) {
    // Each stream from the writer it first came from (a second simulator's
    // or bridge's samples are dropped and said so), until that one leaves.
    truth.follow_first_writer();
    depth.follow_first_writer();
    gps.follow_first_writer();
    dvl.follow_first_writer();
    lbl.follow_first_writer();
    ctd.follow_first_writer();
    thruster.follow_first_writer();
    fins.follow_first_writer();
  }

  dds::Reader<lauv_msg_GroundTruth> truth;
  dds::Reader<lauv_msg_DepthSensor> depth;
  dds::Reader<lauv_msg_Gps> gps;
  dds::Reader<lauv_msg_Dvl> dvl;
  dds::Reader<lauv_msg_LblRange> lbl;
  dds::Reader<lauv_msg_Ctd> ctd;
  dds::Reader<lauv_msg_ThrusterState> thruster;
  dds::Reader<lauv_msg_FinState> fins;
};

namespace {

// Takes everything `r` holds, each sample to `apply`; returns the count. A
// second writer of the topic is named once.
template <class T, class Apply>
std::size_t drain(const dds::Participant& p, dds::Reader<T>& r, Apply apply) {
  T buf[16];
  std::size_t total = 0;
  for (int n; (n = r.take(buf)) > 0;) {
    for (int i = 0; i < n; ++i)
      apply(buf[i]);
    total += static_cast<std::size_t>(n);
  }
  if (const dds_instance_handle_t other = r.unreported_foreign_writer(); other != 0)
    spdlog::warn(
        "console: a second writer of {}: {} (another simulator or bridge on this domain?); its "
        "samples are ignored, the console keeps to the writer it started with",
        r.topic(), dds::describe_matched_writer(p, r.handle(), other));
  return total;
}

}  // namespace

ShoreSubscriber::ShoreSubscriber(const dds::DomainConfig& domain)
    : participant_(domain),
      discovery_(participant_),
      telemetry_(participant_, topic::kTelemetry, dds::StreamKind::kSensor) {}

ShoreSubscriber::~ShoreSubscriber() = default;

bool ShoreSubscriber::watch(const std::string& vehicle, ViewSet& views) {
  if (readers_.count(vehicle) != 0)
    return true;
  if (!drivers::vehicle_name_problem(vehicle).empty())
    return false;
  if (readers_.size() >= kMaxVehicles) {
    if (refused_.insert(vehicle).second)
      spdlog::warn("console: following {} vehicles already; '{}' is not shown ({} refused)",
                   kMaxVehicles, vehicle, refused_.size());
    return false;
  }
  readers_.emplace(vehicle, std::make_unique<VehicleReaders>(participant_, vehicle));
  views.vehicle(vehicle);
  return true;
}

void ShoreSubscriber::discover(ViewSet& views) {
  for (const std::string& v : discovery_.poll())
    if (readers_.count(v) == 0 && watch(v, views))
      spdlog::info("console: found vehicle '{}'", v);
}

std::size_t ShoreSubscriber::poll(ViewSet& views, Clock::time_point now) {
  discover(views);
  std::size_t n = 0;
  for (auto& [name, r] : readers_) {
    VehicleView& v = views.vehicle(name);
    auto into = [&](const auto& m) { v.apply(m, now); };
    n += drain(participant_, r->truth, into);
    n += drain(participant_, r->depth, into);
    n += drain(participant_, r->gps, into);
    n += drain(participant_, r->dvl, into);
    n += drain(participant_, r->lbl, into);
    n += drain(participant_, r->ctd, into);
    n += drain(participant_, r->thruster, into);
    n += drain(participant_, r->fins, into);
  }
  n += drain(participant_, telemetry_,
             [&](const lauv_msg_DaemonTelemetry& m) { views.apply_telemetry(m, now); });
  return n;
}

}  // namespace lauv::console
