#include "abort_sender.hpp"

#include <spdlog/spdlog.h>

#include <cstring>

#include "lauv/drivers/topic_catalogue.hpp"

namespace lauv::console {

void AbortSender::send(const std::string& vehicle, const std::string& reason,
                       Clock::time_point now) {
  Pending& p = pending_[vehicle];
  p.status = AbortStatus{};
  p.status.sent = now;
  try {
    if (!p.writer)
      p.writer = std::make_unique<dds::Writer<lauv_msg_Abort>>(
          participant_, dds::vehicle_topic(vehicle, drivers::topic::kAbort),
          dds::StreamKind::kLatched);
    lauv_msg_Abort a{};
    std::strncpy(a.header.vehicle, vehicle.c_str(), sizeof a.header.vehicle - 1);
    std::strncpy(a.reason, reason.c_str(), sizeof a.reason - 1);
    if (!p.writer->write(a)) {
      p.status.state = AbortState::kFailed;
      p.status.error = "the DDS write failed";
    } else {
      p.status.state = AbortState::kSent;
      p.status.matched = p.writer->matched();
    }
  } catch (const std::exception& e) {
    p.status.state = AbortState::kFailed;
    p.status.error = e.what();
  }
  if (p.status.state == AbortState::kFailed)
    spdlog::error("console: abort of '{}' not sent: {}", vehicle, p.status.error);
  else
    spdlog::warn("console: ABORT sent to '{}' ({}), {} reader(s) matched", vehicle, reason,
                 p.status.matched);
}

void AbortSender::update(const ViewSet& views) {
  for (auto& [vehicle, p] : pending_) {
    if (p.status.state != AbortState::kSent)
      continue;
    p.status.matched = p.writer ? p.writer->matched() : 0;
    const VehicleView* v = views.find(vehicle);
    if (v != nullptr && v->thruster.has() && v->thruster.received > p.status.sent &&
        v->thruster.msg.mode == lauv_msg_ACTUATOR_ABORTED) {
      p.status.state = AbortState::kConfirmed;
      p.writer.reset();
      spdlog::warn("console: '{}' confirms the abort: thruster ABORTED", vehicle);
    }
  }
}

AbortStatus AbortSender::status(const std::string& vehicle) const {
  const auto it = pending_.find(vehicle);
  return it == pending_.end() ? AbortStatus{} : it->second.status;
}

std::size_t AbortSender::pending() const noexcept {
  std::size_t n = 0;
  for (const auto& [vehicle, p] : pending_)
    n += p.status.state == AbortState::kSent ? 1 : 0;
  return n;
}

const char* abort_state_name(AbortState s) noexcept {
  switch (s) {
    case AbortState::kNone:
      return "none";
    case AbortState::kSent:
      return "sent, not yet confirmed";
    case AbortState::kConfirmed:
      return "confirmed (thruster ABORTED)";
    case AbortState::kFailed:
      return "FAILED";
  }
  return "?";
}

}  // namespace lauv::console
