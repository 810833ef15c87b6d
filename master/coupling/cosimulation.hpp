// Co-simulation with implicit interface coupling (docs/coupling.md, ../shared/COUPLING.md):
// every subsystem advanced by cs_do_step over a fixed macro step h with its port wrenches held
// constant; per step
//   1. predict lambda (held from the last step), save every subsystem's state;
//   2. step every subsystem with w = G^T lambda (+ bushings from the start-of-step motion);
//   3. residual r = G Y(t+h) / h  (m/s; position level: bounded for rigid and flexible ports,
//      docs/coupling.md explains why not the combination with G Y');
//   4. lambda -= J^-1 r with J = dr/dlambda, found once by finite differences over one step with
//      rollback (exact for linear components at a fixed step) and factored once;
//   5. restore, re-step; repeat 4-5 while |r| > tolerance (at most max_iterations).
// Time is an integer tick count: t = t0 + tick h, so communication points never drift. With
// max_step_multiple > 1 the macro step is h 2^k, k chosen per step from the reactions'
// prediction error (docs/coupling.md, "Macro-step control"), and ticks advance by 2^k.
#pragma once

#include <Eigen/LU>
#include <cstdint>
#include <map>

#include "master/coupling/assembly.hpp"
#include "master/coupling/named_output.hpp"

namespace mowersim::coupling {

// How the reactions vary over a macro step and which constraints close it (docs/coupling.md).
enum class InterfaceScheme {
  // lambda(t + s) = lambda_a + (lambda_b - lambda_a) s / h (fmi2SetRealInputDerivatives), 2m
  // unknowns; residual [G Y(t+h) / h; G Y'(t+h)]: position and velocity constraints both hold
  // at every communication point.
  ramp,
  // lambda held over the step, m unknowns; residual G Y(t+h) / h (position level only).
  held,
};

struct CoSimulationOptions {
  double step = 1e-3;          // macro step h, s
  InterfaceScheme scheme = InterfaceScheme::ramp;
  int max_iterations = 4;      // corrections per step
  double tolerance = 1e-10;    // on |r|_inf, m/s
  double perturbation = 1.0;   // finite-difference step on lambda, N (or N m)
  // Macro-step control (ramp scheme; docs/coupling.md, "Macro-step control"). 1: every step is
  // `step`. 2^k: the step may grow to 2^k `step`, doubling after kCalmSteps steps in a row whose
  // reactions came out within a tenth of the tolerance of their prediction (the last ramp
  // continued), and halving, the step redone, when one misses it by more than the tolerance:
  // |lambda - lambda_predicted| <= reaction_atol + reaction_rtol |lambda| per multiplier. The
  // prediction's error is the curvature of lambda(t) over the step, h^2 lambda'', eight times
  // the largest distance of the reactions from their ramp.
  int max_step_multiple = 1;
  double reaction_rtol = 1e-4;
  double reaction_atol = 1e-3;  // N (or N m)
};

class CoSimulation {
 public:
  // Keeps a reference to `assembly` (it must outlive this object).
  explicit CoSimulation(Assembly& assembly, CoSimulationOptions options = {});

  // Starts every subsystem's co-simulation view at t0 from x0 (projected onto the constraints)
  // with multipliers lambda0 (empty: consistent_multipliers at x0).
  void initialize(double t0, const Eigen::VectorXd& x0, const Eigen::VectorXd& lambda0 = {});
  // One macro step. Throws std::runtime_error if the interface Jacobian is singular, or what a
  // subsystem throws.
  void step();
  // Steps until time() reaches t (rounded to the nearest tick; with a variable macro step it may
  // pass t: probes_at gives the probes there).
  void advance_to(double t);

  double time() const { return t0_ + static_cast<double>(tick_) * options_.step; }
  std::int64_t tick() const { return tick_; }  // in units of options.step
  double macro_step() const {  // the current macro step, s
    return options_.step * static_cast<double>(std::int64_t{1} << level_);
  }
  Eigen::VectorXd states();
  // The reactions at the end of the last step (lambda_b; held: the held value).
  const Eigen::VectorXd& multipliers() const { return lambda_; }
  double constraint_violation() const { return violation_; }  // |G Y|_inf after the last step, m
  double residual() const { return residual_; }               // |r|_inf after the last step, m/s
  int last_iterations() const { return last_iterations_; }
  long num_subsystem_steps() const { return subsystem_steps_; }

  // The probes' motion and velocity (from the port outputs of the last step) and the
  // `outputs` read from each subsystem's co-simulation view (Subsystem::cs_real_variable), at
  // time(). Call after initialize or step. Throws what the subsystems throw.
  OutputSample sample(const std::vector<NamedOutput>& outputs);
  // The probes' motion and velocity at t within the last macro step (its start <= t <= time()),
  // by cubic Hermite interpolation of the port motions and velocities at its two ends. Throws
  // std::runtime_error for a t outside it.
  OutputSample probes_at(double t) const;

 private:
  // Unknowns p = [lambda_a; lambda_b] (ramp) or lambda (held).
  int unknowns_per_multiplier() const;
  Eigen::VectorXd unknowns() const;
  void set_unknowns(const Eigen::VectorXd& p);
  void apply(const Eigen::VectorXd& p, const std::vector<int>& which);
  void step_all(const std::vector<int>& which);
  void gather(const std::vector<int>& which);
  Eigen::VectorXd interface_residual() const;
  void build_interface_jacobian(const Eigen::VectorXd& r0);
  // One attempt at a macro step of the current length; the reactions' prediction error in
  // tolerance units (0 when the step is not controlled).
  double attempt_step();

  Assembly& assembly_;
  CoSimulationOptions options_;
  double t0_ = 0.0;
  std::int64_t tick_ = 0;
  Eigen::VectorXd lambda_a_, lambda_, y_, yv_, y_start_, yv_start_;
  std::vector<int> all_;
  std::vector<std::vector<int>> touched_;  // subsystems each multiplier acts on
  // The interface Jacobian of each macro-step length 2^level step, factored once.
  std::map<int, Eigen::PartialPivLU<Eigen::MatrixXd>> jacobian_lu_;
  int level_ = 0, max_level_ = 0, calm_ = 0;
  double last_step_ = 0.0;  // length of the last accepted step, s (0: none yet)
  double t_start_ = 0.0;    // start of the last accepted step
  Eigen::VectorXd y_before_, yv_before_;  // port motions and velocities there
  // With the control: the step's predicted unknowns, and its start's reactions (for a redo).
  Eigen::VectorXd predicted_, lambda_a_start_, lambda_start_;
  double violation_ = 0.0, residual_ = 0.0;
  int last_iterations_ = 0;
  long subsystem_steps_ = 0;
};

}  // namespace mowersim::coupling
