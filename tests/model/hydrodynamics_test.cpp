// The hydrodynamic model against shared/spec/lauv-model.md: the §5 check values,
// the §2.1 mass matrix, and properties that hold whatever the numbers (νᵀCν = 0,
// mirror symmetries, dissipation, the current). Expected values come from the spec
// or are derived by hand in the comments, never from the code under test.
#include "lauv/model/hydrodynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <random>
#include <string>

#include "lauv_params.hpp"

// Counting allocator: proves that an evaluation allocates nothing.
namespace {
long g_allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace lauv::model {
namespace {

using testing::lauv_params;

constexpr double kDeg = std::numbers::pi / 180.0;

// |a − b| <= rel·max(|b|, 1e-12).
::testing::AssertionResult near_rel(double a, double b, double rel) {
  const double tol = rel * std::max(std::abs(b), 1e-12);
  if (std::abs(a - b) <= tol) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << a << " vs expected " << b << " (diff " << a - b << ", tol " << tol << ")";
}

// The spec prints some vectors to 3–6 decimals: compare each entry to half a unit
// in its last printed place.
::testing::AssertionResult near_printed(double a, const std::string& printed) {
  const double b = std::stod(printed);
  const auto dot = printed.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
  const double tol = 0.5 * std::pow(10.0, -decimals) * (1.0 + 1e-9);
  if (std::abs(a - b) <= tol) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << a << " vs printed " << printed << " (tol " << tol << ")";
}

void expect_rel(const Vector6& got, const std::array<double, 6>& want, double rel,
                const char* what) {
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(near_rel(got(i), want[static_cast<std::size_t>(i)], rel))
        << what << "[" << i << "]";
  }
}

void expect_printed(const Vector6& got, const std::array<const char*, 6>& want, const char* what) {
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(near_printed(got(i), want[static_cast<std::size_t>(i)])) << what << "[" << i << "]";
  }
}

Vector6 vec6(double a, double b, double c, double d, double e, double f) {
  Vector6 v;
  v << a, b, c, d, e, f;
  return v;
}

// §5: δ₁ = δ₃ = δs (horizontal pair), δ₀ = δ₂ = δr (vertical pair).
ActuationInput check_input(double x_prop, double ds, double dr) {
  ActuationInput in;
  in.propeller_thrust = x_prop;
  in.fin_angle = {dr, ds, dr, ds};
  return in;
}

// ---------------------------------------------------------------------------
// Spec §5 check values.

TEST(HydrodynamicsCheckValues, CaseA) {
  const HydrodynamicModel model(lauv_params());
  const Vector6 eta = vec6(0, 0, 5, 0, 0, 0);
  const Vector6 nu = vec6(1.5, 0, 0, 0, 0, 0);
  const Vector6 nu_dot = model.acceleration(state_from_eta(eta, nu), check_input(8.48, 0.0, 0.0));
  expect_rel(nu_dot,
             {-0.02739066309, -0.06898463393, -0.02941176471, -13.03043085, 0.002347771122, 0},
             1e-9, "nu_dot");
}

TEST(HydrodynamicsCheckValues, CaseB) {
  const HydrodynamicModel model(lauv_params());
  const Vector6 eta = vec6(0, 0, 10, 5 * kDeg, -10 * kDeg, 30 * kDeg);
  const Vector6 nu = vec6(1.4, 0.1, -0.05, 0.2, -0.1, 0.3);
  const VehicleState state = state_from_eta(eta, nu);
  const ActuationInput in = check_input(8.0, 0.1, -0.05);

  const ForceBreakdown f = model.forces(state, in, Vector3::Zero());
  expect_printed(f.coriolis, {"-0.8392", "8.3146", "3.331", "-0.0774", "0.9219", "2.0588"},
                 "C(nu)nu");
  expect_printed(f.damping, {"-8.064", "-0.8942", "4.4826", "-0.060024", "1.53645", "-3.8566"},
                 "-(D+L)nu");
  expect_rel(f.restoring,
             {0.1736481777, 0.08583165118, 0.9810602622, 0.1515615296, -0.3066279521, 0}, 1e-9,
             "g(eta)");
  expect_printed(f.actuation, {"8.0", "-0.9408", "-1.8816", "-0.48", "-0.75264", "0.37632"}, "tau");

  // The separate entry points agree with the breakdown.
  EXPECT_TRUE(f.coriolis.isApprox(model.coriolis_forces(nu, nu), 1e-15));
  EXPECT_TRUE(f.damping.isApprox(model.damping_forces(nu), 1e-15));
  EXPECT_TRUE(f.restoring.isApprox(model.restoring_forces(state.attitude, 10.0), 1e-15));
  EXPECT_TRUE(f.actuation.isApprox(model.actuation_forces(1.4, in), 1e-15));

  expect_rel(
      model.acceleration(state, in),
      {0.03092541300, -0.3916621433, -0.05032530183, -17.11711789, 0.07760541799, -2.637657143},
      1e-9, "nu_dot");
  expect_rel(eta_dot(eta, nu),
             {1.148207210, 0.7829803361, 0.2026376007, 0.1488399899, -0.1257661926, 0.2946187561},
             1e-9, "eta_dot");
}

TEST(HydrodynamicsCheckValues, CaseC) {
  const HydrodynamicModel model(lauv_params());
  const Vector6 eta = vec6(0, 0, 20, -20 * kDeg, 25 * kDeg, -120 * kDeg);
  const Vector6 nu = vec6(0.6, -0.3, 0.2, -0.5, 0.4, -0.2);
  const Vector6 nu_dot = model.acceleration(state_from_eta(eta, nu), check_input(2.0, -0.2, 0.15));
  expect_rel(nu_dot,
             {-0.01150802585, 0.5224630007, -0.4843603159, 16.69870280, -2.004051372, 2.560590476},
             1e-9, "nu_dot");
}

// ---------------------------------------------------------------------------
// §2.1 mass matrix.

TEST(HydrodynamicsMassMatrix, EqualsSpecNumbers) {
  const HydrodynamicModel model(lauv_params());
  Matrix6 expected;
  expected << 19, 0, 0, 0, 0.18, 0,  //
      0, 34, 0, -0.18, 0, 0,         //
      0, 0, 34, 0, 0, 0,             //
      0, -0.18, 0, 0.04, 0, 0,       //
      0.18, 0, 0, 0, 2.1, 0,         //
      0, 0, 0, 0, 0, 2.1;
  const Matrix6& m = model.mass_matrix();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(m(i, j), expected(i, j), 1e-12) << "M(" << i << "," << j << ")";
    }
  }
}

