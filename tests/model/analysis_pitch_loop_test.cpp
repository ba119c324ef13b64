// The closed pitch loop of the paper's eq. 7 on a hand-made linear model whose
// closed-loop polynomial is worked out by hand, and on the LAUV (Routh verdicts
// against the eigenvalues, a different method).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "lauv/model/analysis/pitch_loop.hpp"
#include "lauv_params.hpp"

namespace lauv::model::analysis {
namespace {

// w decoupled (ẇ = −w), q̇ = −2q − 3θ + δs, θ̇ = q. With Δδs = −k_p θ − k_d q + k_i ξ, ξ̇ = −θ:
//   det = (s + 1)(s³ + (2 + k_d)s² + (3 + k_p)s + k_i)      (k_i ≠ 0)
//   det = (s + 1)(s² + (2 + k_d)s + (3 + k_p))              (k_i = 0, no ξ)
VerticalLinearModel toy_model() {
  VerticalLinearModel m;
  m.trim.found = true;
  m.a << -0.5, 0, 0, 0,  // u row: not used by the loop
      0, -1, 0, 0,       //
      0, 0, -2, -3,      //
      0, 0, 1, 0;
  m.b << 0, 0, 1, 0;
  return m;
}

void expect_polynomial(const Polynomial& got, const Polynomial& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(got[i], want[i], 1e-12) << "coefficient " << i;
  }
}

TEST(PitchLoop, ProportionalDerivativeLoopOnToyModel) {
  // k_p = 1, k_d = 1: (s + 1)(s² + 3s + 4) = s³ + 4s² + 7s + 4
  const PitchLoop loop = analyse_pitch_loop(toy_model(), {1.0, 0.0, 1.0});
  EXPECT_EQ(loop.a_cl.rows(), 3);
  expect_polynomial(loop.polynomial, {1, 4, 7, 4});
  EXPECT_TRUE(loop.stable());
}

TEST(PitchLoop, IntegratorAddsAState) {
  // k_p = 1, k_d = 1, k_i = 2: (s + 1)(s³ + 3s² + 4s + 2) = s⁴ + 4s³ + 7s² + 6s + 2
  const PitchLoop loop = analyse_pitch_loop(toy_model(), {1.0, 2.0, 1.0});
  ASSERT_EQ(loop.a_cl.rows(), 4);
  EXPECT_DOUBLE_EQ(loop.a_cl(3, 2), -1.0);  // ξ̇ = −θ
  EXPECT_DOUBLE_EQ(loop.a_cl(1, 3), 2.0);   // k_i on q̇
  expect_polynomial(loop.polynomial, {1, 4, 7, 6, 2});
  EXPECT_EQ(loop.routh.verdict, RouthVerdict::kStable);
  EXPECT_LT(max_real_part(loop.poles), 0.0);
}

TEST(PitchLoop, TooMuchIntegralGainDestabilises) {
  // s³ + 3s² + 4s + k_i is Hurwitz iff 3·4 > k_i: k_i = 12 puts a pair on ±2j.
  const PitchLoop edge = analyse_pitch_loop(toy_model(), {1.0, 12.0, 1.0});
  EXPECT_EQ(edge.routh.verdict, RouthVerdict::kMarginal);
  const PitchLoop beyond = analyse_pitch_loop(toy_model(), {1.0, 20.0, 1.0});
  EXPECT_EQ(beyond.routh.verdict, RouthVerdict::kUnstable);
  EXPECT_EQ(beyond.routh.sign_changes, 2);
  EXPECT_GT(max_real_part(beyond.poles), 0.0);
}

TEST(PitchLoop, RejectsNonFiniteGains) {
  EXPECT_THROW(analyse_pitch_loop(toy_model(), {std::nan(""), 0.0, 0.0}), std::invalid_argument);
}

TEST(GainGrid, EvenlySpacedWithExactEnds) {
  const GainGrid g{-5.0, 5.0, 41};
  EXPECT_EQ(g.value(0), -5.0);
  EXPECT_EQ(g.value(40), 5.0);
  EXPECT_DOUBLE_EQ(g.value(20), 0.0);
  EXPECT_DOUBLE_EQ(g.value(1), -4.75);
}

TEST(GainSearch, ToyModelCountsByHand) {
  // P loop on the toy: s² + 2s + (3 + k_p) is stable iff k_p > −3. On the grid
  // −5 … 5 step 0.25, k_p = −3 is marginal, so the stable ones are −2.75 … 5: 32.
  const GainSearch s = search_pitch_gains(toy_model(), {-5.0, 5.0, 41});
  ASSERT_EQ(s.p.size(), 41u);
  ASSERT_EQ(s.pi.size(), 41u * 41u);
  EXPECT_EQ(s.stable_count_p(), 32);
  // PI (k_d = 0): s³ + 2s² + (3 + k_p)s + k_i is stable iff k_i > 0 and 2(3 + k_p) > k_i.
  int expected = 0;
  for (int i = 0; i < 41; ++i) {
    for (int j = 0; j < 41; ++j) {
      const double kp = -5.0 + 0.25 * i, ki = -5.0 + 0.25 * j;
      if (ki == 0.0) {
        expected += kp > -3.0 ? 1 : 0;  // no integrator: the P loop
      } else {
        expected += (ki > 0.0 && 2.0 * (3.0 + kp) > ki) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(s.stable_count_pi(), expected);
  EXPECT_THROW(search_pitch_gains(toy_model(), {1.0, 1.0, 41}), std::invalid_argument);
  EXPECT_THROW(search_pitch_gains(toy_model(), {2.0, 1.0, 41}), std::invalid_argument);
  EXPECT_THROW(search_pitch_gains(toy_model(), {0.0, 1.0, 1}), std::invalid_argument);
}

TEST(GainSearch, RouthAgreesWithPolesOnTheLauv) {
  for (bool linear : {true, false}) {
    VehicleParams p = testing::lauv_params();
    if (!linear) {
      p = without_linear_damping(p);
    }
    const HydrodynamicModel model(p);
    const VerticalTrim t = solve_vertical_trim(model, 8.5, 0.0);
    ASSERT_TRUE(t.found);
    const VerticalLinearModel lin = linearise_vertical(model, t);
    const GainSearch s = search_pitch_gains(lin, {-10.0, 10.0, 21});
    for (const auto* samples : {&s.p, &s.pi}) {
      for (const GainSample& g : *samples) {
        if (std::abs(g.max_real_part) > 1e-9) {
          EXPECT_EQ(g.stable, g.max_real_part < 0.0)
              << "kp " << g.gains.kp << " ki " << g.gains.ki << " linear " << linear;
        }
      }
    }
    // k_p = k_i = 0 is the open loop.
    EXPECT_EQ(s.p[10].gains.kp, 0.0);
    EXPECT_EQ(s.p[10].stable, max_real_part(lin.poles3()) < 0.0);
  }
}

TEST(GainSearch, PositiveElevatorPitchesNoseDown) {
  // Spec §2.5: δs > 0 dives, so ∂q̇/∂δs < 0 and the loop of eq. 7 (δs = k_p(θ_ref − θ))
  // feeds back with the restoring sign for k_p < 0.
  const HydrodynamicModel model(testing::lauv_params());
  const VerticalTrim t = solve_vertical_trim(model, 8.5, 0.0);
  ASSERT_TRUE(t.found);
  EXPECT_LT(linearise_vertical(model, t).b(2), 0.0);
}

TEST(WithoutLinearDamping, ZeroesExactlyTheLinearRows) {
  const VehicleParams p = testing::lauv_params();
  const VehicleParams z = without_linear_damping(p);
  const LinearDamping& l = z.linear_damping;
  for (double c : {l.X_u, l.Y_v, l.Z_w, l.K_p, l.M_q, l.N_r, l.Y_r, l.Z_q, l.M_w, l.N_v}) {
    EXPECT_EQ(c, 0.0);
  }
  EXPECT_EQ(z.quadratic_damping.Z_ww, p.quadratic_damping.Z_ww);
  EXPECT_EQ(z.lift.M_uw, p.lift.M_uw);
  EXPECT_EQ(z.mass.r_g, p.mass.r_g);
}

}  // namespace
}  // namespace lauv::model::analysis
