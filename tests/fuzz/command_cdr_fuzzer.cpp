// The actuator command check and the fault command's resolution fed raw CDR
// as it arrives from the wire: the bytes go through Cyclone's own
// deserialisation (the sertype's from_ser, which validates and normalises
// the CDR as the receive path does, then to_sample), and what Cyclone
// accepts goes to the drivers' check_command, or to fault_order_of for the
// shipped configuration's vehicles, exactly as the command receiver takes
// it. The first byte picks the type (mod 3: 0 ThrusterCommand, 1 FinCommand,
// 2 FaultCommand); the rest is the sample as sent, with its 4-byte
// encapsulation header.
//
// The sertype is the one a topic of this participant really uses: got from a
// sample written and taken back once at start (Cyclone 0.10 offers no public
// call to make one without a topic). Domain 228, on loopback only.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "fuzz_check.hpp"
#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/fault_request.hpp"
#include "lauv/dds/domain.hpp"
#include "lauv/drivers/command_check.hpp"
#include "lauv/msg/actuators.h"
#include "lauv/msg/simulation.h"

namespace {

using namespace lauv;

constexpr double kFinLimit = 0.4363;  // the LAUV's 25°

// A topic's sertype, taken from a sample that went through Cyclone.
template <class Msg>
const ddsi_sertype* sertype_of(dds_entity_t participant, const dds_topic_descriptor_t* desc,
                               const char* name) {
  const dds_entity_t topic = dds_create_topic(participant, desc, name, nullptr, nullptr);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, nullptr);
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  if (topic < 0 || reader < 0 || writer < 0) {
    std::fprintf(stderr, "command_cdr_fuzzer: cannot create the %s topic\n", name);
    std::abort();
  }
  Msg sample{};
  if (dds_write(writer, &sample) != DDS_RETCODE_OK)
    std::abort();
  ddsi_serdata* sd = nullptr;
  dds_sample_info_t info;
  for (int tries = 0; tries < 1000; ++tries) {
    if (dds_takecdr(reader, &sd, 1, &info, 0) == 1)
      break;
    dds_sleepfor(DDS_MSECS(1));
  }
  if (sd == nullptr)
    std::abort();
  const ddsi_sertype* type = ddsi_sertype_ref(sd->type);
  ddsi_serdata_unref(sd);
  return type;
}

struct Types {
  std::unique_ptr<dds::Participant> participant;
  const ddsi_sertype* thruster = nullptr;
  const ddsi_sertype* fins = nullptr;
  const ddsi_sertype* faults = nullptr;
  daemon::DaemonConfig config;  // the shipped one: its vehicles
};

Types& types() {
  static Types t = [] {
    Types made;
    dds::DomainConfig c;
    c.domain_id = 228;
    made.participant = std::make_unique<dds::Participant>(c);
    made.thruster = sertype_of<lauv_msg_ThrusterCommand>(
        made.participant->handle(), &lauv_msg_ThrusterCommand_desc, "fuzz/thruster");
    made.fins = sertype_of<lauv_msg_FinCommand>(made.participant->handle(),
                                                &lauv_msg_FinCommand_desc, "fuzz/fins");
    made.faults = sertype_of<lauv_msg_FaultCommand>(made.participant->handle(),
                                                    &lauv_msg_FaultCommand_desc, "fuzz/faults");
    made.config = daemon::load_daemon_config(LAUV_SOURCE_DIR "/config/lauvsimd.yaml");
    return made;
  }();
  return t;
}

// Cyclone's deserialisation of the wire bytes; false if Cyclone refuses them.
template <class Msg>
bool from_wire(const ddsi_sertype* type, const std::uint8_t* data, std::size_t size, Msg& out) {
  ddsrt_iovec_t iov;
  iov.iov_base = const_cast<std::uint8_t*>(data);
  iov.iov_len = static_cast<ddsrt_iov_len_t>(size);
  ddsi_serdata* sd = ddsi_serdata_from_ser_iov(type, SDK_DATA, 1, &iov, size);
  if (sd == nullptr)
    return false;
  const bool ok = ddsi_serdata_to_sample(sd, &out, nullptr, nullptr);
  ddsi_serdata_unref(sd);
  return ok;
}

template <class Msg>
void check_accepted(const Msg& m, const drivers::CheckedCommand& c) {
  if (c.rejection != drivers::Rejection::kNone)
    return;
  const drivers::ActuatorCommandEvent& e = c.event;
  FUZZ_CHECK(std::strncmp(m.header.vehicle, "lauv_1", sizeof m.header.vehicle) == 0);
  FUZZ_CHECK(e.sim_time_ns >= 0);
  if (e.has_thruster)
    FUZZ_CHECK(std::isfinite(e.thruster) && std::abs(e.thruster) <= 1.0);
  if (e.has_fins) {
    for (const double a : e.fins)
      FUZZ_CHECK(std::isfinite(a) && std::abs(a) <= kFinLimit);
  }
}

// What fault_order_of takes is a fault the vehicle can have, of a finite
// duration of at least 0.
void check_fault(const lauv_msg_FaultCommand& m, const daemon::DaemonConfig& config) {
  daemon::FaultOrder order;
  if (!daemon::fault_order_of(m, config.vehicles, order).empty())
    return;
  const int vehicles = static_cast<int>(config.vehicles.size());
  FUZZ_CHECK(order.spec.vehicle >= 0 && order.spec.vehicle < vehicles);
  if (order.clear)
    return;
  FUZZ_CHECK(order.duration_ns >= 0);
  const auto& params = config.vehicles[static_cast<std::size_t>(order.spec.vehicle)].params;
  FUZZ_CHECK(drivers::fault_problem(order.spec, params).empty());
  FUZZ_CHECK(std::isfinite(order.spec.value) && std::isfinite(order.spec.rate));
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)types();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A payload shorter than its 4-byte encapsulation header is no sample
  // (Cyclone's serdata copies the header before it looks at the size).
  if (size < 1 + 4)
    return 0;
  const Types& t = types();
  const drivers::CommandLimits limits{1.0, kFinLimit};
  if (data[0] % 3 == 0) {
    lauv_msg_ThrusterCommand m{};
    if (from_wire(t.thruster, data + 1, size - 1, m))
      check_accepted(m, drivers::check_command(m, "lauv_1", 0, limits));
  } else if (data[0] % 3 == 1) {
    lauv_msg_FinCommand m{};
    if (from_wire(t.fins, data + 1, size - 1, m))
      check_accepted(m, drivers::check_command(m, "lauv_1", 0, limits));
  } else {
    lauv_msg_FaultCommand m{};
    if (from_wire(t.faults, data + 1, size - 1, m))
      check_fault(m, t.config);
  }
  return 0;
}
