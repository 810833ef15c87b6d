#include "master/coupling/statics.hpp"

#include <Eigen/Dense>
#include <sstream>
#include <stdexcept>

namespace mowersim::coupling {

StaticEquilibrium solve_static_equilibrium(Assembly& assembly, const Eigen::VectorXd& x_guess,
                                           double t, StaticOptions options) {
  const int n = assembly.num_states(), m = assembly.num_multipliers();
  StaticEquilibrium r;
  r.x = x_guess;
  r.lambda = Eigen::VectorXd::Zero(m);
  double last_step = 0.0;
  for (int it = 0; it < options.max_iterations; ++it) {
    Eigen::VectorXd res(n + m);
    res.head(n) = assembly.derivatives(t, r.x, r.lambda);
    if (m > 0) res.tail(m) = assembly.g() * assembly.port_motions();
    const AssemblyBlocks b = assembly.blocks();
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n + m, n + m);
    j.topLeftCorner(n, n) = Eigen::MatrixXd(b.a);
    if (m > 0) {
      j.topRightCorner(n, m) = Eigen::MatrixXd(b.w);
      j.bottomLeftCorner(m, n) = Eigen::MatrixXd(b.dp);
    }
    const Eigen::VectorXd step = j.completeOrthogonalDecomposition().solve(-res);
    r.x += step.head(n);
    r.lambda += step.tail(m);
    r.iterations = it + 1;
    last_step = step.head(n).cwiseAbs().maxCoeff();
    if (last_step <= options.step_tolerance * std::max(1e-3, r.x.cwiseAbs().maxCoeff())) {
      Eigen::VectorXd fin(n + m);
      fin.head(n) = assembly.derivatives(t, r.x, r.lambda);
      if (m > 0) fin.tail(m) = assembly.g() * assembly.port_motions();
      r.residual = fin.cwiseAbs().maxCoeff();
      return r;
    }
  }
  std::ostringstream s;
  s << "static equilibrium: Newton did not converge in " << options.max_iterations
    << " iterations (last state step " << last_step << ")";
  throw std::runtime_error(s.str());
}

}  // namespace mowersim::coupling
