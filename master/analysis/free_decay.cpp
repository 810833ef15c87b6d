#include "master/analysis/free_decay.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace mowersim::analysis {

DecayEstimate identify_free_decay(const std::vector<double>& x, double h) {
  if (x.size() < 8) throw std::invalid_argument("free decay: need at least 8 samples");
  if (!(h > 0.0)) throw std::invalid_argument("free decay: sampling interval must be positive");
  const int n = static_cast<int>(x.size()) - 2;
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (int k = 0; k < n; ++k) {
    a(k, 0) = x[k + 1];
    a(k, 1) = x[k];
    a(k, 2) = 1.0;
    b[k] = x[k + 2];
  }
  const Eigen::Vector3d p = a.colPivHouseholderQr().solve(b);
  const double a1 = p[0], a0 = p[1], c = p[2];
  const double disc = a1 * a1 + 4.0 * a0;
  if (disc >= 0.0) throw std::invalid_argument("free decay: the signal does not oscillate");
  const std::complex<double> z(a1 / 2.0, std::sqrt(-disc) / 2.0);
  const std::complex<double> lambda = std::log(z) / h;
  DecayEstimate e;
  e.natural_frequency_hz = std::abs(lambda) / (2.0 * M_PI);
  e.damping_ratio = -lambda.real() / std::abs(lambda);
  e.offset = c / (1.0 - a1 - a0);
  return e;
}

}  // namespace mowersim::analysis
