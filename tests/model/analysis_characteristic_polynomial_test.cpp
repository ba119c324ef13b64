// Characteristic polynomials (Faddeev–LeVerrier) against polynomials expanded by
// hand, and their roots against the eigenvalues of the same matrix.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "lauv/model/analysis/characteristic_polynomial.hpp"
#include "lauv/model/analysis/poles.hpp"

namespace lauv::model::analysis {
namespace {

void expect_polynomial(const Polynomial& got, const Polynomial& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(got[i], want[i], tol) << "coefficient " << i;
  }
}

TEST(CharacteristicPolynomial, CompanionMatrixGivesItsPolynomial) {
  // Companion of (s+1)(s+2)(s+3)(s+4) = s⁴ + 10s³ + 35s² + 50s + 24 (bottom-row form).
  Eigen::MatrixXd a(4, 4);
  a << 0, 1, 0, 0,  //
      0, 0, 1, 0,   //
      0, 0, 0, 1,   //
      -24, -50, -35, -10;
  expect_polynomial(characteristic_polynomial(a), {1, 10, 35, 50, 24}, 1e-12);
}

TEST(CharacteristicPolynomial, TriangularMatrixGivesProductOfDiagonal) {
  // diag −1, −2, 3 (upper entries do not matter):
  // (s+1)(s+2)(s−3) = (s² + 3s + 2)(s − 3) = s³ − 7s − 6
  Eigen::MatrixXd a(3, 3);
  a << -1, 4, -5,  //
      0, -2, 7,    //
      0, 0, 3;
  expect_polynomial(characteristic_polynomial(a), {1, 0, -7, -6}, 1e-12);
}

TEST(CharacteristicPolynomial, TwoByTwoIsTraceAndDeterminant) {
  // [[a b][c d]]: s² − (a + d) s + (ad − bc) = s² − 5s − 2 for [[1 2][3 4]]
  Eigen::MatrixXd a(2, 2);
  a << 1, 2, 3, 4;
  expect_polynomial(characteristic_polynomial(a), {1, -5, -2}, 1e-12);
}

TEST(CharacteristicPolynomial, RootsMatchEigenvaluesOfADenseMatrix) {
  Eigen::MatrixXd a(4, 4);
  a << -1.3, 0.4, 2.0, 0.1,  //
      0.7, -0.2, -1.1, 0.5,  //
      -0.3, 1.9, -0.8, 0.0,  //
      0.0, 0.0, -1.0, 0.2;
  const Polynomial p = characteristic_polynomial(a);
  const Poles roots = polynomial_roots(p);
  const Poles eig = poles_of(a);
  ASSERT_EQ(roots.size(), eig.size());
  for (std::size_t i = 0; i < eig.size(); ++i) {
    EXPECT_NEAR(roots[i].real(), eig[i].real(), 1e-9);
    EXPECT_NEAR(roots[i].imag(), eig[i].imag(), 1e-9);
    EXPECT_LT(std::abs(evaluate(p, eig[i])), 1e-9);
  }
  // Trace and determinant identities: c1 = −tr A, c4 = det A (even n).
  EXPECT_NEAR(p[1], -a.trace(), 1e-12);
  EXPECT_NEAR(p[4], a.determinant(), 1e-12);
}

TEST(CharacteristicPolynomial, RejectsNonSquareAndNonFinite) {
  EXPECT_THROW(characteristic_polynomial(Eigen::MatrixXd::Zero(2, 3)), std::invalid_argument);
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(2, 2);
  a(0, 1) = std::nan("");
  EXPECT_THROW(characteristic_polynomial(a), std::invalid_argument);
}

TEST(PolynomialRoots, KnownRootsSortedByRealPart) {
  // (s − 2)(s² + 2s + 5) = s³ + 2s² + 5s − 2s² − 4s − 10 = s³ + s − 10; roots −1 ± 2j, 2
  const Poles r = polynomial_roots({1, 0, 1, -10});
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0].real(), -1.0, 1e-12);
  EXPECT_NEAR(r[0].imag(), -2.0, 1e-12);
  EXPECT_NEAR(r[1].real(), -1.0, 1e-12);
  EXPECT_NEAR(r[1].imag(), 2.0, 1e-12);
  EXPECT_NEAR(r[2].real(), 2.0, 1e-12);
  EXPECT_NEAR(max_real_part(r), 2.0, 1e-12);
  EXPECT_THROW(polynomial_roots({0, 1}), std::invalid_argument);
}

TEST(Poles, FixedSizeOverloadsSortAndAgree) {
  Eigen::Matrix3d a3;
  a3 << 3, 0, 0, 0, -2, 1, 0, -1, -2;  // 3 and −2 ± j
  const Poles p = poles_of(a3);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[0].real(), -2.0, 1e-12);
  EXPECT_NEAR(p[0].imag(), -1.0, 1e-12);
  EXPECT_NEAR(p[2].real(), 3.0, 1e-12);
  const Poles q = poles_of(Eigen::MatrixXd(a3));
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::abs(p[i] - q[i]), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace lauv::model::analysis
