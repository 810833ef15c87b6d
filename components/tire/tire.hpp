// Tire: rigid wheel on a radial linear spring and damper to the ground (paper section 2.3).
// DOF of the wheel centre (the port "hub"): longitudinal x (free), vertical z (tire spring),
// tilt rx (free, about the longitudinal axis) and spin ry (free, about the lateral axis). The
// lateral displacement y and the rotation about the vertical rz are held by the ground (tire
// side walls and static friction, paper section 2.3); the ground reacts hub.fy and hub.mz.
//
// Vertical contact force, compression positive (never tensile: the tire lifts off):
//   F = max(0, -k z - c z')  while the tire is compressed (z < 0),  F = 0  above the ground,
//   c = 2 zeta sqrt(k m_wheel)
// z is measured from the undeformed tire. "Critical" damping is that of the wheel mass on the
// tire spring (the wheel-hop mode), as in the paper's "10 % of the critical wheel damping"
// (Pacejka 2005): it is the only mass the tire itself knows, so the damping constant is a
// property of the tire and wheel, not of the vehicle the tire ends up carrying.
// On the kink (z = 0, or -k z - c z' = 0) the Jacobian is the one-sided derivative towards
// compression (the contact branch) while the spring-damper force is not tensile, so that a tire
// on the undeformed tire carries load in a Newton step (docs/coupling.md, static equilibrium).
#pragma once

#include <array>

#include "components/core/model.hpp"

namespace mowersim::tire {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2

class Tire : public core::Model {
 public:
  Tire();
  void declare(core::VariableTable& table) override;
  void setup(const core::ModelContext& context) override;
  void derivatives(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                   Eigen::Ref<Eigen::VectorXd> dx) const override;
  void outputs(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
               Eigen::Ref<Eigen::VectorXd> y) const override;
  Eigen::SparseMatrix<double> jacobian(double t, const Eigen::VectorXd& x,
                                       const Eigen::VectorXd& u) const override;
  // min(-k z, -k z - c z') (N): positive exactly while the tire is in contact.
  int num_event_indicators() const override { return 1; }
  void event_indicators(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                        Eigen::Ref<Eigen::VectorXd> z) const override;
  std::string event_name(int i, bool rising) const override;
  // Exact step (matrix exponential of the affine equations of the current contact mode, inputs
  // ramping) when the contact indicator keeps its sign at kContactChecks points of the step;
  // false at a contact change (or a start exactly on the boundary): CVODE with event location
  // takes that step.
  bool advance_exact(double h, const Eigen::VectorXd& u, const Eigen::VectorXd& du,
                     Eigen::VectorXd& x) const override;
  static constexpr int kContactChecks = 8;

  // State indices: positions then velocities.
  enum State { kX = 0, kZ, kRx, kRy, kVx, kVz, kWx, kWy, kNumStates };
  double damping_constant() const { return damping_; }  // N s/m
  double contact_force(const Eigen::VectorXd& x) const;  // N, compression positive

 private:
  double wheel_mass_ = 6.0;           // kg
  double spin_inertia_ = 0.08;        // kg m^2
  double tilt_inertia_ = 0.05;        // kg m^2
  double radial_stiffness_ = 1.2e5;   // N/m
  double damping_ratio_ = 0.10;       // 1
  bool gravity_ = true;
  double static_deflection_ = 0.0;    // m, wheel weight alone over k
  double damping_ = 0.0;              // N s/m
  core::Port hub_;
  int contact_force_output_ = -1;
  std::array<double, 3> hub_xyz_{};
  // advance_exact's propagators for one sub-step tau = h / kContactChecks of a contact mode:
  // x(tau) = Phi x + G0 c0 + G1 c1 for x' = A x + c0 + c1 s (from the exponential of
  // [A I 0; 0 0 I; 0 0 0] tau), kept per mode while h and A stay the same (one exponential per
  // run instead of one per step: the tires were 8 % of the MTR 122's co-simulated sweep).
  struct Propagator {
    double h = -1.0;
    Eigen::MatrixXd a, phi, g0, g1;
  };
  mutable std::array<Propagator, 2> propagators_;
};

}  // namespace mowersim::tire
