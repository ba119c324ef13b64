// The vertical-plane linearisation against a Jacobian derived by hand from the
// spec (§2.1 mass matrix, §2.2 Coriolis, §2.3 damping, §2.4 restoring, §2.5
// fins) in the plane v = p = r = 0, and its poles against a second method.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "lauv/model/analysis/characteristic_polynomial.hpp"
#include "lauv/model/analysis/vertical_linearisation.hpp"
#include "lauv_params.hpp"

namespace lauv::model::analysis {
namespace {

// The vertical-plane net force (X, Z, M) at (u, w, q, θ), u > 0, worked out from
// the spec: C(ν)ν with ν₁ = (u, 0, w), ν₂ = (0, q, 0), r_g = (0, 0, z_G) gives
//   X: (m − Z_ẇ) q w,   Z: −(m − X_u̇) u q − m z_G q²,   M: m z_G q w + (Z_ẇ − X_u̇) u w
// (with M_q̇ = 0), to be subtracted; damping and lift from §2.3; g(η) from §2.4;
// the fin pair gives Z = Z_uuδs u² δs and M = M_uuδs u² δs.
// Its analytic Jacobian J (3×4, columns u, w, q, θ) and ∂/∂δs:
struct HandModel {
  Eigen::Matrix<double, 3, 4> jac;
  Vector3 dds;
};

HandModel hand_jacobian(const VehicleParams& p, double u, double w, double q, double theta,
                        double ds) {
  const double m = p.mass.mass, zg = p.mass.r_g.z(), wb = p.mass.weight - p.mass.buoyancy;
  const double W = p.mass.weight;
  const double xud = p.added_mass.X_udot, zwd = p.added_mass.Z_wdot;
  const auto& l = p.linear_damping;
  const auto& d = p.quadratic_damping;
  const auto& lf = p.lift;
  const auto& f = p.fins;
  HandModel h;
  // X = X_prop + X_u u + X_uu u|u| − (m − Z_ẇ) q w − (W−B) sin θ
  h.jac.row(0) << l.X_u + 2 * d.X_uu * std::abs(u), -(m - zwd) * q, -(m - zwd) * w,
      -wb * std::cos(theta);
  // Z = Z_uuδs u² δs + Z_w w + Z_q q + Z_ww w|w| + Z_qq q|q| + u (Z_uw w + Z_uq q)
  //     + (m − X_u̇) u q + m z_G q² + (W−B) cos θ
  h.jac.row(1) << 2 * f.Z_uuds * u * ds + lf.Z_uw * w + lf.Z_uq * q + (m - xud) * q,
      l.Z_w + 2 * d.Z_ww * std::abs(w) + lf.Z_uw * u,
      l.Z_q + 2 * d.Z_qq * std::abs(q) + lf.Z_uq * u + (m - xud) * u + 2 * m * zg * q,
      -wb * std::sin(theta);
  // M = M_uuδs u² δs + M_w w + M_q q + M_ww w|w| + M_qq q|q| + u (M_uw w + M_uq q)
  //     − m z_G q w − (Z_ẇ − X_u̇) u w − z_G W sin θ
  h.jac.row(2) << 2 * f.M_uuds * u * ds + lf.M_uw * w + lf.M_uq * q - (zwd - xud) * w,
      l.M_w + 2 * d.M_ww * std::abs(w) + lf.M_uw * u - m * zg * q - (zwd - xud) * u,
      l.M_q + 2 * d.M_qq * std::abs(q) + lf.M_uq * u - m * zg * w, -zg * W * std::cos(theta);
  h.dds << 0.0, f.Z_uuds * u * u, f.M_uuds * u * u;
  return h;
}

// Spec §2.1 restricted to (u, w, q): [[m − X_u̇, 0, m z_G], [0, m − Z_ẇ, 0], [m z_G, 0, I_y − M_q̇]].
Matrix3 hand_mass(const VehicleParams& p) {
  const double m = p.mass.mass, zg = p.mass.r_g.z();
  Matrix3 mm;
  mm << m - p.added_mass.X_udot, 0, m * zg,  //
      0, m - p.added_mass.Z_wdot, 0,         //
      m * zg, 0, p.mass.I_y - p.added_mass.M_qdot;
  return mm;
}

void expect_matrix_near(const Matrix4& a, const Matrix4& b, double tol) {
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(a(i, j), b(i, j), tol * std::max(1.0, std::abs(b(i, j)))) << i << "," << j;
    }
  }
}

