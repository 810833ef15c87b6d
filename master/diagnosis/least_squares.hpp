// Bounded least squares for the diagnosis's fits (docs/diagnosis.md): the flattened parameters of
// one or two causes, a scan of the first parameter, Levenberg-Marquardt, and the one-step
// sensitivity score that ranks the library. Shared by the FRF fit (diagnose.hpp) and the
// frequency-only fit of a modal table (frequency_fit.hpp); both pass their residual as a function
// of the flattened parameters.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "master/diagnosis/causes.hpp"

namespace mowersim::diagnosis {

// Residuals (already over their uncertainty) at the flattened parameters x.
using ResidualFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd& x)>;

// Flattened parameters of a set of causes.
struct Layout {
  std::vector<int> causes;
  std::vector<const CauseParameter*> params;
  std::vector<std::size_t> counts;  // parameters per cause
  std::vector<std::vector<double>> split(const Eigen::VectorXd& x) const;
  // The inverse of split: per-cause values (of these causes, in order) flattened.
  static Eigen::VectorXd flatten(const std::vector<std::vector<double>>& per_cause);
  Eigen::VectorXd baseline() const;
  Eigen::VectorXd clamp(Eigen::VectorXd x) const;  // into the bounds
};
Layout layout(const std::vector<Cause>& library, const std::vector<int>& causes);

// Bounded Levenberg-Marquardt in the parameters over their scales, forward-difference Jacobian.
// `chi2` gets the squared norm of the residual at the result.
Eigen::VectorXd levenberg_marquardt(const ResidualFunction& residual, const Layout& l,
                                    Eigen::VectorXd x, double& chi2, int max_iterations = 30);

// One cause from its baseline: a scan of the first parameter (of all parameters together when
// `together`) over multiples of its scale, then Levenberg-Marquardt from the best point.
Eigen::VectorXd scan_and_fit(const ResidualFunction& residual, const Layout& l, bool together,
                             double& chi2);

// The largest chi^2 decrease of one bounded Gauss-Newton step from the baseline (and of a third
// and three times that step) and of a coarse scan of the first parameter (-3, -1, 1, 3, 10 and
// 30 times its scale): how much the cause can explain. `r0`: the residual at the
// baseline. `jacobian` (if given) receives the forward-difference Jacobian over the scales.
double sensitivity_score(const ResidualFunction& residual, const Layout& l, const Eigen::VectorXd& r0,
                         Eigen::MatrixXd* jacobian = nullptr);

}  // namespace mowersim::diagnosis
