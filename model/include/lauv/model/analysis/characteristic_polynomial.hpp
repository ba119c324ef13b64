// Polynomials of linear systems: the characteristic polynomial of a matrix and
// the roots of a polynomial. Used by the vertical-plane analysis (paper §III,
// shared/spec/lauv-model.md §4) to state a closed loop the way the paper does,
// as a polynomial that the Routh–Hurwitz test (routh_hurwitz.hpp) reads.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace lauv::model::analysis {

/// Coefficients, highest power first: {a0, a1, ..., an} is a0 sⁿ + a1 sⁿ⁻¹ + ... + an.
using Polynomial = std::vector<double>;

/// det(sI − A) as monic coefficients {1, c1, ..., cn}, by the Faddeev–LeVerrier
/// recursion (M_k = A M_{k−1} + c_{k−1} I, c_k = −tr(A M_k)/k), which needs no
/// eigenvalues, so its result can be checked against them. A must be square and
/// finite (std::invalid_argument otherwise). Accurate for the small (≤ 6) systems here.
Polynomial characteristic_polynomial(const Eigen::MatrixXd& a);

/// Roots of p (leading coefficient non-zero, all finite; std::invalid_argument
/// otherwise) as the eigenvalues of its companion matrix, sorted by real part
/// then imaginary part.
std::vector<std::complex<double>> polynomial_roots(const Polynomial& p);

/// p(s) evaluated at a complex s (Horner).
std::complex<double> evaluate(const Polynomial& p, std::complex<double> s);

}  // namespace lauv::model::analysis
