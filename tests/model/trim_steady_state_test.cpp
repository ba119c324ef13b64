// The open-loop simulation settles on the equilibrium the trim analysis
// computes: two independent routes (time integration in the world, Newton on
// the force balance) to the same point.
#include <gtest/gtest.h>

#include <cmath>

#include "lauv/model/analysis/vertical_trim.hpp"
#include "lauv/model/world.hpp"
#include "lauv_params.hpp"

namespace lauv::model {
namespace {

// The paper's vertical-plane analysis ignores the propeller's induced roll
// moment; the 6-DOF vehicle rolls under it and settles elsewhere. Compare like
// with like: the same vehicle without K_prop.
VehicleParams vertical_plane_lauv() {
  VehicleParams p = testing::lauv_params();
  p.thruster.K_prop = 0.0;
  return p;
}

struct Steady {
  double u, w, theta;
};

Steady simulate_to_steady_state(Integrator integrator, double thrust, double ds) {
  const VehicleParams p = vertical_plane_lauv();
  WorldConfig cfg;
  cfg.integrator = integrator;
  World world(cfg);
  VehicleState start;
  start.position.z() = 1000;  // deep: no surface within 300 s at these depth rates
  start.nu(0) = 1.0;
  const VehicleId id = world.add_vehicle("lauv", p, start);
  ActuatorCommand c;
  c.thruster = ThrusterDynamics(p.thruster).command_for_thrust(thrust);
  c.fin_angle = {0.0, ds, 0.0, ds};
  world.set_command(id, c);
  for (int i = 0; i < 30000; ++i)
    world.step();  // 300 s; slowest pole ≈ −0.15 /s
  const VehicleState& s = world.state(id);
  return {s.nu(0), s.nu(2), euler_from_quaternion(s.attitude)(1)};
}

class TrimSteadyState : public ::testing::TestWithParam<double> {};

TEST_P(TrimSteadyState, SimulationSettlesOnTheTrimEquilibrium) {
  const double ds = GetParam();
  const double thrust = 8.5;
  const HydrodynamicModel model(vertical_plane_lauv());
  const analysis::VerticalTrim trim = analysis::solve_vertical_trim(model, thrust, ds);
  ASSERT_TRUE(trim.found) << trim.reason;
  for (Integrator integrator : {Integrator::kOde, Integrator::kRk4}) {
    const Steady s = simulate_to_steady_state(integrator, thrust, ds);
    EXPECT_NEAR(s.u, trim.u, 1e-4);
    EXPECT_NEAR(s.w, trim.w, 1e-4);
    EXPECT_NEAR(s.theta, trim.theta, 1e-4);
  }
}

INSTANTIATE_TEST_SUITE_P(Elevators, TrimSteadyState,
                         ::testing::Values(-0.1, -0.03, 0.0, 0.05, 0.15));

}  // namespace
}  // namespace lauv::model
