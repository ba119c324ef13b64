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
      p.status.ever_matched = p.status.matched > 0;
    }
  } catch (const std::exception& e) {
    p.status.state = AbortState::kFailed;
    p.status.error = e.what();
  }
  if (p.status.state == AbortState::kFailed)
    spdlog::error("console: abort of '{}' not sent: {}", vehicle, p.status.error);
  else
    spdlog::warn("console: ABORT sent to '{}' ({})", vehicle, reason);
  p.told_link = p.told_quiet = false;
}

// The reader count alone is not the news: matching takes a moment after the
// writer is made, and a killed bridge stays matched until its lease ends. So
// the first line waits for a reader or kMatchWait, and later ones say when a
// reader comes or goes and when the vehicle goes quiet while one is matched.
void AbortSender::log_link_changes(const std::string& vehicle, Pending& p, std::uint32_t was,
                                   Clock::time_point now) {
  const AbortStatus& s = p.status;
  const bool quiet = abort_link_quiet(s, now);
  bool tell = false;
  if (!p.told_link)
    tell = p.told_link = s.matched > 0 || now - s.sent >= kMatchWait;
  else
    tell = (s.matched == 0) != (was == 0) || (quiet && !p.told_quiet);
  p.told_quiet = quiet;
  if (tell)
    spdlog::warn("console: abort of '{}': {}{}", vehicle, abort_link_text(s, now),
                 s.matched > 0 ? "" : "; the abort waits for one");
}

void AbortSender::update(const ViewSet& views, Clock::time_point now) {
  for (auto& [vehicle, p] : pending_) {
    if (p.status.state != AbortState::kSent)
      continue;
    const std::uint32_t was = p.status.matched;
    p.status.matched = p.writer ? p.writer->matched() : 0;
    p.status.ever_matched = p.status.ever_matched || p.status.matched > 0;
    const VehicleView* v = views.find(vehicle);
    if (v != nullptr)
      p.status.heard = last_heard(*v);
    log_link_changes(vehicle, p, was, now);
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

}  // namespace lauv::console
