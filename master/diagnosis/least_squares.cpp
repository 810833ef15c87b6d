#include "master/diagnosis/least_squares.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace mowersim::diagnosis {

std::vector<std::vector<double>> Layout::split(const Eigen::VectorXd& x) const {
  std::vector<std::vector<double>> p;
  int at = 0;
  for (std::size_t c = 0; c < causes.size(); ++c) {
    p.emplace_back();
    for (std::size_t j = 0; j < counts[c]; ++j) p.back().push_back(x[at++]);
  }
  return p;
}

Eigen::VectorXd Layout::flatten(const std::vector<std::vector<double>>& per_cause) {
  std::vector<double> all;
  for (const auto& p : per_cause) all.insert(all.end(), p.begin(), p.end());
  return Eigen::Map<const Eigen::VectorXd>(all.data(), static_cast<Eigen::Index>(all.size()));
}

Eigen::VectorXd Layout::baseline() const {
  Eigen::VectorXd x(params.size());
  for (int j = 0; j < x.size(); ++j) x[j] = params[j]->baseline;
  return x;
}

Eigen::VectorXd Layout::clamp(Eigen::VectorXd x) const {
  for (int j = 0; j < x.size(); ++j) x[j] = std::clamp(x[j], params[j]->lower, params[j]->upper);
  return x;
}

Layout layout(const std::vector<Cause>& library, const std::vector<int>& causes) {
  Layout l;
  l.causes = causes;
  for (int c : causes) {
    l.counts.push_back(library[c].parameters.size());
    for (const auto& p : library[c].parameters) l.params.push_back(&p);
  }
  return l;
}

Eigen::VectorXd levenberg_marquardt(const ResidualFunction& residual, const Layout& l, Eigen::VectorXd x,
                                    double& chi2, int max_iterations) {
  const int np = static_cast<int>(x.size());
  Eigen::VectorXd scale(np);
  for (int j = 0; j < np; ++j) scale[j] = l.params[j]->scale;
  x = l.clamp(x);
  Eigen::VectorXd r = residual(x);
  chi2 = r.squaredNorm();
  double mu = 1e-3;
  for (int it = 0; it < max_iterations; ++it) {
    Eigen::MatrixXd jac(r.size(), np);
    for (int j = 0; j < np; ++j) {
      Eigen::VectorXd xs = x;
      double h = 1e-3 * std::max(scale[j], 1e-3 * std::abs(x[j]));
      if (xs[j] + h > l.params[j]->upper) h = -h;
      xs[j] += h;
      jac.col(j) = (residual(xs) - r) / h * scale[j];
    }
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::VectorXd g = jac.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::MatrixXd a = jtj;
      for (int j = 0; j < np; ++j) a(j, j) += mu * std::max(jtj(j, j), 1e-12);
      const Eigen::VectorXd step = -a.ldlt().solve(g);
      const Eigen::VectorXd xn = l.clamp(x + scale.cwiseProduct(step));
      const Eigen::VectorXd rn = residual(xn);
      const double cn = rn.squaredNorm();
      if (std::isfinite(cn) && cn < chi2) {
        const double gain = (chi2 - cn) / chi2;
        x = xn, r = rn, chi2 = cn, mu = std::max(mu / 4, 1e-9), improved = true;
        if (gain < 1e-8) return x;
      } else {
        mu *= 8;
      }
    }
    if (!improved) break;
  }
  return x;
}

Eigen::VectorXd scan_and_fit(const ResidualFunction& residual, const Layout& l, bool together, double& chi2) {
  const Eigen::VectorXd x0 = l.baseline();
  Eigen::VectorXd best = x0;
  double best_chi2 = residual(x0).squaredNorm();
  static const double kSteps[] = {-30, -10, -5, -3, -2, -1, -0.5, 0.5, 1, 2, 3, 5, 10, 30, 100, 300, 1000, 3000};
  for (double s : kSteps) {
    Eigen::VectorXd x = x0;
    const double v = l.params[0]->baseline + s * l.params[0]->scale;
    if (v < l.params[0]->lower || v > l.params[0]->upper) continue;
    if (together) x.setConstant(v);
    else x[0] = v;
    const double c = residual(x).squaredNorm();
    if (std::isfinite(c) && c < best_chi2) best = x, best_chi2 = c;
  }
  chi2 = best_chi2;
  return levenberg_marquardt(residual, l, best, chi2);
}

double sensitivity_score(const ResidualFunction& residual, const Layout& l, const Eigen::VectorXd& r0,
                         Eigen::MatrixXd* jacobian) {
  const int np = static_cast<int>(l.params.size());
  const Eigen::VectorXd x0 = l.baseline();
  Eigen::VectorXd scale(np);
  for (int j = 0; j < np; ++j) scale[j] = l.params[j]->scale;
  Eigen::MatrixXd jac(r0.size(), np);
  for (int j = 0; j < np; ++j) {
    Eigen::VectorXd xs = x0;
    double h = 1e-2 * scale[j];
    if (xs[j] + h > l.params[j]->upper) h = -h;
    xs[j] += h;
    jac.col(j) = (residual(xs) - r0) / h * scale[j];
  }
  const Eigen::MatrixXd jtj = jac.transpose() * jac + 1e-12 * Eigen::MatrixXd::Identity(np, np);
  const Eigen::VectorXd step = -jtj.ldlt().solve(jac.transpose() * r0);
  const double chi2_0 = r0.squaredNorm();
  double best = chi2_0;
  for (double f : {1.0 / 3.0, 1.0, 3.0}) {
    const double c = residual(l.clamp(x0 + f * scale.cwiseProduct(step))).squaredNorm();
    if (std::isfinite(c)) best = std::min(best, c);
  }
  // A coarse scan of the first parameter too: where a change moves a sharp peak by more than
  // its width, the first-order step can point nowhere useful (it did, for a pivot's stiffness
  // against FRFs: the cause was not ranked in the 30 best).
  for (double f : {-3.0, -1.0, 1.0, 3.0, 10.0, 30.0}) {
    Eigen::VectorXd x = x0;
    x[0] += f * scale[0];
    if (x[0] < l.params[0]->lower || x[0] > l.params[0]->upper) continue;
    const double c = residual(x).squaredNorm();
    if (std::isfinite(c)) best = std::min(best, c);
  }
  if (jacobian) *jacobian = std::move(jac);
  return chi2_0 - best;
}

}  // namespace mowersim::diagnosis
