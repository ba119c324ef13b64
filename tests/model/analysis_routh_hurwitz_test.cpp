// Routh–Hurwitz on polynomials whose roots are known: each polynomial is
// expanded by hand from its factors in the comment above it, and the expected
// Routh rows are worked out by hand too.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "lauv/model/analysis/routh_hurwitz.hpp"

namespace lauv::model::analysis {
namespace {

TEST(RouthHurwitz, FourStableRealRootsGiveOneSignColumn) {
  // (s+1)(s+2)(s+3)(s+4) = (s²+3s+2)(s²+7s+12) = s⁴ + 10s³ + 35s² + 50s + 24
  const RouthArray r = routh_hurwitz({1, 10, 35, 50, 24});
  // rows: [1 35 24] [10 50] [(350−50)/10 = 30, 24] [(1500−240)/30 = 42] [24]
  ASSERT_EQ(r.first_column.size(), 5u);
  EXPECT_DOUBLE_EQ(r.first_column[0], 1.0);
  EXPECT_DOUBLE_EQ(r.first_column[1], 10.0);
  EXPECT_DOUBLE_EQ(r.first_column[2], 30.0);
  EXPECT_DOUBLE_EQ(r.first_column[3], 42.0);
  EXPECT_DOUBLE_EQ(r.first_column[4], 24.0);
  EXPECT_DOUBLE_EQ(r.rows[2][1], 24.0);
  EXPECT_EQ(r.sign_changes, 0);
  EXPECT_TRUE(r.epsilon_rows.empty());
  EXPECT_TRUE(r.auxiliary_rows.empty());
  EXPECT_EQ(r.verdict, RouthVerdict::kStable);
  EXPECT_EQ(to_string(r.verdict), "stable");
}

TEST(RouthHurwitz, NegativeLeadingCoefficientDoesNotChangeTheVerdict) {
  // −(s+1)(s+2) = −s² − 3s − 2: same roots, every entry negative.
  const RouthArray r = routh_hurwitz({-1, -3, -2});
  EXPECT_EQ(r.sign_changes, 0);
  EXPECT_EQ(r.verdict, RouthVerdict::kStable);
}

TEST(RouthHurwitz, OneRightHalfPlaneRootIsOneSignChange) {
  // (s−1)(s+2)(s+3) = (s−1)(s²+5s+6) = s³ + 4s² + s − 6
  const RouthArray r = routh_hurwitz({1, 4, 1, -6});
  // rows: [1 1] [4 −6] [(4·1 − 1·(−6))/4 = 2.5] [−6]
  ASSERT_EQ(r.first_column.size(), 4u);
  EXPECT_DOUBLE_EQ(r.first_column[2], 2.5);
  EXPECT_DOUBLE_EQ(r.first_column[3], -6.0);
  EXPECT_EQ(r.sign_changes, 1);
  EXPECT_EQ(r.verdict, RouthVerdict::kUnstable);
}

TEST(RouthHurwitz, UnstableComplexPairIsTwoSignChanges) {
  // (s+1)(s² − 2s + 5), roots −1 and 1 ± 2j: s³ − s² + 3s + 5
  const RouthArray r = routh_hurwitz({1, -1, 3, 5});
  // rows: [1 3] [−1 5] [(−1·3 − 1·5)/(−1) = 8] [5]
  EXPECT_DOUBLE_EQ(r.first_column[1], -1.0);
  EXPECT_DOUBLE_EQ(r.first_column[2], 8.0);
  EXPECT_EQ(r.sign_changes, 2);
  EXPECT_EQ(r.verdict, RouthVerdict::kUnstable);
}

TEST(RouthHurwitz, ZeroFirstElementUsesEpsilonAndCountsTwoRoots) {
  // (s−1)(s−2)(s+3) = (s² − 3s + 2)(s + 3) = s³ − 7s + 6: no s² term.
  const RouthArray r = routh_hurwitz({1, 0, -7, 6});
  // rows: [1 −7] [0→ε 6] [(ε·(−7) − 6)/ε ≈ −6/ε] [6]: signs + + − + → 2 changes
  ASSERT_EQ(r.epsilon_rows.size(), 1u);
  EXPECT_EQ(r.epsilon_rows[0], 1);
  EXPECT_GT(r.first_column[1], 0.0);
  EXPECT_LT(r.first_column[1], 1e-6);
  EXPECT_LT(r.first_column[2], 0.0);
  EXPECT_DOUBLE_EQ(r.first_column[3], 6.0);
  EXPECT_EQ(r.sign_changes, 2);
  EXPECT_EQ(r.verdict, RouthVerdict::kUnstable);
}

TEST(RouthHurwitz, TextbookEpsilonCaseOfDegreeFive) {
  // s⁵ + 2s⁴ + 2s³ + 4s² + 11s + 10 (Nise, Control Systems Engineering, ex. 6.2):
  // rows [1 2 11] [2 4 10] [0→ε 6] [(4ε−12)/ε < 0, 10] [≈6] [10]: two RHP roots.
  const Polynomial p = {1, 2, 2, 4, 11, 10};
  const RouthArray r = routh_hurwitz(p);
  EXPECT_EQ(r.epsilon_rows.size(), 1u);
  EXPECT_EQ(r.sign_changes, 2);
  EXPECT_EQ(r.verdict, RouthVerdict::kUnstable);
  // Cross-check with the roots (companion eigenvalues, a different method).
  int rhp = 0;
  for (const auto& root : polynomial_roots(p)) {
    rhp += root.real() > 0.0 ? 1 : 0;
  }
  EXPECT_EQ(rhp, 2);
}

TEST(RouthHurwitz, RowOfZerosFromImaginaryPairIsMarginal) {
  // (s² + 1)(s + 1)(s + 2) = (s² + 1)(s² + 3s + 2) = s⁴ + 3s³ + 3s² + 3s + 2, roots ±j, −1, −2
  const RouthArray r = routh_hurwitz({1, 3, 3, 3, 2});
  // rows: [1 3 2] [3 3] [(9−3)/3 = 2, (6−0)/3 = 2] [(6−6)/2 = 0, 0] ← zero row
  // auxiliary A(s) = 2s² + 2 (from row s²), A'(s) = 4s → row s¹ = [4], then [2].
  ASSERT_EQ(r.auxiliary_rows.size(), 1u);
  EXPECT_EQ(r.auxiliary_rows[0], 3);
  EXPECT_DOUBLE_EQ(r.first_column[3], 4.0);
  EXPECT_DOUBLE_EQ(r.first_column[4], 2.0);
  EXPECT_EQ(r.sign_changes, 0);
  EXPECT_EQ(r.verdict, RouthVerdict::kMarginal);
  EXPECT_EQ(to_string(r.verdict), "marginal");
}

TEST(RouthHurwitz, RowOfZerosWithARightHalfPlaneRoot) {
  // s⁴ − 1 = (s − 1)(s + 1)(s² + 1): row s³ is all zero at once.
  const RouthArray r = routh_hurwitz({1, 0, 0, 0, -1});
  // A(s) = s⁴ − 1, A' = 4s³ → row s³ = [4 0]; row s² = [0→ε, −1];
  // row s¹ = (ε·0 − 4·(−1))/ε = 4/ε > 0; row s⁰ = −1: signs + + + + − → 1 change.
  ASSERT_EQ(r.auxiliary_rows.size(), 1u);
  EXPECT_EQ(r.auxiliary_rows[0], 1);
  EXPECT_DOUBLE_EQ(r.first_column[1], 4.0);
  EXPECT_EQ(r.epsilon_rows.size(), 1u);
  EXPECT_DOUBLE_EQ(r.first_column[4], -1.0);
  EXPECT_EQ(r.sign_changes, 1);
  EXPECT_EQ(r.verdict, RouthVerdict::kUnstable);
}

TEST(RouthHurwitz, RootAtTheOriginIsMarginal) {
  // s(s² + s + 1) = s³ + s² + s: last row is zero, A(s) = s from row s¹.
  const RouthArray r = routh_hurwitz({1, 1, 1, 0});
  EXPECT_EQ(r.sign_changes, 0);
  EXPECT_EQ(r.verdict, RouthVerdict::kMarginal);
}

TEST(RouthHurwitz, LowDegrees) {
  EXPECT_EQ(routh_hurwitz({5}).verdict, RouthVerdict::kStable);     // no roots
  EXPECT_EQ(routh_hurwitz({1, 2}).verdict, RouthVerdict::kStable);  // s = −2
  EXPECT_EQ(routh_hurwitz({1, -2}).sign_changes, 1);                // s = 2
  // s² + 0.5s − 0.5 = (s + 1)(s − 0.5)
  EXPECT_EQ(routh_hurwitz({1, 0.5, -0.5}).sign_changes, 1);
}

TEST(RouthHurwitz, FirstColumnHasNoZerosAfterSpecialCases) {
  for (const Polynomial& p : {Polynomial{1, 0, -7, 6}, Polynomial{1, 3, 3, 3, 2},
                              Polynomial{1, 0, 0, 0, -1}, Polynomial{1, 2, 2, 4, 11, 10}}) {
    const RouthArray r = routh_hurwitz(p);
    for (double x : r.first_column) {
      EXPECT_NE(x, 0.0);
      EXPECT_TRUE(std::isfinite(x));
    }
  }
}

TEST(RouthHurwitz, RejectsBadPolynomials) {
  EXPECT_THROW(routh_hurwitz({}), std::invalid_argument);
  EXPECT_THROW(routh_hurwitz({0, 1, 2}), std::invalid_argument);
  EXPECT_THROW(routh_hurwitz({1, std::nan(""), 2}), std::invalid_argument);
  EXPECT_THROW(routh_hurwitz({1, INFINITY}), std::invalid_argument);
}

}  // namespace
}  // namespace lauv::model::analysis
