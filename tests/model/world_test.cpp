#include "lauv/model/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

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

}  // namespace
}  // namespace lauv::model
