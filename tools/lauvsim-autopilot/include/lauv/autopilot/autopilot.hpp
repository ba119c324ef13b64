// The autopilot: the mission's phases in order, the control laws that follow
// each phase's references, and the record of how well they did. One step()
// per control period turns the state estimate into actuator commands; the
// caller (the lauvsim-autopilot process, or a test driving model::World)
// decides when that is and where the estimate comes from. Time is the sim
// time of the step, so the same estimates at the same times give the same
// commands, bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lauv/autopilot/control_laws.hpp"
#include "lauv/autopilot/estimator.hpp"
#include "lauv/autopilot/mission.hpp"
#include "lauv/autopilot/plant_model.hpp"

namespace lauv::autopilot {

struct ActuatorDemand {
  double thruster = 0.0;         // [−1, 1]
  std::array<double, 4> fins{};  // rad, fin 0..3, within PlantModel::fin_max_angle
};

enum class MissionStatus { kRunning, kComplete, kFailed };

/// RMS and maximum of an error, over the samples counted.
struct ErrorStats {
  std::int64_t samples = 0;
  double sum_squares = 0.0;
  double max_abs = 0.0;
  void add(double error);
  double rms() const;
};

struct PhaseRecord {
  std::string name;
  double start = 0.0;  // s since the mission started
  double end = -1.0;   // s; −1 while running
  ErrorStats depth;    // m, scored phases after settle_time only
  ErrorStats heading;  // rad
};

/// What step() decided, besides the commands (for logs and tests).
struct ControlOutput {
  ActuatorDemand demand;
  double pitch_ref = 0.0;
  double ds = 0.0, dr = 0.0, da = 0.0;  // rad, before allocation
};

class Autopilot {
 public:
  Autopilot(Mission mission, const PlantModel& plant, const ControlGains& gains = {});

  /// One control step at `sim_time_ns`, with the estimate available then.
  /// The first call starts the mission. Once the mission is over (complete or
  /// failed) it returns neutral(): thrust 0, fins 0.
  ControlOutput step(const Estimate& e, std::int64_t sim_time_ns);

  static ActuatorDemand neutral() { return {}; }

  MissionStatus status() const { return status_; }
  /// Why the mission failed ("" otherwise).
  const std::string& failure() const { return failure_; }
  /// Index of the current phase (phases().size() once complete).
  std::size_t phase_index() const { return phase_; }
  const Mission& mission() const { return mission_; }
  const std::vector<PhaseRecord>& phases() const { return records_; }
  /// Over every scored phase.
  ErrorStats depth_error() const;
  ErrorStats heading_error() const;
  /// Sim time from the first step to the end of the mission (or to now), s.
  double mission_time() const { return elapsed_; }
  std::int64_t steps() const { return steps_; }

 private:
  void begin_phase(std::size_t i, double now);
  bool phase_done(const Phase& ph, const Estimate& e, double in_phase);

  Mission mission_;
  PlantModel plant_;
  ControlGains gains_;
  SpeedController speed_;
  DepthController depth_;
  HeadingController heading_;
  RollController roll_;
  MissionStatus status_ = MissionStatus::kRunning;
  std::string failure_;
  std::size_t phase_ = 0;
  std::vector<PhaseRecord> records_;
  bool started_ = false;
  std::int64_t start_ns_ = 0, last_ns_ = 0;
  double elapsed_ = 0.0;
  std::int64_t steps_ = 0;
};

const char* to_string(MissionStatus s);

}  // namespace lauv::autopilot