TEST(VerticalLinearisation, MatchesTheHandDerivedJacobian) {
  for (double zg : {0.01, 0.03}) {
    VehicleParams p = testing::lauv_params();
    p.mass.r_g.z() = zg;
    const HydrodynamicModel model(p);
    for (double ds : {-0.05, 0.0, 0.1}) {
      const VerticalTrim t = solve_vertical_trim(model, 8.5, ds);
      ASSERT_TRUE(t.found) << t.reason;
      const VerticalLinearModel lin = linearise_vertical(model, t);
      const HandModel h = hand_jacobian(p, t.u, t.w, 0.0, t.theta, ds);
      const Matrix3 minv = hand_mass(p).inverse();
      Matrix4 a_hand = Matrix4::Zero();
      a_hand.topRows<3>() = minv * h.jac;
      a_hand(3, 2) = 1.0;  // θ̇ = q
      Vector4 b_hand = Vector4::Zero();
      b_hand.head<3>() = minv * h.dds;
      expect_matrix_near(lin.a, a_hand, 1e-7);
      for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(lin.b(i), b_hand(i), 1e-7 * std::max(1.0, std::abs(b_hand(i))));
      }
    }
  }
}

TEST(VerticalLinearisation, StepSizeDoesNotMatter) {
  const VehicleParams p = testing::lauv_params();
  const HydrodynamicModel model(p);
  const VerticalTrim t = solve_vertical_trim(model, 8.5, 0.05);
  ASSERT_TRUE(t.found);
  const VerticalLinearModel coarse = linearise_vertical(model, t, 1e-4);
  const VerticalLinearModel fine = linearise_vertical(model, t, 1e-6);
  expect_matrix_near(coarse.a, fine.a, 1e-6);
  EXPECT_LT((coarse.b - fine.b).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_THROW(linearise_vertical(model, t, 0.0), std::invalid_argument);
}

TEST(VerticalLinearisation, EquilibriumIsAFixedPoint) {
  const HydrodynamicModel model(testing::lauv_params());
  const VerticalTrim t = solve_vertical_trim(model, 8.5, -0.05);
  ASSERT_TRUE(t.found);
  const Vector4 xdot =
      vertical_state_derivative(model, 8.5, -0.05, Vector4(t.u, t.w, 0.0, t.theta), t.depth);
  EXPECT_LT(xdot.lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(VerticalLinearisation, PolesAreRootsOfTheCharacteristicPolynomial) {
  const HydrodynamicModel model(testing::lauv_params());
  const VerticalTrim t = solve_vertical_trim(model, 8.5, 0.05);
  ASSERT_TRUE(t.found);
  const VerticalLinearModel lin = linearise_vertical(model, t);
  const Poles p3 = lin.poles3();
  const Poles p4 = lin.poles4();
  const Poles r3 = polynomial_roots(characteristic_polynomial(lin.a.bottomRightCorner<3, 3>()));
  const Poles r4 = polynomial_roots(characteristic_polynomial(lin.a));
  ASSERT_EQ(p3.size(), 3u);
  ASSERT_EQ(p4.size(), 4u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(p3[i] - r3[i]), 1e-8);
  }
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT(std::abs(p4[i] - r4[i]), 1e-8);
  }
  for (std::size_t i = 1; i < p4.size(); ++i) {
    EXPECT_LE(p4[i - 1].real(), p4[i].real());
  }
}

TEST(VerticalLinearisation, NeedsAnEquilibrium) {
  const HydrodynamicModel model(testing::lauv_params());
  VerticalTrim none;
  EXPECT_THROW(linearise_vertical(model, none), std::invalid_argument);
}

}  // namespace
}  // namespace lauv::model::analysis
