#include "lauv/drivers/vehicle_faults.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

#include "lauv/drivers/device_catalogue.hpp"
#include "lauv/drivers/fault_targets.hpp"
#include "lauv/idl/bounded_string.hpp"

namespace lauv::drivers {
namespace {

double read_double(const unsigned char* p) noexcept {
  double v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

void write_double(unsigned char* p, double v) noexcept {
  std::memcpy(p, &v, sizeof v);
}

// The seed of "<vehicle>/fault<id>" (as sensor_stream_seed() names streams),
// without allocating: a fault commanded at run time is added on the loop thread.
std::uint64_t fault_seed(std::uint64_t master, const char* vehicle, std::uint32_t id) noexcept {
  char name[64];
  const std::size_t n = std::min(std::strlen(vehicle), sizeof name - 20);
  std::memcpy(name, vehicle, n);
  std::memcpy(name + n, "/fault", 6);
  char* end = std::to_chars(name + n + 6, name + sizeof name - 1, id).ptr;
  *end = '\0';
  return model::RandomStream::derive_seed(master, model::RandomStream::hash_name(name));
}

}  // namespace

VehicleFaults::VehicleFaults(std::vector<FaultSpec> faults, int vehicle, const char* vehicle_name,
                             std::uint64_t master_seed)
    : vehicle_(vehicle), name_(vehicle_name), master_seed_(master_seed) {
  faults_.reserve(faults.size() + kCommandedCapacity);
  changes_.reserve(faults_.capacity());
  for (const FaultSpec& f : faults)
    faults_.push_back({f, model::RandomStream(fault_seed(master_seed, name_, f.id))});
  // A stuck fault repeats its stream's last sample; one may come at run time.
  last_.resize(kStreamCount);
  have_last_.assign(kStreamCount, false);
}

bool VehicleFaults::add(const FaultSpec& f) noexcept {
  if (faults_.size() == faults_.capacity())
    return false;
  faults_.push_back({f, model::RandomStream(fault_seed(master_seed_, name_, f.id))});
  return true;
}

bool VehicleFaults::end(std::uint32_t id, std::int64_t t_ns) noexcept {
  for (Fault& f : faults_) {
    if (f.spec.id != id || f.ended)
      continue;
    if (f.spec.end_ns >= 0 && f.spec.end_ns <= t_ns)
      return false;  // ends by then anyway
    if (!f.active && t_ns <= f.spec.start_ns)
      f.ended = true;  // ended before it began: never acts, nothing to announce
    else
      f.spec.end_ns = t_ns;
    return true;
  }
  return false;
}

void VehicleFaults::change(Fault& f, bool active, std::int64_t t_ns, const model::ActuatorState& a,
                           SampleSink& sink, int& refused) noexcept {
  f.active = active;
  f.ended = !active;
  active_ += active ? 1 : -1;
  changes_.push_back({f.spec.id, f.spec.kind, active});  // within its capacity
  if (active) {
    // What a fin or the thruster stuck "where it is" holds; nothing for the rest.
    if (f.spec.kind == lauv_msg_FAULT_FIN_STUCK)
      f.onset = a.fin_angle[static_cast<std::size_t>(f.spec.fin)];
    else if (f.spec.kind == lauv_msg_FAULT_THRUSTER_STUCK)
      f.onset = a.rpm;
    f.last_sample_ns = -1;
  }
  OutgoingSample s;
  s.stream = stream_id<lauv_msg_FaultState>;
  s.vehicle = vehicle_;
  s.release_ns = t_ns;
  auto& m = s.as<lauv_msg_FaultState>();
  fill_header(m.header, name_, t_ns);
  m.id = f.spec.id;
  m.kind = f.spec.kind;
  idl::set_bounded_text(m.target, fault_target_name(f.spec));
  const FaultTargets& targets = fault_targets(f.spec.stream);
  if (is_sensor_fault(f.spec.kind) && f.spec.field >= 0)
    idl::set_bounded_text(m.field, targets.fields[static_cast<std::size_t>(f.spec.field)].name);
  m.element = f.spec.element;
  m.active = active;
  m.start_ns = f.spec.start_ns;
  m.end_ns = f.spec.end_ns;
  m.value = f.spec.has_value ? f.spec.value : f.onset;
  m.rate = f.spec.rate;
  refused += sink.push(s) ? 0 : 1;
}

int VehicleFaults::advance(std::int64_t t_ns, const model::ActuatorState& actuators,
                           SampleSink& sink) noexcept {
  now_ns_ = t_ns;
  changes_.clear();
  int refused = 0;
  health_ = {};
  double leaked = 0.0;
  for (Fault& f : faults_) {
    const bool due = f.spec.active_at(t_ns);
    if (due && !f.active && !f.ended)
      change(f, true, t_ns, actuators, sink, refused);
    else if (!due && f.active)
      change(f, false, t_ns, actuators, sink, refused);
    if (f.spec.kind == lauv_msg_FAULT_LEAK && (f.active || f.ended)) {
      const std::int64_t until = f.active ? t_ns : f.spec.end_ns;
      leaked += f.spec.value * static_cast<double>(until - f.spec.start_ns) * 1e-9;
    }
    if (!f.active || is_sensor_fault(f.spec.kind))
      continue;
    const double value = f.spec.has_value ? f.spec.value : f.onset;
    model::FinHealth* fin =
        f.spec.fin >= 0 ? &health_.fins[static_cast<std::size_t>(f.spec.fin)] : nullptr;
    switch (f.spec.kind) {
      case lauv_msg_FAULT_FIN_STUCK:
        fin->jammed = true;
        fin->jam_angle = value;
        break;
      case lauv_msg_FAULT_FIN_RANGE:
        fin->max_angle = std::min(fin->max_angle, value);
        break;
      case lauv_msg_FAULT_FIN_SLOW:
        fin->max_rate = std::min(fin->max_rate, value);
        break;
      case lauv_msg_FAULT_THRUSTER_EFFICIENCY:
        health_.thruster.efficiency *= value;
        break;
      case lauv_msg_FAULT_THRUSTER_STUCK:
        health_.thruster.stuck = true;
        health_.thruster.stuck_rpm = value;
        break;
      case lauv_msg_FAULT_THRUSTER_LOST:
        health_.thruster.dead = true;
        break;
      default:
        break;
    }
  }
  buoyancy_loss_ = leaked;
  return refused;
}

void VehicleFaults::apply_to_field(Fault& f, OutgoingSample& s) noexcept {
  const FaultField& field = fault_targets(s.stream).fields[static_cast<std::size_t>(f.spec.field)];
  const int first = f.spec.element >= 0 ? f.spec.element : 0;
  const int last = f.spec.element >= 0 ? f.spec.element : field.count - 1;
  // A spike is one outlier of the whole field: whether one comes, and its
  // sign, are drawn once per sample (a Poisson process at `rate`).
  double spike = 0.0;
  if (f.spec.kind == lauv_msg_FAULT_SPIKES) {
    const double dt =
        f.last_sample_ns < 0 ? 0.0 : static_cast<double>(now_ns_ - f.last_sample_ns) * 1e-9;
    f.last_sample_ns = now_ns_;
    const double p = -std::expm1(-f.spec.rate * dt);
    if (f.random.uniform() >= p)
      return;
    spike = f.random.uniform() < 0.5 ? -f.spec.value : f.spec.value;
  }
  const double elapsed_s = static_cast<double>(now_ns_ - f.spec.start_ns) * 1e-9;
  for (int k = first; k <= last; ++k) {
    unsigned char* p = s.payload + field.offset + sizeof(double) * static_cast<std::size_t>(k);
    double v = read_double(p);
    switch (f.spec.kind) {
      case lauv_msg_FAULT_BIAS:
        v += f.spec.value;
        break;
      case lauv_msg_FAULT_DRIFT:
        v += f.spec.value * elapsed_s;
        break;
      case lauv_msg_FAULT_NOISE:
        v += f.spec.value * f.random.normal();
        break;
      case lauv_msg_FAULT_SPIKES:
        v += spike;
        break;
      default:
        break;
    }
    write_double(p, v);
  }
}

bool VehicleFaults::apply(OutgoingSample& s) noexcept {
  bool stuck = false;
  for (Fault& f : faults_) {
    if (!f.active || f.spec.stream != s.stream || !is_sensor_fault(f.spec.kind))
      continue;
    const FaultTargets& targets = fault_targets(s.stream);
    switch (f.spec.kind) {
      case lauv_msg_FAULT_STUCK:
        // The device repeats its last sample: everything but the header
        // (the driver stamps what it publishes).
        if (have_last_[s.stream]) {
          std::memcpy(s.payload + sizeof(lauv_msg_Header),
                      last_[s.stream].payload + sizeof(lauv_msg_Header),
                      kMaxMessageBytes - sizeof(lauv_msg_Header));
        }
        stuck = true;
        break;
      case lauv_msg_FAULT_DROPOUT:
        ++dropped_;
        return false;
      case lauv_msg_FAULT_DELAY:
        s.release_ns += std::llround(f.spec.value * 1e9);
        break;
      case lauv_msg_FAULT_INVALID:
        s.payload[targets.valid_offset] = 0;  // a C bool: false
        break;
      case lauv_msg_FAULT_NO_FIX:
        targets.lose_fix(s.payload);
        break;
      default:
        apply_to_field(f, s);
        break;
    }
  }
  if (!stuck || !have_last_[s.stream]) {
    last_[s.stream] = s;
    have_last_[s.stream] = true;
  }
  return true;
}

}  // namespace lauv::drivers
