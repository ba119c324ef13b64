// Cost of the model's hot path: one right-hand-side evaluation and one world
// step (actuators, hydrodynamic wrench, dWorldStep) for 1, 10 and 100
// vehicles. Figures only; docs/performance.md reports them.
#include <benchmark/benchmark.h>

#include "lauv/model/vehicle_file.hpp"
#include "lauv/model/world.hpp"

namespace lauv::model {
namespace {

const VehicleParams& lauv() {
  static const VehicleParams p = load_vehicle_file(LAUV_SOURCE_DIR "/config/vehicles/lauv.yaml");
  return p;
}

VehicleState cruising(double y) {
  Vector6 eta, nu;
  eta << 0, y, 10, 0.05, -0.1, 0.3;
  nu << 1.4, 0.1, -0.05, 0.2, -0.1, 0.3;
  return state_from_eta(eta, nu);
}

void BM_Acceleration(benchmark::State& st) {
  const HydrodynamicModel m(lauv());
  VehicleState s = cruising(0);
  ActuationInput in;
  in.propeller_thrust = 8.0;
  in.fin_angle = {-0.05, 0.1, -0.05, 0.1};
  const Vector3 current(0.1, 0.05, 0);
  for (auto _ : st) {
    benchmark::DoNotOptimize(s);
    Vector6 a = m.acceleration(s, in, current);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_Acceleration);

void world_step(benchmark::State& st, Integrator integrator) {
  WorldConfig cfg;
  cfg.integrator = integrator;
  World w(cfg);
  const int n = static_cast<int>(st.range(0));
  ActuatorCommand c;
  c.thruster = 0.77;
  c.fin_angle = {-0.05, 0.1, -0.05, 0.1};
  for (int i = 0; i < n; ++i) {
    const VehicleId id = w.add_vehicle("auv" + std::to_string(i), lauv(), cruising(5.0 * i));
    w.set_command(id, c);
  }
  for (auto _ : st)
    w.step();
  st.counters["vehicles"] = n;
  st.counters["per_vehicle_ns"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}

void BM_WorldStepOde(benchmark::State& st) {
  world_step(st, Integrator::kOde);
}
void BM_WorldStepRk4(benchmark::State& st) {
  world_step(st, Integrator::kRk4);
}
BENCHMARK(BM_WorldStepOde)->Arg(1)->Arg(10)->Arg(100);
BENCHMARK(BM_WorldStepRk4)->Arg(1)->Arg(10)->Arg(100);

}  // namespace
}  // namespace lauv::model

BENCHMARK_MAIN();