TEST(HydrodynamicsMassMatrix, SymmetricPositiveDefinite) {
  const HydrodynamicModel model(lauv_params());
  const Matrix6& m = model.mass_matrix();
  EXPECT_EQ((m - m.transpose()).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::SelfAdjointEigenSolver<Matrix6> eig(m);
  ASSERT_EQ(eig.info(), Eigen::Success);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  // The smallest eigenvalue is that of the roll–sway block [34 −0.18; −0.18 0.04]:
  // λ = (34.04 − √(33.96² + 4·0.18²)) / 2.
  const double lambda = (34.04 - std::sqrt(33.96 * 33.96 + 4 * 0.18 * 0.18)) / 2;
  EXPECT_NEAR(eig.eigenvalues().minCoeff(), lambda, 1e-12);
}

TEST(HydrodynamicsMassMatrix, ConstructorRefusesIndefiniteM) {
  VehicleParams p = lauv_params();
  p.added_mass.Y_vdot = 40.0;  // M(2,2) = 18 − 40 < 0
  EXPECT_THROW(HydrodynamicModel{p}, std::invalid_argument);
}

// ---------------------------------------------------------------------------
// §2.2 Coriolis: C is skew-symmetric, so it does no work.

TEST(HydrodynamicsCoriolis, DoesNoWork) {
  // A general CG offset too, since C_RB has r_g terms that vanish for (0, 0, z_G) in parts.
  VehicleParams p = lauv_params();
  p.mass.r_g = Vector3(0.02, -0.01, 0.03);
  for (const VehicleParams& params : {lauv_params(), p}) {
    const HydrodynamicModel model(params);
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> d(-2.0, 2.0);
    for (int k = 0; k < 1000; ++k) {
      const Vector6 nu = vec6(d(rng), d(rng), d(rng), d(rng), d(rng), d(rng));
      const Matrix6 c_rb = model.coriolis_rigid_body(nu);
      const Matrix6 c_a = model.coriolis_added_mass(nu);
      const double scale = 1e-14 * (1.0 + (c_rb.norm() + c_a.norm()) * nu.squaredNorm());
      EXPECT_NEAR(nu.dot(c_rb * nu), 0.0, scale);
      EXPECT_NEAR(nu.dot(c_a * nu), 0.0, scale);
      EXPECT_NEAR(nu.dot(model.coriolis_forces(nu, nu)), 0.0, scale);
      EXPECT_LE((c_rb + c_rb.transpose()).cwiseAbs().maxCoeff(), 1e-15 * (1.0 + c_rb.norm()));
      EXPECT_LE((c_a + c_a.transpose()).cwiseAbs().maxCoeff(), 1e-15 * (1.0 + c_a.norm()));
    }
  }
}

TEST(HydrodynamicsCoriolis, MunkMomentInPitch) {
  // Pure u, w: C_RBν has −m(ν₁×ν₁) = 0 in the moment rows and C_Aν has
  // (a₁ × ν₁)_y = (Z_ẇ − X_u̇) u w = −15 u w; as an applied moment that is +15 u w (spec §2.2).
  const HydrodynamicModel model(lauv_params());
  const Vector6 nu = vec6(1.2, 0, 0.3, 0, 0, 0);
  EXPECT_NEAR(-model.coriolis_forces(nu, nu)(4), 15.0 * 1.2 * 0.3, 1e-12);
}

// ---------------------------------------------------------------------------
// Mirror symmetries. The LAUV is symmetric port/starboard, and top/bottom when the
// CG is on the axis. Reflecting the world in a plane maps the state, the fins and
// the current onto the mirrored vehicle's; the mirrored accelerations must follow.
// Reflection turns a right-handed propeller into a left-handed one, so the
// mirrored vehicle has −K_prop (its induced roll moment changes sign like p does).

struct Mirror {
  Vector6 eta_sign;           // η' = eta_sign ⊙ η (depth is kept: see below)
  Vector6 nu_sign;            // ν' = nu_sign ⊙ ν, and ν̇' = nu_sign ⊙ ν̇
  Vector3 current_sign;       // v_c' = current_sign ⊙ v_c
  std::array<int, 4> fin_of;  // δ'_i = fin_sign[i] · δ_{fin_of[i]}
  std::array<double, 4> fin_sign;
};

void check_mirror(const VehicleParams& params, const Mirror& mirror, double max_depth_offset) {
  VehicleParams mirrored_params = params;
  mirrored_params.thruster.K_prop = -params.thruster.K_prop;
  const HydrodynamicModel model(params);
  const HydrodynamicModel mirrored_model(mirrored_params);

  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const Vector6 eta =
        vec6(d(rng), d(rng), 2.0 + max_depth_offset * d(rng), d(rng), 1.2 * d(rng), 3 * d(rng));
    const Vector6 nu = vec6(1.5 + d(rng), d(rng), d(rng), d(rng), d(rng), d(rng));
    const Vector3 current(0.5 * d(rng), 0.5 * d(rng), 0.1 * d(rng));
    ActuationInput in;
    in.propeller_thrust = 10.0 * d(rng);
    for (double& a : in.fin_angle) {
      a = 0.4 * d(rng);
    }

    ActuationInput in_m = in;
    for (int i = 0; i < 4; ++i) {
      in_m.fin_angle[static_cast<std::size_t>(i)] =
          mirror.fin_sign[static_cast<std::size_t>(i)] *
          in.fin_angle[static_cast<std::size_t>(mirror.fin_of[static_cast<std::size_t>(i)])];
    }
    const Vector6 eta_m = mirror.eta_sign.cwiseProduct(eta);
    const Vector6 nu_m = mirror.nu_sign.cwiseProduct(nu);
    const Vector3 current_m = mirror.current_sign.cwiseProduct(current);

    const Vector6 a = model.acceleration(state_from_eta(eta, nu), in, current);
    const Vector6 a_m = mirrored_model.acceleration(state_from_eta(eta_m, nu_m), in_m, current_m);
    const Vector6 expected = mirror.nu_sign.cwiseProduct(a);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(a_m(i), expected(i), 1e-11 * (1.0 + a.cwiseAbs().maxCoeff()))
          << "sample " << k << " component " << i;
    }
  }
}

