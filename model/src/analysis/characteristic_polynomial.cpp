#include "lauv/model/analysis/characteristic_polynomial.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "lauv/model/analysis/poles.hpp"

namespace lauv::model::analysis {

Polynomial characteristic_polynomial(const Eigen::MatrixXd& a) {
  if (a.rows() != a.cols()) {
    throw std::invalid_argument("characteristic_polynomial: matrix is not square");
  }
  if (!a.allFinite()) {
    throw std::invalid_argument("characteristic_polynomial: matrix has non-finite entries");
  }
  const Eigen::Index n = a.rows();
  Polynomial c(static_cast<std::size_t>(n) + 1, 0.0);
  c[0] = 1.0;
  // Faddeev–LeVerrier: M_1 = I, c_k = −tr(A M_k)/k, M_{k+1} = A M_k + c_k I.
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index k = 1; k <= n; ++k) {
    const Eigen::MatrixXd am = a * m;
    c[static_cast<std::size_t>(k)] = -am.trace() / static_cast<double>(k);
    m = am;
    m.diagonal().array() += c[static_cast<std::size_t>(k)];
  }
  return c;
}

namespace {
void check_polynomial(const Polynomial& p, const char* who) {
  if (p.empty()) {
    throw std::invalid_argument(std::string(who) + ": empty polynomial");
  }
  for (double x : p) {
    if (!std::isfinite(x)) {
      throw std::invalid_argument(std::string(who) + ": non-finite coefficient");
    }
  }
  if (p.front() == 0.0) {
    throw std::invalid_argument(std::string(who) + ": leading coefficient is zero");
  }
}
}  // namespace

std::vector<std::complex<double>> polynomial_roots(const Polynomial& p) {
  check_polynomial(p, "polynomial_roots");
  const Eigen::Index n = static_cast<Eigen::Index>(p.size()) - 1;
  if (n == 0) {
    return {};
  }
  // Companion matrix: first row −a_k/a0, ones on the subdiagonal.
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    companion(0, k) = -p[static_cast<std::size_t>(k) + 1] / p[0];
  }
  for (Eigen::Index k = 1; k < n; ++k) {
    companion(k, k - 1) = 1.0;
  }
  return poles_of(companion);
}

std::complex<double> evaluate(const Polynomial& p, std::complex<double> s) {
  std::complex<double> y = 0.0;
  for (double c : p) {
    y = y * s + c;
  }
  return y;
}

}  // namespace lauv::model::analysis
