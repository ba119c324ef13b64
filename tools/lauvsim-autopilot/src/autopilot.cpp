#include "lauv/autopilot/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace lauv::autopilot {

void ErrorStats::add(double error) {
  ++samples;
  sum_squares += error * error;
  max_abs = std::max(max_abs, std::abs(error));
}

double ErrorStats::rms() const {
  return samples > 0 ? std::sqrt(sum_squares / static_cast<double>(samples)) : 0.0;
}

Autopilot::Autopilot(Mission mission, const PlantModel& plant, const ControlGains& gains)
    : mission_(std::move(mission)),
      plant_(plant),
      gains_(gains),
      speed_(plant, gains.speed),
      depth_(gains.depth, gains.pitch),
      heading_(gains.heading, gains.heading_error_limit),
      roll_(gains.roll) {}

void Autopilot::begin_phase(std::size_t i, double now) {
  phase_ = i;
  if (i < mission_.phases.size())
    records_.push_back(PhaseRecord{mission_.phases[i].name, now, -1.0, {}, {}});
}

bool Autopilot::phase_done(const Phase& ph, const Estimate& e, double in_phase) {
  switch (ph.end) {
    case PhaseEnd::kTime:
      return in_phase >= ph.duration - 1e-9;
    case PhaseEnd::kDepthReached:
      return std::abs(e.depth - ph.depth) < mission_.depth_tolerance;
    case PhaseEnd::kHeadingReached:
      return std::abs(wrap_pi(e.heading - ph.heading)) < mission_.heading_tolerance;
    case PhaseEnd::kSurfaced:
      return e.depth < mission_.surface_depth;
  }
  return false;
}

ControlOutput Autopilot::step(const Estimate& e, std::int64_t sim_time_ns) {
  ControlOutput out;
  if (status_ != MissionStatus::kRunning)
    return out;
  if (!started_) {
    started_ = true;
    start_ns_ = last_ns_ = sim_time_ns;
    begin_phase(0, 0.0);
  }
  // A step never goes back in time; a repeated time integrates nothing.
  const double dt = static_cast<double>(std::max<std::int64_t>(sim_time_ns - last_ns_, 0)) / 1e9;
  last_ns_ = std::max(last_ns_, sim_time_ns);
  const double now = static_cast<double>(last_ns_ - start_ns_) / 1e9;
  elapsed_ = now;
  ++steps_;

  // Advance through every phase that is over (a condition may already hold).
  while (phase_ < mission_.phases.size()) {
    const Phase& ph = mission_.phases[phase_];
    PhaseRecord& rec = records_.back();
    const double in_phase = now - rec.start;
    if (phase_done(ph, e, in_phase)) {
      rec.end = now;
      begin_phase(phase_ + 1, now);
      continue;
    }
    if (ph.end != PhaseEnd::kTime && in_phase > ph.timeout) {
      rec.end = now;
      status_ = MissionStatus::kFailed;
      failure_ = "phase '" + ph.name + "' not over after its timeout of " +
                 std::to_string(ph.timeout) + " s (until " + to_string(ph.end) + "; depth " +
                 std::to_string(e.depth) + " m, heading " +
                 std::to_string(e.heading * 180.0 / M_PI) + " deg)";
      return out;
    }
    break;
  }
  if (phase_ >= mission_.phases.size()) {
    status_ = MissionStatus::kComplete;
    return out;
  }

  const Phase& ph = mission_.phases[phase_];
  PhaseRecord& rec = records_.back();
  if (ph.score && now - rec.start >= mission_.settle_time) {
    rec.depth.add(e.depth - ph.depth);
    rec.heading.add(wrap_pi(e.heading - ph.heading));
  }

  const bool measured = e.speed_source != SpeedSource::kNone;
  out.demand.thruster = speed_.update(ph.speed, e.speed, measured, dt);
  out.ds = depth_.update(ph.depth, e, dt);
  out.pitch_ref = depth_.pitch_ref();
  out.dr = heading_.update(ph.heading, e, dt);
  out.da = roll_.update(e, dt);
  out.demand.fins = allocate_fins(out.ds, out.dr, out.da, plant_.fin_max_angle);
  return out;
}

ErrorStats Autopilot::depth_error() const {
  ErrorStats s;
  for (const PhaseRecord& r : records_) {
    s.samples += r.depth.samples;
    s.sum_squares += r.depth.sum_squares;
    s.max_abs = std::max(s.max_abs, r.depth.max_abs);
  }
  return s;
}

ErrorStats Autopilot::heading_error() const {
  ErrorStats s;
  for (const PhaseRecord& r : records_) {
    s.samples += r.heading.samples;
    s.sum_squares += r.heading.sum_squares;
    s.max_abs = std::max(s.max_abs, r.heading.max_abs);
  }
  return s;
}

const char* to_string(MissionStatus s) {
  switch (s) {
    case MissionStatus::kRunning:
      return "running";
    case MissionStatus::kComplete:
      return "complete";
    case MissionStatus::kFailed:
      return "failed";
  }
  return "?";
}

}  // namespace lauv::autopilot