TEST(HydrodynamicsSymmetry, PortStarboardMirror) {
  // Reflect y → −y. Polar vectors: (x, y, z) → (x, −y, z), so v and the current's
  // east component change sign. Axial vectors (angular velocity, moments) flip the
  // other two components: p and r change sign, q does not. The rotation R' = S R S
  // with S = diag(1, −1, 1) has ZYX angles (−φ, θ, −ψ).
  // Fins: the starboard fin 1 and port fin 3 trade places and keep their heave force,
  // so δ'₁ = δ₃ and δ'₃ = δ₁; the vertical fins 0 and 2 stay where they are but their
  // sway force must flip, so δ'₀ = −δ₀ and δ'₂ = −δ₂. The CG (0, 0, z_G) is on the
  // mirror plane, so the full LAUV (with its restoring forces) is symmetric.
  const Mirror m{vec6(1, -1, 1, -1, 1, -1),
                 vec6(1, -1, 1, -1, 1, -1),
                 Vector3(1, -1, 1),
                 {0, 3, 2, 1},
                 {-1, 1, -1, 1}};
  check_mirror(lauv_params(), m, 0.0);
  // And through the surface, where the buoyancy is partial (the depth is not mirrored).
  check_mirror(lauv_params(), m, 2.1);
}

TEST(HydrodynamicsSymmetry, TopBottomMirror) {
  // Reflect z → −z (body and world). w, the current's down component, p and q change
  // sign; R' = S R S with S = diag(1, 1, −1) has ZYX angles (−φ, −θ, ψ).
  // Fins: top fin 0 and bottom fin 2 trade places and keep their sway force
  // (δ'₀ = δ₂, δ'₂ = δ₀); the horizontal fins stay and their heave force flips
  // (δ'₁ = −δ₁, δ'₃ = −δ₃).
  // Gravity is not mirrored, so this symmetry holds only without restoring forces:
  // z_G = 0 and W = B, fully submerged (depth kept, not mirrored).
  VehicleParams p = lauv_params();
  p.mass.r_g = Vector3::Zero();
  p.mass.buoyancy = p.mass.weight;
  const Mirror m{vec6(1, 1, 1, -1, -1, 1),
                 vec6(1, 1, -1, -1, -1, 1),
                 Vector3(1, 1, -1),
                 {2, 1, 0, 3},
                 {1, -1, 1, -1}};
  check_mirror(p, m, 0.0);
}

