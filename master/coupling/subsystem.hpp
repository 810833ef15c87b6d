// A Subsystem is one component as the coupling algorithms see it (libcosim's "slave" layer):
// states, mechanical ports, the model-exchange equations with their Jacobian blocks, and a
// co-simulation stepper with state rollback. FmuSubsystem implements it on an FMI 2.0 FMU,
// ModelSubsystem directly on a core::Model (tests' mocks and the monolithic reference), so every
// algorithm runs without FMUs.
//
// Port convention (docs/coupling.md): port motion = [u (m); theta (rad)], port velocity =
// [u' (m/s); omega (rad/s)], port wrench = [f (N); m (N m)], vehicle axes.
//
// Call order. Model exchange: set_time, set_states, set_port_wrench (any port), then
// derivatives / port_motion / port_velocity / jacobian at that point. Co-simulation:
// cs_initialize once, then per step cs_set_port_wrench (and optionally cs_set_port_wrench_rate),
// cs_do_step, cs_port_motion; cs_save_state
// and cs_restore_state roll the co-simulation instance back (one saved slot). The two views are
// independent (FmuSubsystem uses two FMU instances). All failures throw std::runtime_error (or
// import::FmiError) naming the subsystem; after a throw the subsystem may be unusable.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

namespace mowersim::coupling {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using BoolMatrix = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>;

struct PortInfo {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // reference position p.x0 p.y0 p.z0, m
};

// Jacobian blocks of x' = f(x, w), y = g(x, w) at the current point, with w the stacked port
// wrenches (6 per port, port order) and y the stacked port outputs (12 per port: motion(6) then
// velocity(6)). Sparse, with an entry at every position of the declared pattern (LocalPattern)
// and none elsewhere: a structure's blocks are mostly zeros (a 48-element lumped longeron's
// d x'/d x is 588 x 588 with 3 % set), and dense blocks zeroed and filled at every Newton step
// were a fifth of `modes` on the MTR 122 (docs/benchmarks.md).
struct LocalJacobian {
  Eigen::SparseMatrix<double> dfdx;  // n x n
  Eigen::SparseMatrix<double> dfdw;  // n x 6P
  Eigen::SparseMatrix<double> dydx;  // 12P x n
  Eigen::SparseMatrix<double> dydw;  // 12P x 6P
};

// Structural pattern of the same blocks (true where an entry may be non-zero for some state):
// from the FMU's ModelStructure or the model's sparse Jacobian. Fixed for the subsystem's life.
struct LocalPattern {
  BoolMatrix dfdx, dfdw, dydx, dydw;
};

// The entries of `values` (1.0 without it) at the positions set in `pattern`, zeros included:
// a block of LocalJacobian from a dense one, or a pattern as a sparse matrix.
Eigen::SparseMatrix<double> on_pattern(const BoolMatrix& pattern, const Eigen::MatrixXd* values = nullptr);

class Subsystem {
 public:
  virtual ~Subsystem() = default;
  Subsystem() = default;
  Subsystem(const Subsystem&) = delete;
  Subsystem& operator=(const Subsystem&) = delete;

  virtual const std::string& name() const = 0;
  virtual int num_states() const = 0;
  virtual const std::vector<std::string>& state_names() const = 0;
  virtual const std::vector<PortInfo>& ports() const = 0;
  // Index of the port called `port`; throws std::runtime_error naming subsystem and port.
  int port_index(const std::string& port) const;
  // The states the component starts from (its start values after initialization).
  virtual Eigen::VectorXd start_states() const = 0;

  // --- model exchange ---
  virtual void set_time(double t) = 0;
  virtual void set_states(const Eigen::VectorXd& x) = 0;
  virtual Eigen::VectorXd states() const = 0;
  virtual void set_port_wrench(int port, const Vector6d& w) = 0;
  virtual Eigen::VectorXd derivatives() = 0;
  virtual Vector6d port_motion(int port) = 0;
  virtual Vector6d port_velocity(int port) = 0;
  virtual LocalJacobian jacobian() = 0;
  virtual const LocalPattern& pattern() const = 0;
  // State events: indicators whose sign change marks a change of the equations (a tire touching
  // down or lifting off), at the point last set. handle_event() tells the component that the
  // integrator stopped at a crossing (FMI: event mode, new discrete states, continuous-time mode).
  virtual int num_event_indicators() const = 0;
  virtual Eigen::VectorXd event_indicators() = 0;
  virtual void handle_event() = 0;
  // What a crossing of indicator i means, in words, for logs and event lists.
  virtual std::string event_description(int i, bool rising) const;

  // --- co-simulation ---
  // Starts the stepper at time t0 (s) from states x0.
  virtual void cs_initialize(double t0, const Eigen::VectorXd& x0) = 0;
  virtual void cs_set_port_wrench(int port, const Vector6d& w) = 0;
  // Rate dw/dt (N/s, N m/s) of the port wrench over the next cs_do_step only: the wrench varies
  // as w + rate (t - t_step) and is w + rate h after the step (fmi2SetRealInputDerivatives,
  // order 1). Without a call the wrench is held.
  virtual void cs_set_port_wrench_rate(int port, const Vector6d& rate) = 0;
  // Whether cs_set_port_wrench_rate is honoured (an FMU's canInterpolateInputs).
  virtual bool cs_interpolates_inputs() const = 0;
  // Advances from t (must be the stepper's time) over h > 0 with the wrenches held constant.
  virtual void cs_do_step(double t, double h) = 0;
  virtual Vector6d cs_port_motion(int port) = 0;
  virtual Vector6d cs_port_velocity(int port) = 0;
  virtual Eigen::VectorXd cs_states() = 0;
  virtual void cs_save_state() = 0;
  virtual void cs_restore_state() = 0;

  // --- named outputs (a component's Real variables that are not port quantities: a force
  // cell's reading, a drive signal) ---
  // Value of the Real variable `variable` in the model-exchange view at the point last set
  // (real_variable) or in the co-simulation view after the last cs_do_step
  // (cs_real_variable). The defaults throw std::runtime_error naming the subsystem and the
  // variable (a subsystem without a variable table, such as a test mock).
  virtual double real_variable(const std::string& variable);
  virtual double cs_real_variable(const std::string& variable);
};

}  // namespace mowersim::coupling
