// Strong coupling: every subsystem's model-exchange equations and the joint constraints as one
// DAE, stabilized index 2 (Gear-Gupta-Leimkuhler, docs/coupling.md):
//   x' = f(x, G^T lambda + w_bushing) + Dp^T mu      (n differential equations)
//   0  = G Y'(x)                                      (m velocity constraints, lambda)
//   0  = G Y(x)                                       (m position constraints, mu)
// integrated by SUNDIALS IDA (variable-order BDF) with the KLU sparse direct solver on the
// Jacobian dF/dz + cj dF/dz' assembled from the subsystems' Jacobian blocks in their declared
// pattern. lambda and mu are algebraic (IDASetId) and out of the error test (index 2).
// State events (the subsystems' event indicators: a tire touching down or lifting off) are
// located by IDA's root finding; at each one the components are told (handle_event) and IDA is
// restarted from a consistent point, so no step straddles the change of equations.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "master/coupling/assembly.hpp"
#include "master/coupling/named_output.hpp"

namespace mowersim::coupling {

struct StrongCouplingOptions {
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-11;  // on the states (m, rad, m/s, rad/s)
  double max_step = 0.0;              // s; 0: no limit
  // s: the end time of the run, if known. IDA then takes its first step (at the start and after
  // each state event) by its own rule, h = 1e-3 of the distance to the end with h ||x'|| <= 1/2
  // in its error weights, instead of 1e-3 of the distance to the first advance_to: from rest
  // with 1 ms outputs that started at 1e-6 s and took ~20 doublings, each a Newton matrix.
  // 0: IDA's default.
  double horizon = 0.0;
  long max_steps = 1000000;           // internal steps per advance_to
  // Highest BDF order, 1 .. 5 (IDASetMaxOrd). Orders 3, 4 and 5 are stable only outside a
  // wedge around the imaginary axis (A(alpha) with alpha 86, 73 and 52 degrees): a lightly
  // damped mode above the band, damping ratio below cos(alpha), is unstable at large h w, and
  // IDA keeps cutting its step there. 5 suits transients; a long forced vibration runs faster
  // at 3 (docs/coupling.md, "Newton matrices, BDF order and the first step").
  int max_order = 5;
  // A new Newton matrix when cj = alpha / h has moved by more than this fraction since the last
  // (IDASetDeltaCjLSetup; IDA's own is 0.25). Each costs a KLU refactorization (~13 ms on the
  // MTR 122), while IDA scales the Newton correction by 2 / (1 + cj / cj_old) for a stale one:
  // 0.6 saved 40 % of a forced run for 3 % more residuals (docs/coupling.md).
  double newton_matrix_cj_change = 0.6;
  bool locate_events = true;          // root-find the subsystems' event indicators
  // true: IDA stops exactly at each advance_to time (IDASetStopTime). false: it steps past and
  // the states there are IDA's interpolant (its own accuracy); with outputs every 1 ms the
  // stops cut the steps of a slow system to 1 ms and force a Newton matrix at each.
  bool stop_at_outputs = false;
  // true: the Newton matrix's blocks (the subsystems' Jacobians, assembled) are kept while IDA
  // asks for a Newton matrix at a point within one unit of its error weights (WRMS norm of the
  // change of [x; lambda; mu]) of where they were evaluated, and refreshed at every state event;
  // only cj changes. IDA asks for a new matrix whenever cj moves by 25 %, which on a system at
  // rest (steps doubling) is every step. false: every request evaluates the Jacobians.
  bool reuse_jacobian = true;
};

// One located state event: indicator `indicator` of subsystem `component` crossed zero.
struct StateEvent {
  double time = 0.0;  // s, IDA's root location (within its root tolerance, ~1e-14 s relative)
  std::string component;
  int indicator = 0;
  bool rising = false;
  std::string description;  // the subsystem's words for the crossing
};

class StrongCoupling {
 public:
  // Keeps a reference to `assembly` (it must outlive this object).
  explicit StrongCoupling(Assembly& assembly, StrongCouplingOptions options = {});
  ~StrongCoupling();
  StrongCoupling(const StrongCoupling&) = delete;
  StrongCoupling& operator=(const StrongCoupling&) = delete;

  // Consistent initial values, computed directly: x0 projected onto G Y = 0 and G Y' = 0,
  // lambda0 from the acceleration-level condition Dv x0' = 0, mu0 = 0, x0' = f(x0, lambda0).
  // Throws std::runtime_error naming the SUNDIALS call that failed.
  void initialize(double t0, const Eigen::VectorXd& x0);
  // Integrates up to t (exactly, or past it and interpolated: stop_at_outputs), stopping and
  // restarting at every state event on the way. Throws std::runtime_error with IDA's message.
  void advance_to(double t);
  // The state events located so far, in time order.
  const std::vector<StateEvent>& events() const;

  double time() const;
  Eigen::VectorXd states() const;
  Eigen::VectorXd multipliers() const;
  long num_steps() const;
  long num_residual_evaluations() const;
  long num_jacobian_evaluations() const;  // Newton matrices IDA asked for
  // Of those, the ones built from kept blocks (reuse_jacobian) without evaluating the subsystems.
  long num_jacobian_reuses() const;

  // The probes' motion and velocity and the `outputs` at time(), states() and the
  // multipliers: sets the assembly's model-exchange point there (Assembly::set_inputs), then
  // reads each output (Subsystem::real_variable). Call after initialize or advance_to. Throws
  // what the subsystems throw for an unknown variable.
  OutputSample sample(const std::vector<NamedOutput>& outputs);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mowersim::coupling