// ---------------------------------------------------------------------------
// §2.3 damping and lift, and where they dissipate energy.

TEST(HydrodynamicsDamping, SpecFormulaByHand) {
  // u = −2 (going astern), v = 0.1, everything else 0:
  //   Y = Y_v v + Y_v|v| v|v| + u Y_uv v = −2.3 − 0.8 + 4.12 = 1.02
  //   N = N_v v + N_v|v| v|v| + u N_uv v = −0.31 − 0.015 − 1.2 = −1.525
  //   X = X_u u + X_u|u| u|u| = 4.8 + 9.6 = 14.4
  const HydrodynamicModel model(lauv_params());
  const Vector6 f = model.damping_forces(vec6(-2, 0.1, 0, 0, 0, 0));
  EXPECT_NEAR(f(0), 14.4, 1e-12);
  EXPECT_NEAR(f(1), 1.02, 1e-12);
  EXPECT_NEAR(f(2), 0.0, 1e-15);
  EXPECT_NEAR(f(3), 0.0, 1e-15);
  EXPECT_NEAR(f(4), 0.0, 1e-15);
  EXPECT_NEAR(f(5), -1.525, 1e-12);
}

TEST(HydrodynamicsDamping, DissipatesAheadAndSlowlyAstern) {
  // What holds for the LAUV numbers (worked out by hand): the surge and roll rows
  // dissipate always; the cubic parts of sway–yaw and heave–pitch
  // (−80|v|v² − 9.1|r|r² + 0.3 r|r|v − 1.5 v|v|r, by AM–GM ≤ −78.9|v|³ − 8.4|r|³)
  // always dissipate; the linear + lift part is the quadratic form
  //   [−23 − 20.6u, (8.4 + 9.84u)/2; ·, −9.7 − 1.53u]
  // which is negative definite for every u > −1.105 m/s. So ν·(−(D+L)ν) ≤ 0 for
  // u ∈ [−1, 3] and any sway, heave and rates.
  const HydrodynamicModel model(lauv_params());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::uniform_real_distribution<double> surge(-1.0, 3.0);
  for (int k = 0; k < 5000; ++k) {
    const Vector6 nu = vec6(surge(rng), d(rng), d(rng), 3 * d(rng), d(rng), d(rng));
    EXPECT_LE(nu.dot(model.damping_forces(nu)), 0.0) << nu.transpose();
  }
}

