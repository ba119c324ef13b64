// The Routh–Hurwitz stability test of a polynomial, as the paper applies it to
// its pitch loop (eq. 7). The array is built row by row; the number of sign
// changes in its first column is the number of roots with positive real part.
//
// The two classical special cases are handled:
//  - a zero first element in a row that is not all zero: it is replaced by a
//    small ε > 0 (ε = 1e-10 × the largest magnitude in the array so far) and the
//    construction goes on (the ε method);
//  - a row of zeros: the polynomial has roots symmetric about the origin, which
//    are the roots of the auxiliary polynomial built from the row above; the
//    zero row is replaced by the coefficients of that polynomial's derivative.
// An entry counts as zero when it is within the rounding error of the
// subtraction that produced it (64 ulp of its operands), so polynomials with
// exact integer coefficients hit the special cases exactly.
#pragma once

#include <string_view>
#include <vector>

#include "lauv/model/analysis/characteristic_polynomial.hpp"

namespace lauv::model::analysis {

enum class RouthVerdict {
  kStable,    // all first-column entries of one sign, no special case: every root has Re < 0
  kUnstable,  // sign changes: that many roots have Re > 0
  kMarginal,  // no sign change but a special case: roots on the imaginary axis, none with Re > 0
};

std::string_view to_string(RouthVerdict verdict);  // "stable", "unstable", "marginal"

struct RouthArray {
  Polynomial polynomial;                  // as given, highest power first
  std::vector<std::vector<double>> rows;  // rows[k] belongs to s^(n−k), after substitutions
  std::vector<double> first_column;       // rows[k][0]
  int sign_changes = 0;                   // = number of roots with Re > 0
  std::vector<int> epsilon_rows;          // rows whose zero first element became ε
  std::vector<int> auxiliary_rows;        // rows of zeros replaced by the auxiliary derivative
  RouthVerdict verdict = RouthVerdict::kUnstable;
};

/// Builds the array of p (degree ≥ 0, leading coefficient non-zero, all
/// coefficients finite; std::invalid_argument otherwise). A constant has no
/// roots and is stable.
RouthArray routh_hurwitz(const Polynomial& p);

}  // namespace lauv::model::analysis
