#include "lauv/model/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "lauv_params.hpp"

namespace lauv::model {
namespace {

using testing::lauv_params;

// A manoeuvring state: every component of ν non-zero, rolled, pitched, yawed.
VehicleState manoeuvring_state() {
  Vector6 eta, nu;
  eta << 0, 0, 10, 0.1, -0.15, 0.5;
  nu << 1.4, 0.1, -0.05, 0.2, -0.1, 0.3;
  return state_from_eta(eta, nu);
}

// Puts the actuators straight at a steady command so that the comparison is
// of the rigid-body integration alone.
void hold_actuators(World& w, VehicleId id, double thruster, const FinAngles& fins) {
  ActuatorCommand c;
  c.thruster = thruster;
  c.fin_angle = fins;
  w.set_command(id, c);
  ActuatorState s;
  s.rpm = thruster * w.model(id).params().thruster.max_rpm;
  s.fin_angle = fins;
  w.set_actuator_state(id, s);
}

VehicleState run(Integrator integrator, double dt, double duration, const VehicleState& start) {
  WorldConfig cfg;
  cfg.step = dt;
  cfg.integrator = integrator;
  World w(cfg);
  const VehicleId id = w.add_vehicle("auv", lauv_params(), start);
  hold_actuators(w, id, 0.77, {-0.05, 0.1, -0.05, 0.1});
  const auto steps = std::llround(duration / dt);
  for (long long i = 0; i < steps; ++i)
    w.step();
  return w.state(id);
}

// Distance between two states: position, attitude (as the rotation between
// them) and velocities, each in its own unit, summed.
double distance(const VehicleState& a, const VehicleState& b) {
  return (a.position - b.position).norm() + a.attitude.angularDistance(b.attitude) +
         (a.nu - b.nu).norm();
}

TEST(World, OdeStepConvergesToRk4AtFirstOrder) {
  const VehicleState start = manoeuvring_state();
  const double T = 2.0;
  const VehicleState reference = run(Integrator::kRk4, 0.0005, T, start);
  const double e1 = distance(run(Integrator::kOde, 0.01, T, start), reference);
  const double e2 = distance(run(Integrator::kOde, 0.005, T, start), reference);
  const double e4 = distance(run(Integrator::kOde, 0.0025, T, start), reference);
  EXPECT_GT(e1, 1e-6);  // a real error to measure, not round-off
  EXPECT_NEAR(e2 / e1, 0.5, 0.1) << e1 << " " << e2;
  EXPECT_NEAR(e4 / e2, 0.5, 0.1) << e2 << " " << e4;
}

TEST(World, Rk4ReferenceConvergesAtFourthOrder) {
  const VehicleState start = manoeuvring_state();
  const double T = 2.0;
  const VehicleState reference = run(Integrator::kRk4, 0.0005, T, start);
  const double e1 = distance(run(Integrator::kRk4, 0.04, T, start), reference);
  const double e2 = distance(run(Integrator::kRk4, 0.02, T, start), reference);
  EXPECT_NEAR(e2 / e1, 1.0 / 16.0, 0.03) << e1 << " " << e2;
}

TEST(World, OdeCouplingProducesTheModelsAcceleration) {
  // Over a tiny step, ODE's Δν/dt must equal the ν̇ the model asked for: the
  // wrench accounts for the CB–CG offset and ODE's own gyroscopic term.
  const VehicleState start = manoeuvring_state();
  WorldConfig cfg;
  cfg.step = 1e-7;
  World w(cfg);
  const VehicleId id = w.add_vehicle("auv", lauv_params(), start);
  hold_actuators(w, id, 0.77, {-0.05, 0.1, -0.05, 0.1});
  w.step();
  const Vector6 expected = w.last_acceleration(id);
  const Vector6 got = (w.state(id).nu - start.nu) / cfg.step;
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(got(i), expected(i), 1e-4 * (1 + std::abs(expected(i))));
}

TEST(OdeCoupling, CbCgRoundTrip) {
  const RigidBodyAtCg rb = rigid_body_at_cg(lauv_params());
  EXPECT_DOUBLE_EQ(rb.r_g.z(), 0.01);
  // Parallel axis by hand: I_x,cg = 0.04 − 18·0.01², I_z unchanged (r_g along z).
  EXPECT_NEAR(rb.inertia_cg(0, 0), 0.04 - 18 * 1e-4, 1e-15);
  EXPECT_NEAR(rb.inertia_cg(1, 1), 2.1 - 18 * 1e-4, 1e-15);
  EXPECT_NEAR(rb.inertia_cg(2, 2), 2.1, 1e-15);
  const VehicleState s = manoeuvring_state();
  const VehicleState back = cb_state_of(rb, cg_state_of(rb, s));
  EXPECT_LT((back.position - s.position).norm(), 1e-14);
  EXPECT_LT((back.nu - s.nu).norm(), 1e-14);
  EXPECT_LT(back.attitude.angularDistance(s.attitude), 1e-14);
}

// Kinetic plus rotational potential energy with W = B (no translational potential).
double energy(const HydrodynamicModel& m, const VehicleState& s) {
  const Vector3 e = euler_from_quaternion(s.attitude);
  const auto& p = m.params();
  return 0.5 * s.nu.dot(m.mass_matrix() * s.nu) +
         p.mass.r_g.z() * p.mass.weight * (1.0 - std::cos(e(1)) * std::cos(e(0)));
}

TEST(World, EnergyDecaysWithoutThrustAtNeutralBuoyancy) {
  VehicleParams p = lauv_params();
  p.mass.buoyancy = p.mass.weight;
  WorldConfig cfg;
  cfg.integrator = Integrator::kRk4;
  World w(cfg);
  VehicleState s = manoeuvring_state();
  s.position.z() = 50;
  const VehicleId id = w.add_vehicle("auv", p, s);
  double e_prev = energy(w.model(id), w.state(id));
  const double e0 = e_prev;
  for (int i = 0; i < 3000; ++i) {
    w.step();
    const double e = energy(w.model(id), w.state(id));
    ASSERT_LE(e, e_prev + 1e-12) << "energy rose at step " << i;
    e_prev = e;
  }
  EXPECT_LT(e_prev, 0.1 * e0);
}

TEST(World, StoppedVehicleFloatsUpAndSettlesAtTheSurface) {
  const VehicleParams p = lauv_params();
  World w(WorldConfig{});
  VehicleState s;
  s.position = {0, 0, 3.0};
  const VehicleId id = w.add_vehicle("auv", p, s);
  double shallowest = 3.0;
  for (int i = 0; i < 40000; ++i) {  // 400 s
    w.step();
    shallowest = std::min(shallowest, w.state(id).position.z());
  }
  const VehicleState& end = w.state(id);
  const double r = p.hull.diameter / 2;
  EXPECT_GT(shallowest, -r) << "left the water";
  EXPECT_LT(end.position.z(), r) << "did not reach the surface";
  EXPECT_GT(end.position.z(), -r);
  EXPECT_LT(end.nu.norm(), 1e-4) << "not settled";
  // Settled where the submerged part of the hull carries exactly the weight.
  EXPECT_NEAR(w.model(id).submerged_fraction(end.position.z()) * p.mass.buoyancy, p.mass.weight,
              1e-3);
}

TEST(World, SameInputsGiveTheSameBits) {
  auto build_and_run = [](std::uint64_t seed) {
    WorldConfig cfg;
    cfg.seed = seed;
    cfg.environment.current.sigma = 0.05;
    cfg.environment.current.time_constant = 10;
    auto w = std::make_unique<World>(cfg);
    for (int k = 0; k < 2; ++k) {
      VehicleState s = manoeuvring_state();
      s.position.y() = 20.0 * k;
      const VehicleId id = w->add_vehicle("auv" + std::to_string(k), lauv_params(), s);
      hold_actuators(*w, id, 0.6, {0.02, -0.1, 0.02, -0.1});
    }
    for (int i = 0; i < 500; ++i)
      w->step();
    return w;
  };
  const auto a = build_and_run(5), b = build_and_run(5), c = build_and_run(6);
  for (VehicleId id = 0; id < 2; ++id) {
    EXPECT_EQ(std::memcmp(a->state(id).nu.data(), b->state(id).nu.data(), sizeof(double) * 6), 0);
    EXPECT_EQ(a->state(id).position, b->state(id).position);
    EXPECT_EQ(a->state(id).attitude.coeffs(), b->state(id).attitude.coeffs());
    EXPECT_NE(a->state(id).position, c->state(id).position);  // the current differs
  }
}

TEST(World, VehiclesWithoutCollisionDoNotAffectEachOther) {
  WorldConfig cfg;
  World alone(cfg), pair(cfg);
  const VehicleState s = manoeuvring_state();
  alone.add_vehicle("a", lauv_params(), s);
  pair.add_vehicle("a", lauv_params(), s);
  VehicleState other = s;
  other.position.x() += 0.2;  // overlapping: would collide if collisions were on
  const VehicleId b = pair.add_vehicle("b", lauv_params(), other);
  hold_actuators(pair, b, 1.0, {0.2, 0.2, 0.2, 0.2});
  for (int i = 0; i < 300; ++i) {
    alone.step();
    pair.step();
  }
  EXPECT_EQ(alone.state(0).position, pair.state(0).position);
  EXPECT_EQ(alone.state(0).nu, pair.state(0).nu);
}

TEST(World, SeabedCollisionKeepsASinkingVehicleOnTheBottom) {
  VehicleParams heavy = lauv_params();
  heavy.mass.buoyancy = heavy.mass.weight - 20.0;  // sinks at about 0.4 m/s
  auto deepest = [&](bool collide) {
    WorldConfig cfg;
    cfg.environment.seabed_depth = 10.0;
    cfg.seabed_collision = collide;
    World w(cfg);
    VehicleState s;
    s.position = {0, 0, 8.0};
    const VehicleId id = w.add_vehicle("auv", heavy, s);
    double z = 0;
    for (int i = 0; i < 3000; ++i) {
      w.step();
      z = std::max(z, w.state(id).position.z());
    }
    return std::pair{z, w.state(id).nu.norm()};
  };
  const auto [z_free, v_free] = deepest(false);
  const auto [z_hit, v_hit] = deepest(true);
  EXPECT_GT(z_free, 15.0);  // nothing stops it
  const double r = heavy.hull.diameter / 2;
  EXPECT_LT(z_hit, 10.0 - r + 0.02);  // resting on the hull, a little penetration allowed
  EXPECT_GT(z_hit, 10.0 - r - 0.05);
  EXPECT_LT(v_hit, 0.01);
}

TEST(World, RejectsUnusableConfigurations) {
  WorldConfig bad_step;
  bad_step.step = 0;
  EXPECT_THROW(World{bad_step}, std::invalid_argument);
  bad_step.step = std::nan("");
  EXPECT_THROW(World{bad_step}, std::invalid_argument);
  WorldConfig rk4_contacts;
  rk4_contacts.integrator = Integrator::kRk4;
  rk4_contacts.seabed_collision = true;
  EXPECT_THROW(World{rk4_contacts}, std::invalid_argument);
  WorldConfig bad_current;
  bad_current.environment.current.time_constant = -1;
  EXPECT_THROW(World{bad_current}, std::invalid_argument);

  World w(WorldConfig{});
  VehicleState nan_state;
  nan_state.nu(2) = std::nan("");
  EXPECT_THROW(w.add_vehicle("x", lauv_params(), nan_state), std::invalid_argument);
  w.add_vehicle("ok", lauv_params(), VehicleState{});
  w.step();
  EXPECT_THROW(w.add_vehicle("late", lauv_params(), VehicleState{}), std::logic_error);
  EXPECT_THROW((void)w.state(3), std::out_of_range);
}

TEST(World, NonFiniteDynamicsStopTheWorldInsteadOfReachingTheState) {
  for (Integrator integrator : {Integrator::kOde, Integrator::kRk4}) {
    WorldConfig cfg;
    cfg.integrator = integrator;
    World w(cfg);
    VehicleState absurd;
    absurd.nu(0) = 1e200;  // finite, but u|u| overflows
    w.add_vehicle("ok", lauv_params(), manoeuvring_state());
    const VehicleId bad = w.add_vehicle("absurd", lauv_params(), absurd);
    w.step();
    EXPECT_TRUE(w.failed());
    EXPECT_EQ(w.failed_vehicle(), bad);
    EXPECT_EQ(w.tick(), 0);
    for (VehicleId id = 0; id < 2; ++id)
      EXPECT_TRUE(w.state(id).nu.allFinite() || id == bad);
    EXPECT_EQ(w.state(0).nu, manoeuvring_state().nu);  // nothing advanced
    w.step();
    EXPECT_EQ(w.tick(), 0);
  }
}

// Everything World shows, as named raw doubles.
struct Observables {
  std::vector<std::string> names;
  std::vector<double> values;