TEST(HydrodynamicsDamping, LiftInjectsEnergyFastAstern) {
  // The limit of the paper's model, not a bug: its lift terms are odd in u, so going
  // astern fast enough the lift pushes the vehicle sideways instead of resisting.
  // From SpecFormulaByHand: at u = −2, v = 0.1 the sway force is +1.02 N.
  const HydrodynamicModel model(lauv_params());
  const Vector6 nu = vec6(-2, 0.1, 0, 0, 0, 0);
  const Vector6 f = model.damping_forces(nu);
  EXPECT_GT(nu(1) * f(1), 0.0);
}

TEST(HydrodynamicsDamping, NoPowerFromTheRestOfTheModel) {
  // Zero current, zero actuation, no restoring (W = B, z_G = 0): the power of the
  // net force is the damping's, since C does no work, and so is ≤ 0 where damping
  // dissipates (above).
  VehicleParams p = lauv_params();
  p.mass.r_g = Vector3::Zero();
  p.mass.buoyancy = p.mass.weight;
  const HydrodynamicModel model(p);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    const Vector6 eta = vec6(0, 0, 3 + d(rng), d(rng), d(rng), 3 * d(rng));
    const Vector6 nu = vec6(1 + d(rng), d(rng), d(rng), d(rng), d(rng), d(rng));
    const ForceBreakdown f =
        model.forces(state_from_eta(eta, nu), ActuationInput{}, Vector3::Zero());
    EXPECT_EQ(f.actuation, Vector6::Zero());
    EXPECT_LE(f.restoring.cwiseAbs().maxCoeff(), 1e-13);
    const double power = nu.dot(f.net());
    EXPECT_LE(power, 0.0);
    EXPECT_NEAR(power, nu.dot(f.damping), 1e-12 * (1.0 + std::abs(power)));
  }
}

// ---------------------------------------------------------------------------
// §2.4 restoring forces and the surface.

TEST(HydrodynamicsRestoring, SubmergedFractionLimits) {
  const HydrodynamicModel model(lauv_params());  // d = 0.15
  EXPECT_EQ(model.submerged_fraction(-1.0), 0.0);
  EXPECT_EQ(model.submerged_fraction(-0.075), 0.0);  // bottom of the hull at the surface
  EXPECT_EQ(model.submerged_fraction(0.075), 1.0);   // top of the hull at the surface
  EXPECT_EQ(model.submerged_fraction(5.0), 1.0);
  EXPECT_NEAR(model.submerged_fraction(0.0), 0.5, 1e-15);
  // Half a unit circle's segment between 0 and the chord is symmetric: f(z) + f(−z) = 1.
  EXPECT_NEAR(model.submerged_fraction(0.03) + model.submerged_fraction(-0.03), 1.0, 1e-15);
}

TEST(HydrodynamicsRestoring, SubmergedFractionMonotoneAndEqualsArea) {
  const HydrodynamicModel model(lauv_params());
  const double a = 0.075;
  double previous = -1.0;
  for (int i = 0; i <= 400; ++i) {
    const double depth = -0.1 + 0.2 * i / 400.0;
    const double f = model.submerged_fraction(depth);
    EXPECT_GE(f, previous);
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    previous = f;
  }
  // A different method: a point of the section at s below the axis (s ∈ [−a, a]) is at
  // depth + s and wet when that is > 0. Integrate the chord width 2√(a² − s²) over
  // s ∈ [max(−a, −depth), a] with Simpson's rule and divide by πa².
  for (double depth : {-0.06, -0.0375, -0.01, 0.02, 0.0375, 0.07}) {
    const int n = 20000;
    const double s0 = std::max(-a, -depth), s1 = a;
    double sum = 0.0;
    for (int j = 0; j <= n; ++j) {
      const double s = s0 + (s1 - s0) * j / n;
      const double w = 2.0 * std::sqrt(std::max(0.0, a * a - s * s));
      sum += w * ((j == 0 || j == n) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0));
    }
    const double area = sum * (s1 - s0) / n / 3.0;
    EXPECT_NEAR(model.submerged_fraction(depth), area / (std::numbers::pi * a * a), 2e-6)
        << "depth " << depth;
  }
}

