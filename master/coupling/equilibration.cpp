#include "master/coupling/equilibration.hpp"

#include <algorithm>
#include <cmath>

namespace mowersim::coupling {

Scaled equilibrate(const SparseMatrix& m, int passes) {
  Scaled s{m, Eigen::VectorXd::Ones(m.rows()), Eigen::VectorXd::Ones(m.cols())};
  for (int pass = 0; pass < passes; ++pass) {
    Eigen::VectorXd rmax = Eigen::VectorXd::Zero(m.rows()), cmax = Eigen::VectorXd::Zero(m.cols());
    for (int c = 0; c < s.m.outerSize(); ++c) {
      for (SparseMatrix::InnerIterator it(s.m, c); it; ++it) {
        const double v = std::abs(it.value());
        rmax[it.row()] = std::max(rmax[it.row()], v);
        cmax[c] = std::max(cmax[c], v);
      }
    }
    Eigen::VectorXd r = Eigen::VectorXd::Ones(m.rows()), k = Eigen::VectorXd::Ones(m.cols());
    for (int i = 0; i < r.size(); ++i)
      if (rmax[i] > 0) r[i] = 1.0 / std::sqrt(rmax[i]);
    for (int i = 0; i < k.size(); ++i)
      if (cmax[i] > 0) k[i] = 1.0 / std::sqrt(cmax[i]);
    s.m = r.asDiagonal() * s.m * k.asDiagonal();
    s.dr = s.dr.cwiseProduct(r);
    s.dc = s.dc.cwiseProduct(k);
  }
  s.m.makeCompressed();
  return s;
}

}  // namespace mowersim::coupling
