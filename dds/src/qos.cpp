#include "lauv/dds/qos.hpp"

namespace lauv::dds {

Qos make_qos(StreamKind kind, const QosOptions& o) {
  Qos q(dds_create_qos());
  dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
  switch (kind) {
    case StreamKind::kSensor:
      dds_qset_reliability(
          q.get(), o.reliable_sensors ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
          DDS_SECS(1));
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, o.reliable_sensors ? 256 : 8);
      if (o.reliable_sensors)  // a reader matched a little late still gets the samples
        dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
    case StreamKind::kCommand:
      dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
      if (o.command_deadline.count() > 0)
        dds_qset_deadline(q.get(), o.command_deadline.count());
      break;
    case StreamKind::kLatched:
      dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
    case StreamKind::kProtocol:
      dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 64);
      break;
    case StreamKind::kEvent:
      dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 64);
      dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
  }
  return q;
}

Qos make_observer_qos(std::int32_t depth) {
  Qos q(dds_create_qos());
  dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
  if (depth > 0)
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, depth);
  else
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_ALL, 0);
  return q;
}

}  // namespace lauv::dds
