// Assembly: subsystems joined by joints (small-motion constraint rows g = G Y = 0 over the
// stacked port motions Y, ../shared/COUPLING.md and docs/coupling.md), compliant bushings and
// probes. It owns the subsystems and evaluates the coupled equations
//   x' = f(x, w),   w = G^T lambda + w_bushing(Y, Y') + w_external,   0 = G Y(x)
// and their global Jacobian blocks. Redundant joint rows (rows whose constraint Jacobian
// G dY/dx is a combination of earlier rows, e.g. a tire that already holds y and rz against the
// ground) are removed when the assembly is made: `rows()` are the independent ones.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

#include "master/coupling/subsystem.hpp"
#include "master/system/system_spec.hpp"

namespace mowersim::coupling {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Global Jacobian blocks at one point (n states, m independent rows, P ports).
struct AssemblyBlocks {
  SparseMatrix a;   // n x n   d f/d x, bushings included
  SparseMatrix bw;  // n x 6P  d f/d w
  SparseMatrix cp;  // 6P x n  d Y/d x  (port motions)
  SparseMatrix cv;  // 6P x n  d Y'/d x (port velocities)
  SparseMatrix w;   // n x m   bw G^T: how the multipliers enter x'
  SparseMatrix dp;  // m x n   G cp: position constraint Jacobian
  SparseMatrix dv;  // m x n   G cv: velocity constraint Jacobian
};

class Assembly {
 public:
  // Throws std::runtime_error naming the joint or probe for an unknown component or port, a
  // zero-length rod or revolute axis, a bushing to the ground without stiffness, or a component
  // whose port motions depend directly on port wrenches (not supported).
  Assembly(std::vector<std::unique_ptr<Subsystem>> subsystems,
           const std::vector<system::JointSpec>& joints,
           const std::vector<system::ProbeSpec>& probes = {});

  int num_states() const { return n_; }
  int num_multipliers() const { return static_cast<int>(row_names_.size()); }
  int num_ports() const { return num_ports_; }
  int num_probes() const { return static_cast<int>(probe_names_.size()); }
  const std::vector<std::unique_ptr<Subsystem>>& subsystems() const { return subsystems_; }
  Subsystem& subsystem(const std::string& name) const;
  int state_offset(int s) const { return state_offset_[s]; }
  int port_offset(int s) const { return port_offset_[s]; }  // global port index of its port 0
  // "<component>.<state>", "<joint>.<row>", probe names.
  const std::vector<std::string>& state_names() const { return state_names_; }
  const std::vector<std::string>& multiplier_names() const { return row_names_; }
  const std::vector<std::string>& dropped_rows() const { return dropped_names_; }
  const std::vector<std::string>& probe_names() const { return probe_names_; }

  const SparseMatrix& g() const { return g_; }              // m x 6P independent joint rows
  const SparseMatrix& probe_rows() const { return probes_; }  // probes x 6P
  const SparseMatrix& bushing_stiffness() const { return kb_; }  // 6P x 6P
  const SparseMatrix& bushing_damping() const { return cb_; }    // 6P x 6P

  Eigen::VectorXd start_states() const;

  // Evaluation (model-exchange view). Sets t and x on every subsystem, applies
  // w = G^T lambda + bushing + external (6P, may be empty) and returns x'.
  Eigen::VectorXd derivatives(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                              const Eigen::VectorXd& external = {});
  // The same point set (t, x and the wrenches) without evaluating x': for what reads only
  // outputs or event indicators there.
  void set_inputs(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                  const Eigen::VectorXd& external = {});
  // Port motions at (t, x) without evaluating derivatives: the states set, nothing applied (6P).
  Eigen::VectorXd port_motions_at(double t, const Eigen::VectorXd& x);
  // Port motions and velocities at the point last set (6P each).
  Eigen::VectorXd port_motions();
  Eigen::VectorXd port_velocities();
  // Blocks at the point last set (call derivatives() first).
  AssemblyBlocks blocks();
  // Structural pattern of the blocks (all entries 1): fixed for the assembly's life.
  const AssemblyBlocks& pattern() const { return pattern_; }

  // Minimum-norm correction of x onto G Y = 0 and G Y' = 0 (the constraints are linear in
  // small motion): x - D^T (D D^T)^-1 D x with D = [dp; dv] at the start point.
  Eigen::VectorXd project(const Eigen::VectorXd& x) const;
  // Multipliers consistent with x at the acceleration level: dv (f0 + W lambda) = 0.
  Eigen::VectorXd consistent_multipliers(double t, const Eigen::VectorXd& x);
  // Largest |G Y| (m or rad) at x, or for the port motions y (6P); 0 without joints.
  double constraint_violation(double t, const Eigen::VectorXd& x);
  double constraint_violation(const Eigen::VectorXd& y) const;

  // Stacked wrench w = G^T lambda + w_bushing(Y, Y') for the co-simulation (6P).
  Eigen::VectorXd wrenches(const Eigen::VectorXd& lambda, const Eigen::VectorXd& y,
                           const Eigen::VectorXd& yv) const;

 private:
  void set_point(double t, const Eigen::VectorXd& x);
  void apply(const Eigen::VectorXd& w);
  std::vector<std::unique_ptr<Subsystem>> subsystems_;
  std::vector<int> state_offset_, port_offset_;
  int n_ = 0, num_ports_ = 0;
  std::vector<std::string> state_names_, row_names_, dropped_names_, probe_names_;
  SparseMatrix g_, probes_, kb_, cb_;
  AssemblyBlocks pattern_;
  Eigen::MatrixXd projector_d_;  // [dp; dv] at the start point, dense
};

}  // namespace mowersim::coupling
