// A component model seen by the generic FMI layer: a variable table bound to the model's own
// members, and first-order equations  x' = f(x, u),  y = g(x, u)  with their analytic Jacobian.
// No FMI types here: the same class is used by unit tests, the FMU adapter and the master's
// monolithic reference models.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/core/variables.hpp"

namespace mowersim::core {

// Thrown by Model::setup for a parameter value that makes no physical sense. The message names
// the parameter and its value.
class InvalidParameter : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where the FMU found its resources folder (a local path, may be empty) and other facts of the
// instance that a model may need during setup.
struct ModelContext {
  std::string resource_dir;
};

class Model {
 public:
  virtual ~Model() = default;
  Model() = default;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  // Declares every variable. Called exactly once, right after construction. The number and names
  // of states, inputs and outputs must not depend on parameter values.
  virtual void declare(VariableTable& table) = 0;

  // Validates the parameters (throws InvalidParameter naming the first bad one) and precomputes
  // everything the equations need, including calculated parameters. Called when the importer
  // leaves initialization mode, and again after parameters change through an FMU state restore.
  virtual void setup(const ModelContext& context) = 0;

  // x' = f(t, x, u). Sizes as declared.
  virtual void derivatives(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                           Eigen::Ref<Eigen::VectorXd> dx) const = 0;

  // y = g(t, x, u).
  virtual void outputs(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                       Eigen::Ref<Eigen::VectorXd> y) const = 0;

  // Jacobian of [f; g] with respect to [x; u], size (nx + ny) x (nx + nu). It carries the full
  // structural pattern (entries that are zero for the current values but not in general are
  // stored as explicit zeros): the modelDescription's dependencies come from it.
  virtual Eigen::SparseMatrix<double> jacobian(double t, const Eigen::VectorXd& x,
                                               const Eigen::VectorXd& u) const = 0;

  // True if f and g are linear in x and u (the Jacobian never changes after setup).
  virtual bool linear() const { return false; }

  // Advances x over h with the inputs varying linearly, u(t0 + s) = u + du s (du = 0: held),
  // exactly (to rounding), if the model knows how (linear structures with proportional damping
  // do, through their modes). Returns false if it does not; the co-simulation layer then
  // integrates numerically.
  virtual bool advance_exact(double h, const Eigen::VectorXd& u, const Eigen::VectorXd& du,
                             Eigen::VectorXd& x) const {
    (void)h, (void)u, (void)du, (void)x;
    return false;
  }
  // The same from time t, for models whose equations depend on time (the Shaker's signal);
  // the co-simulation layers call this one. By default, advance_exact.
  virtual bool advance_exact_at(double t, double h, const Eigen::VectorXd& u, const Eigen::VectorXd& du,
                                Eigen::VectorXd& x) const {
    (void)t;
    return advance_exact(h, u, du, x);
  }

  // State events: functions whose sign change marks a change of the equations (a tire leaving
  // the ground). event_name(i, rising) says in words what a crossing means, for the log.
  virtual int num_event_indicators() const { return 0; }
  virtual void event_indicators(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                Eigen::Ref<Eigen::VectorXd> z) const {
    (void)t, (void)x, (void)u, (void)z;
  }
  virtual std::string event_name(int i, bool rising) const {
    return "event indicator " + std::to_string(i) + (rising ? " rising" : " falling");
  }
};

}  // namespace mowersim::core
