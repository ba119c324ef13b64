// Poles of a linear system ẋ = A x: the eigenvalues of A, in a fixed order so
// that reports and tests are reproducible. Fixed-size overloads for the
// vertical-plane models (3 and 4 states), a dynamic one for closed loops.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace lauv::model::analysis {

using Poles = std::vector<std::complex<double>>;

/// Sorts by real part, then by imaginary part (so a conjugate pair lists −j first).
void sort_poles(Poles& poles);

/// Eigenvalues of A (Eigen::EigenSolver), sorted with sort_poles.
Poles poles_of(const Eigen::Matrix3d& a);
Poles poles_of(const Eigen::Matrix4d& a);
Poles poles_of(const Eigen::MatrixXd& a);

/// Largest real part (−∞ for no poles): < 0 means asymptotically stable.
double max_real_part(const Poles& poles);

}  // namespace lauv::model::analysis
