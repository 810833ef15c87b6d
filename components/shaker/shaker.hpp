// Shaker: an electrodynamic exciter as a test engineer attaches it, one port `armature`.
// The armature is a mass m on the shaker's suspension (stiffness k, damping c) to the ground
// (the shaker body stands on the floor); the coil force F(t) (components/shaker/signal.hpp)
// acts between the body and the armature, along the unit direction e. One DOF: the armature
// displacement s along e (state `s`, velocity `v`); the port moves by s e and does not rotate.
// With f the wrench the structure applies to the armature at the port (the joint reaction),
//   m s'' = F(t) - k s - c s' + e . f
// and the force cell between armature and structure reads  force = -e . f  (N, positive when it
// pushes the structure along +e). The armature's weight is carried by the suspension's static
// centring (not modelled: the shaker has no gravity parameter).
//
// armature_mass = 0 is a pure force source for a signal connection: the port does not move,
// `force` = F(t) and `force_x/y/z` = F(t) e are the force on the structure; k and c must then be
// 0 (a massless armature on a spring has no state-space form). A massless shaker must not be
// joined to a structure (the joint would hold the point at rest): give the armature its mass
// (0.1 to 1 kg for a lab shaker) and join the port by a `rod` joint along e (the stinger).
#pragma once

#include <array>

#include "components/core/model.hpp"
#include "components/shaker/signal.hpp"

namespace mowersim::shaker {

class Shaker : public core::Model {
 public:
  Shaker();
  void declare(core::VariableTable& table) override;
  void setup(const core::ModelContext& context) override;
  void derivatives(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                   Eigen::Ref<Eigen::VectorXd> dx) const override;
  void outputs(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
               Eigen::Ref<Eigen::VectorXd> y) const override;
  Eigen::SparseMatrix<double> jacobian(double t, const Eigen::VectorXd& x,
                                       const Eigen::VectorXd& u) const override;
  bool linear() const override { return true; }
  // Co-simulation step from t: the armature's equation is linear with constant coefficients;
  // the port force ramps over the step and the coil force F(t) is taken linear between
  // kSignalPoints + 1 points of the step (relative error below (w h / kSignalPoints)^2 / 8: 3e-6
  // at 50 Hz and 0.5 ms), each piece stepped exactly with propagators computed once per step
  // length. It replaced a CVODE step (14 % of the MTR 122's co-simulated sweep).
  bool advance_exact_at(double t, double h, const Eigen::VectorXd& u, const Eigen::VectorXd& du,
                        Eigen::VectorXd& x) const override;
  static constexpr int kSignalPoints = 32;

  enum State { kS = 0, kV, kNumStates };
  const SweepSignal& signal() const { return signal_; }
  const Eigen::Vector3d& direction() const { return e_; }

 private:
  double force_cell(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;

  std::array<double, 3> direction_{0.0, 0.0, 1.0};
  std::array<double, 3> armature_xyz_{};
  std::string signal_text_ = "linear_sweep";
  SignalSpec spec_;
  double mass_ = 0.0;       // kg
  double stiffness_ = 0.0;  // N/m
  double damping_ = 0.0;    // N s/m
  double length_ = 0.0;     // s, calculated
  Eigen::Vector3d e_ = Eigen::Vector3d::UnitZ();
  SweepSignal signal_;
  core::Port armature_;
  int force_output_ = -1, force_xyz_output_ = -1, drive_output_ = -1, frequency_output_ = -1;
  // x(tau) = Phi x + G0 c0 + G1 c1 for x' = A x + c0 + c1 s over one piece tau = h / kSignalPoints.
  mutable double propagator_h_ = -1.0;
  mutable Eigen::Matrix2d phi_, g0_, g1_;
};

}  // namespace mowersim::shaker
