#include "master/coupling/equilibration.hpp"

#include <algorithm>
#include <cmath>

namespace mowersim::coupling {

Scaled equilibrate(const SparseMatrix& m, int passes) {
  Scaled s{m, Eigen::VectorXd::Ones(m.rows()), Eigen::VectorXd::Ones(m.cols())};
  s.m.makeCompressed();
  double* v = s.m.valuePtr();
  const int* inner = s.m.innerIndexPtr();
  const int* outer = s.m.outerIndexPtr();
  Eigen::VectorXd rmax(m.rows()), cmax(m.cols());
  for (int pass = 0; pass < passes; ++pass) {
    rmax.setZero();
    cmax.setZero();
    for (Eigen::Index c = 0; c < s.m.outerSize(); ++c) {
      for (int k = outer[c]; k < outer[c + 1]; ++k) {
        const double a = std::abs(v[k]);
        rmax[inner[k]] = std::max(rmax[inner[k]], a);
        cmax[c] = std::max(cmax[c], a);
      }
    }
    for (Eigen::Index i = 0; i < rmax.size(); ++i)
      rmax[i] = rmax[i] > 0 ? 1.0 / std::sqrt(rmax[i]) : 1.0;
    for (Eigen::Index i = 0; i < cmax.size(); ++i)
      cmax[i] = cmax[i] > 0 ? 1.0 / std::sqrt(cmax[i]) : 1.0;
    // In place on the values: scaled = diag(r) m diag(c).
    for (Eigen::Index c = 0; c < s.m.outerSize(); ++c)
      for (int k = outer[c]; k < outer[c + 1]; ++k) v[k] *= rmax[inner[k]] * cmax[c];
    s.dr = s.dr.cwiseProduct(rmax);
    s.dc = s.dc.cwiseProduct(cmax);
  }
  return s;
}

}  // namespace mowersim::coupling
