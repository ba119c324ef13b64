#include "lauv/daemon/lockstep_coordinator.hpp"

#include <algorithm>

#include "lauv/idl/bounded_string.hpp"

namespace lauv::daemon {
LockstepCoordinator::LockstepCoordinator(std::vector<std::string> controllers,
                                         platform::Duration tick_timeout,
                                         platform::Duration start_timeout,
                                         platform::Duration settle)
    : tick_timeout_(tick_timeout), start_timeout_(start_timeout), settle_(settle) {
  for (std::string& n : controllers)
    controllers_.push_back({std::move(n), {}, false, false, -1, 0, 0});
}

void LockstepCoordinator::start(platform::MonotonicTime now) {
  since_ = now;
}

platform::Duration LockstepCoordinator::timeout() const noexcept {
  return awaited_ == 0 ? start_timeout_ : tick_timeout_;
}

AckResult LockstepCoordinator::on_ack(const lauv_msg_LockstepAck& ack,
                                      platform::MonotonicTime now) {
  const std::string_view name = idl::bounded_text(ack.controller);
  auto c = std::find_if(controllers_.begin(), controllers_.end(),
                        [&](const Controller& x) { return x.name == name; });
  if (c == controllers_.end())
    return AckResult::kUnknownController;
  if (ack.tick == -2) {
    if (c->left)
      return AckResult::kDuplicate;
    c->left = true;
    return AckResult::kLeft;
  }
  if (ack.tick == -1) {
    if (c->registered)
      return AckResult::kDuplicate;
    c->registered = true;
    c->vehicle = std::string(idl::bounded_text(ack.header.vehicle));
    last_registration_ = now;
    return AckResult::kRegistered;
  }
  if (ack.tick > awaited_)
    return AckResult::kFromTheFuture;
  if (ack.tick < awaited_ || c->acked == ack.tick)
    return AckResult::kDuplicate;
  c->acked = ack.tick;
  c->vehicle = std::string(idl::bounded_text(ack.header.vehicle));
  c->thruster_seq = ack.thruster_seq;
  c->fin_seq = ack.fin_seq;
  return AckResult::kAccepted;
}

void LockstepCoordinator::on_command(std::string_view vehicle, bool thruster, std::uint64_t seq) {
  auto r = std::find_if(received_.begin(), received_.end(),
                        [&](const Received& x) { return x.vehicle == vehicle; });
  if (r == received_.end()) {
    received_.push_back({std::string(vehicle), 0, 0});
    r = received_.end() - 1;
  }
  std::uint64_t& last = thruster ? r->thruster_seq : r->fin_seq;
  last = std::max(last, seq);
}

bool LockstepCoordinator::commands_arrived(const Controller& c) const {
  if (c.thruster_seq == 0 && c.fin_seq == 0)
    return true;
  auto r = std::find_if(received_.begin(), received_.end(),
                        [&](const Received& x) { return x.vehicle == c.vehicle; });
  if (r == received_.end())
    return false;
  return r->thruster_seq >= c.thruster_seq && r->fin_seq >= c.fin_seq;
}

bool LockstepCoordinator::try_advance(platform::MonotonicTime now) {
  if (all_left())
    return false;
  for (const Controller& c : controllers_) {
    if (c.left)
      continue;
    if (!c.registered || c.acked != awaited_ || !commands_arrived(c))
      return false;
  }
  if (awaited_ == 0 && now - last_registration_ < settle_)
    return false;
  ++awaited_;
  since_ = now;
  return true;
}

bool LockstepCoordinator::all_left() const noexcept {
  return std::all_of(controllers_.begin(), controllers_.end(),
                     [](const Controller& c) { return c.left; });
}

std::vector<std::string> LockstepCoordinator::missing() const {
  std::vector<std::string> out;
  for (const Controller& c : controllers_) {
    if (c.left)
      continue;
    if (!c.registered)
      out.push_back(c.name + " (not registered)");
    else if (c.acked != awaited_)
      out.push_back(c.name);
    else if (!commands_arrived(c))
      out.push_back(c.name + " (commands not arrived)");
  }
  return out;
}

std::vector<std::string> LockstepCoordinator::overdue(platform::MonotonicTime now) const {
  if (now - since_ <= timeout())
    return {};
  return missing();
}

}  // namespace lauv::daemon
