#include "lauv/model/analysis/poles.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <stdexcept>

namespace lauv::model::analysis {

void sort_poles(Poles& poles) {
  std::sort(poles.begin(), poles.end(),
            [](const std::complex<double>& x, const std::complex<double>& y) {
              if (x.real() != y.real()) {
                return x.real() < y.real();
              }
              return x.imag() < y.imag();
            });
}

namespace {
template <typename MatrixType>
Poles eigenvalues_sorted(const MatrixType& a) {
  if (!a.allFinite()) {
    throw std::invalid_argument("poles_of: matrix has non-finite entries");
  }
  Eigen::EigenSolver<MatrixType> solver(a, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("poles_of: eigenvalue iteration did not converge");
  }
  Poles poles(solver.eigenvalues().begin(), solver.eigenvalues().end());
  sort_poles(poles);
  return poles;
}
}  // namespace

Poles poles_of(const Eigen::Matrix3d& a) {
  return eigenvalues_sorted(a);
}
Poles poles_of(const Eigen::Matrix4d& a) {
  return eigenvalues_sorted(a);
}
Poles poles_of(const Eigen::MatrixXd& a) {
  if (a.rows() != a.cols()) {
    throw std::invalid_argument("poles_of: matrix is not square");
  }
  if (a.rows() == 0) {
    return {};
  }
  return eigenvalues_sorted(a);
}

double max_real_part(const Poles& poles) {
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& p : poles) {
    m = std::max(m, p.real());
  }
  return m;
}

}  // namespace lauv::model::analysis