  void add(const std::string& name, const double* begin, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      names.push_back(n == 1 ? name : name + "[" + std::to_string(i) + "]");
      values.push_back(begin[i]);
    }
  }
  void add(const std::string& name, double value) { add(name, &value, 1); }
};

// Of one vehicle: state, actuator state, command and last acceleration.
void add_observables(Observables& out, const World& w, VehicleId id, const std::string& prefix) {
  const VehicleState& s = w.state(id);
  out.add(prefix + "position", s.position.data(), 3);
  out.add(prefix + "attitude", s.attitude.coeffs().data(), 4);
  out.add(prefix + "nu", s.nu.data(), 6);
  const ActuatorState& a = w.actuator_state(id);
  out.add(prefix + "rpm", a.rpm);
  out.add(prefix + "fin_angle", a.fin_angle.data(), a.fin_angle.size());
  const ActuatorCommand& c = w.command(id);
  out.add(prefix + "command.thruster", c.thruster);
  out.add(prefix + "command.fin_angle", c.fin_angle.data(), c.fin_angle.size());
  out.add(prefix + "last_acceleration", w.last_acceleration(id).data(), 6);
}

Observables observables(const World& w, VehicleId id) {
  Observables out;
  add_observables(out, w, id, "");
  return out;
}

// Of the whole world: tick, contacts, current, then every vehicle.
Observables observables(const World& w) {
  Observables out;
  out.add("tick", static_cast<double>(w.tick()));
  out.add("last_contact_count", w.last_contact_count());
  const Vector3 current = w.environment().current_ned();
  out.add("current_ned", current.data(), 3);
  for (VehicleId id = 0; id < w.vehicle_count(); ++id)
    add_observables(out, w, id, "vehicle " + std::to_string(id) + ": ");
  return out;
}

// Bit for bit (memcmp, so that -0.0 differs from 0.0 and a NaN is seen).
void expect_same_bits(const Observables& got, const Observables& expected) {
  ASSERT_EQ(got.names, expected.names);
  int differing = 0;
  for (std::size_t i = 0; i < got.values.size(); ++i) {
    if (std::memcmp(&got.values[i], &expected.values[i], sizeof(double)) != 0) {
      ++differing;
      ADD_FAILURE() << got.names[i] << " is " << got.values[i] << ", expected "
                    << expected.values[i];
    }
  }
  EXPECT_EQ(differing, 0);
}

// A world under a random current (sigma > 0, so that a step moves it). Its
// mean is zero, so that an absurd vehicle in pure surge has no lift moment in
// the first step (the random part starts at zero).
WorldConfig fleet_config(Integrator integrator, double step) {
  WorldConfig cfg;
  cfg.integrator = integrator;
  cfg.step = step;
  cfg.seed = 11;
  cfg.environment.current.sigma = 0.05;
  cfg.environment.current.time_constant = 10;
  return cfg;
}

// The k-th vehicle of a fleet: manoeuvring, or in pure surge at `speed` if
// `absurd`, and commanded away from its actuator state, so that a step moves
// its actuators. An absurd vehicle has its CG at the CB and its thruster
// commanded only, so that no moment (surge coupling into pitch through
// m·S(r_g), fins) makes it rotate.
VehicleId add_fleet_vehicle(World& w, int k, bool absurd = false, double speed = 0.0) {
  VehicleState s = manoeuvring_state();
  s.position.y() = 20.0 * k;
  VehicleParams p = lauv_params();
  if (absurd) {
    s.nu = Vector6::Zero();
    s.nu(0) = speed;
    p.mass.r_g = Vector3::Zero();
  }
  const VehicleId id = w.add_vehicle("auv" + std::to_string(k), p, s);
  ActuatorCommand c;
  c.thruster = 0.5 + 0.1 * k;
  if (!absurd)
    c.fin_angle = {0.1, -0.05 * k, 0.02, 0.1};
  w.set_command(id, c);
  return id;
}

// `vehicles` vehicles of which vehicle `bad` is at the surge speed `bad_speed`.
std::unique_ptr<World> world_with_one_absurd_vehicle(Integrator integrator, double step,
                                                     int vehicles, VehicleId bad,
                                                     double bad_speed) {
  auto w = std::make_unique<World>(fleet_config(integrator, step));
  for (int k = 0; k < vehicles; ++k)
    add_fleet_vehicle(*w, k, k == bad, bad_speed);
  return w;
}

// Steps until the world fails (or `max_steps`), and checks that the failing
// step changed nothing: every vehicle's state, actuator state, command and
// last acceleration, the current, the tick and the contact count are the bits
// from before it, and so are they after one more step. Returns the number of
// steps that succeeded.
std::int64_t expect_failing_step_commits_nothing(World& w, VehicleId bad, int max_steps) {
  Observables before = observables(w);
  for (int i = 0; i < max_steps && !w.failed(); ++i) {
    before = observables(w);
    w.step();
  }
  EXPECT_TRUE(w.failed());
  EXPECT_EQ(w.failed_vehicle(), bad);
  expect_same_bits(observables(w), before);
  const std::int64_t succeeded = w.tick();
  w.step();  // a failed world stays where it was
  EXPECT_TRUE(w.failed());
  EXPECT_EQ(w.failed_vehicle(), bad);
  expect_same_bits(observables(w), before);
  return succeeded;
}

TEST(World, FailedRk4StepCommitsNothingForAnyVehicle) {
  // 1e200 m/s: u|u| overflows in the model at the start of the step. 1e150 m/s:
  // the model is finite at the start (u|u| = 1e300), but RK4's second stage,
  // at u + dt/2·u̇ ≈ −6e296 m/s, overflows, after the earlier vehicles' next
  // states were found.
  for (const double speed : {1e200, 1e150}) {
    for (const VehicleId bad : {2, 1, 0}) {
      SCOPED_TRACE(::testing::Message() << "speed " << speed << ", absurd vehicle " << bad);
      auto w = world_with_one_absurd_vehicle(Integrator::kRk4, 0.01, 3, bad, speed);
      EXPECT_EQ(expect_failing_step_commits_nothing(*w, bad, 10), 0);
    }
  }
}

TEST(World, FailedRk4StepAfterGoodStepsCommitsNothing) {
  // 1e4 m/s is finite for the model but far outside RK4's stability region at
  // this step: the speed grows every step until it overflows. The steps before
  // leave non-zero accelerations and moved actuators that must survive the failing one.
  auto w = world_with_one_absurd_vehicle(Integrator::kRk4, 0.01, 4, 2, 1e4);
  EXPECT_GT(expect_failing_step_commits_nothing(*w, 2, 100), 0);
  EXPECT_NE(w->last_acceleration(0), Vector6::Zero());
}

TEST(World, FailedOdeStepCommitsNothingForAnyVehicle) {
  // 1e200 m/s fails in the model in the first step; 1e100 m/s gives a finite
  // first step (to about −1.3e197 m/s) and fails in the model in the second.
  for (const double speed : {1e200, 1e100}) {
    for (const VehicleId bad : {2, 1, 0}) {
      SCOPED_TRACE(::testing::Message() << "speed " << speed << ", absurd vehicle " << bad);
      auto w = world_with_one_absurd_vehicle(Integrator::kOde, 0.01, 3, bad, speed);
      const std::int64_t good_steps = expect_failing_step_commits_nothing(*w, bad, 10);
      EXPECT_EQ(good_steps, speed == 1e100 ? 1 : 0);
    }
  }
}

TEST(World, NonFiniteOdeResultIsNotCommitted) {
  // The model and the wrench are finite (u̇ ≈ −1.3e299 m/s² at 1e150 m/s), but
  // ODE's own Euler update over an absurd 1e10 s step overflows the velocity:
  // what is read back from ODE is not finite. In pure surge without fins or
  // current, no moment makes the rotation overflow first (see the next test).
  for (const VehicleId bad : {2, 1, 0}) {
    SCOPED_TRACE(::testing::Message() << "absurd vehicle " << bad);
    auto w = world_with_one_absurd_vehicle(Integrator::kOde, 1e10, 3, bad, 1e150);
    EXPECT_EQ(expect_failing_step_commits_nothing(*w, bad, 10), 0);
  }
}

TEST(World, RotationOdeCannotTakeStopsTheWorldBeforeOde) {
  // With the fins deflected, the fin moment (∝ u|u|·δ) is finite, but the
  // rotation ODE would integrate is not: at 1e150 m/s over a 1e10 s step ω
  // itself overflows in ODE's update and ODE aborts the process on the NaN
  // quaternion; at 1e80 m/s over 0.01 s ω stays finite, but the rotation
  // (about 1.5e155 rad) overflows ODE's quaternion normalisation, which
  // silently leaves a zero quaternion. Either way the step must fail before
  // ODE runs.
  struct Case {
    double step, speed;
  };
  for (const Case c : {Case{1e10, 1e150}, Case{0.01, 1e80}}) {
    for (const VehicleId bad : {2, 1}) {
      SCOPED_TRACE(::testing::Message() << "step " << c.step << ", absurd vehicle " << bad);
      auto w = world_with_one_absurd_vehicle(Integrator::kOde, c.step, 3, bad, c.speed);
      ActuatorCommand fins;
      fins.fin_angle = {0.1, 0.1, 0.1, 0.1};
      w->set_command(bad, fins);
      EXPECT_EQ(expect_failing_step_commits_nothing(*w, bad, 10), 0);
    }
  }
}

TEST(World, VehiclesOfOneWorldStepAsIfAlone) {
  // Without collisions, a world of several vehicles gives each one the bits it
  // would get alone (the current is the world's: the same for the same seed).
  for (Integrator integrator : {Integrator::kOde, Integrator::kRk4}) {
    SCOPED_TRACE(integrator == Integrator::kOde ? "ode" : "rk4");
    constexpr int kVehicles = 3;
    constexpr int kSteps = 200;
    World together(fleet_config(integrator, 0.01));
    for (int k = 0; k < kVehicles; ++k)
      add_fleet_vehicle(together, k);
    for (int i = 0; i < kSteps; ++i)
      together.step();
    ASSERT_FALSE(together.failed());
    for (int k = 0; k < kVehicles; ++k) {
      World alone(fleet_config(integrator, 0.01));
      const VehicleId id = add_fleet_vehicle(alone, k);
      for (int i = 0; i < kSteps; ++i)
        alone.step();
      expect_same_bits(observables(alone, id), observables(together, k));
    }
  }
}

}  // namespace
}  // namespace lauv::model