TEST(HydrodynamicsRestoring, HalfBuoyancyAtTheSurface) {
  // Level, axis at the surface: half of B acts, g_z = −(W − B/2) = −(176.58 − 88.79).
  const HydrodynamicModel model(lauv_params());
  const Vector6 g = model.restoring_forces(Quaternion::Identity(), 0.0);
  EXPECT_NEAR(g(2), -87.79, 1e-12);
  EXPECT_NEAR(g.norm(), 87.79, 1e-12);
  // Out of the water: all weight, no buoyancy.
  EXPECT_NEAR(model.restoring_forces(Quaternion::Identity(), -1.0)(2), -176.58, 1e-12);
}

TEST(HydrodynamicsRestoring, GeneralCgOffset) {
  // r_g = (x_G, y_G, z_G), level attitude: f_g = (0, 0, W), r_g × f_g = (y_G W, −x_G W, 0),
  // g = −[f_g + f_b; r_g × f_g] = (0, 0, B − W, −y_G W, x_G W, 0).
  VehicleParams p = lauv_params();
  p.mass.r_g = Vector3(0.02, -0.01, 0.03);
  const HydrodynamicModel model(p);
  const Vector6 g = model.restoring_forces(Quaternion::Identity(), 10.0);
  const double w = 176.58, b = 177.58;
  const Vector6 expected = vec6(0, 0, b - w, 0.01 * w, 0.02 * w, 0);
  EXPECT_LE((g - expected).cwiseAbs().maxCoeff(), 1e-12) << g.transpose();
}

// ---------------------------------------------------------------------------
// §2.5 actuation.

TEST(HydrodynamicsActuation, DifferentialFinsRoll) {
  // δ₁ = +0.1, δ₃ = −0.1 at u = 1.5: F₁z = ½(−9.6)(2.25)(0.1) = −1.08, F₃z = +1.08.
  // K = y₁F₁z + y₃F₃z = 0.1(−1.08) + (−0.1)(1.08) = −0.216; Z = 0; M = −x(F₁z + F₃z) = 0.
  const HydrodynamicModel model(lauv_params());
  ActuationInput in;
  in.fin_angle = {0.0, 0.1, 0.0, -0.1};
  const Vector6 tau = model.actuation_forces(1.5, in);
  const Vector6 expected = vec6(0, 0, 0, -0.216, 0, 0);
  EXPECT_LE((tau - expected).cwiseAbs().maxCoeff(), 1e-12) << tau.transpose();
}

TEST(HydrodynamicsActuation, SingleTopFin) {
  // Fin 0 at r₀ = (−0.4, 0, −0.1), δ₀ = 0.2, u = 1: F = (0, ½·9.6·0.2, 0) = (0, 0.96, 0),
  // r₀ × F = (−z F_y, 0, x F_y) = (0.096, 0, −0.384). Propeller 5 N adds X = 5, K = −0.3.
  const HydrodynamicModel model(lauv_params());
  ActuationInput in;
  in.propeller_thrust = 5.0;
  in.fin_angle = {0.2, 0.0, 0.0, 0.0};
  const Vector6 tau = model.actuation_forces(1.0, in);
  const Vector6 expected = vec6(5, 0.96, 0, 0.096 - 0.3, 0, -0.384);
  EXPECT_LE((tau - expected).cwiseAbs().maxCoeff(), 1e-12) << tau.transpose();
  // Astern, u|u| < 0: the fin force reverses, the propeller's does not.
  const Vector6 astern = model.actuation_forces(-1.0, in);
  const Vector6 expected_astern = vec6(5, -0.96, 0, -0.096 - 0.3, 0, 0.384);
  EXPECT_LE((astern - expected_astern).cwiseAbs().maxCoeff(), 1e-12) << astern.transpose();
}

TEST(HydrodynamicsActuation, PositiveElevatorDives) {
  // Spec §2.5: positive δs (horizontal pair) gives M = M_uuδs u² δs < 0, nose down, so
  // the vehicle dives; Z = Z_uuδs u² δs. At u = 1.4: u² = 1.96.
  const HydrodynamicModel model(lauv_params());
  const Vector6 tau = model.actuation_forces(1.4, check_input(0.0, 0.1, 0.0));
  EXPECT_LT(tau(4), 0.0);
  EXPECT_NEAR(tau(4), -3.84 * 1.96 * 0.1, 1e-12);
  EXPECT_NEAR(tau(2), -9.6 * 1.96 * 0.1, 1e-12);
}

