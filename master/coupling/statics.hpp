// Static equilibrium of an assembly (gravity preload): x' = 0 and the joints closed,
//   f(x, G^T lambda) = 0,   G Y(x) = 0,
// solved by Newton iterations on [x; lambda] with the Jacobian [A W; Dp 0]. Velocities come out
// zero from the rows q' = v. Directions without stiffness (a free rigid-body translation) make
// the Jacobian singular; the minimum-norm Newton step (complete orthogonal decomposition)
// leaves them where they are. Piecewise linear components (the tire's contact) converge once
// their active pieces settle.
#pragma once

#include "master/coupling/assembly.hpp"

namespace mowersim::coupling {

struct StaticOptions {
  int max_iterations = 30;
  double step_tolerance = 1e-11;  // stop when |dx|_inf <= this * max(1e-3 m, |x|_inf)
};

struct StaticEquilibrium {
  Eigen::VectorXd x, lambda;
  int iterations = 0;
  double residual = 0.0;  // |[f; G Y]|_inf at the solution
};

// Throws std::runtime_error if Newton does not converge in max_iterations (with the last step
// and residual in the message).
StaticEquilibrium solve_static_equilibrium(Assembly& assembly, const Eigen::VectorXd& x_guess,
                                           double t = 0.0, StaticOptions options = {});

}  // namespace mowersim::coupling