// ---------------------------------------------------------------------------
// §2.6 current.

TEST(HydrodynamicsCurrent, RelativeVelocityByHand) {
  // Heading east (ψ = 90°), current 1 m/s north: north is the body's −y (port side),
  // so Rᵀv_c = (0, −1, 0) and ν_r = ν − (0, −1, 0, 0, 0, 0).
  const VehicleState s = state_from_eta(vec6(0, 0, 5, 0, 0, 90 * kDeg), vec6(1, 0, 0, 0.1, 0, 0));
  const Vector6 nu_r = HydrodynamicModel::relative_velocity(s, Vector3(1, 0, 0));
  const Vector6 expected = vec6(1, 1, 0, 0.1, 0, 0);
  EXPECT_LE((nu_r - expected).cwiseAbs().maxCoeff(), 1e-15) << nu_r.transpose();
}

TEST(HydrodynamicsCurrent, MovingWithTheWaterFeelsNoHydrodynamicForce) {
  const HydrodynamicModel model(lauv_params());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const Quaternion att = quaternion_from_euler(d(rng), 1.2 * d(rng), 3 * d(rng));
    const Vector3 current(d(rng), d(rng), 0.2 * d(rng));
    VehicleState s;
    s.position = Vector3(0, 0, 10);
    s.attitude = att;
    s.nu.head<3>() = att.toRotationMatrix().transpose() * current;
    ActuationInput in;
    in.fin_angle = {0.3, -0.2, 0.1, 0.25};
    const ForceBreakdown f = model.forces(s, in, current);
    // ν_r is zero up to the round-off of Rᵀv_c (~1e-16), times coefficients ~80.
    EXPECT_LE(f.damping.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE(f.actuation.cwiseAbs().maxCoeff(), 1e-12);
    // Only the rigid-body Coriolis term is left (zero too here: ν₂ = 0 and ν₁ × ν₁ = 0).
    EXPECT_LE((f.coriolis - model.coriolis_rigid_body(s.nu) * s.nu).cwiseAbs().maxCoeff(), 1e-14);
  }
}

// ---------------------------------------------------------------------------
// Real-time: an evaluation allocates nothing.

TEST(HydrodynamicsRealTime, AccelerationDoesNotAllocate) {
  const HydrodynamicModel model(lauv_params());
  const VehicleState s =
      state_from_eta(vec6(0, 0, 10, 0.1, -0.2, 0.5), vec6(1.4, 0.1, -0.05, 0.2, -0.1, 0.3));
  const ActuationInput in = check_input(8.0, 0.1, -0.05);
  const Vector3 current(0.2, -0.1, 0.0);
  Vector6 sum = Vector6::Zero();
  const long before = g_allocations;
  for (int k = 0; k < 100; ++k) {
    sum += model.acceleration(s, in, current);
    sum += model.forces(s, in, current).net();
  }
  const long after = g_allocations;
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(sum.allFinite());
}

TEST(Restoring, ALeaksLostBuoyancyPullsTheHullDownByJustThatMuch) {
  HydrodynamicModel m(lauv_params());
  const Quaternion level = Quaternion::Identity();
  const Vector6 healthy = m.restoring_forces(level, 5.0);
  m.set_buoyancy_loss(2.5);
  const Vector6 leaking = m.restoring_forces(level, 5.0);
  // g(η)'s heave is B − W level (it sits on the left of M ν̇ + ... + g = τ):
  // 2.5 N less buoyancy is 2.5 N less g, so 2.5 N more net force down.
  EXPECT_NEAR(leaking(2) - healthy(2), -2.5, 1e-12);
  EXPECT_EQ(leaking.tail<3>(), healthy.tail<3>()) << "lost at the CB: no moment";
  m.set_buoyancy_loss(1e9);
  EXPECT_EQ(m.buoyancy_loss(), lauv_params().mass.buoyancy) << "no more than all of it";
  m.set_buoyancy_loss(std::nan(""));
  EXPECT_EQ(m.buoyancy_loss(), lauv_params().mass.buoyancy) << "a NaN changes nothing";
}

}  // namespace
}  // namespace lauv::model
