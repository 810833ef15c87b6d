// Generic first-order form of a linear structure with mechanical ports:
//   q' = v
//   M v' = f_gravity + sum_k T_k^T w_k - K q - C v
//   port k:  [u_k; theta_k] = T_k q,  [u_k'; theta_k'] = T_k v
// T_k (6 x ndof) maps the DOF to the port's small displacement and rotation; its transpose
// carries the port wrench w_k = [f_k; m_k] back to the DOF (principle of virtual work).
// RigidBody, TimoshenkoBeam and CraigBamptonPlate are all this model with different M, C, K, T.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "components/core/model.hpp"
#include "components/core/structure.hpp"

namespace mowersim::core {

// Structural pattern of M^-1, which fixes the declared pattern of the Jacobian blocks
// -M^-1 K, -M^-1 C and M^-1 T^T (and so the FMU's dependencies and the coupled system's KLU
// pattern). It must not depend on parameter values.
enum class InverseMassPattern {
  kDense,       // any M (a consistent mass couples every DOF: M^-1 is full)
  kNodeBlocks,  // M (and so M^-1) has non-zeros only inside the 6 x 6 blocks of its nodes
                // (a lumped mass with rotary inertia in any axes); generalized DOF not allowed
};

class LinearStructureModel : public Model {
 public:
  void derivatives(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                   Eigen::Ref<Eigen::VectorXd> dx) const override;
  void outputs(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
               Eigen::Ref<Eigen::VectorXd> y) const override;
  Eigen::SparseMatrix<double> jacobian(double t, const Eigen::VectorXd& x,
                                       const Eigen::VectorXd& u) const override;
  bool linear() const override { return true; }
  // Exact step through the undamped modes when C is proportional (diagonal in modal
  // coordinates, e.g. Rayleigh damping): each mode q_i'' + c_i q_i' + w_i^2 q_i = p_i + p'_i s,
  // with the load varying linearly over the step, is advanced with the exponential of its
  // 4 x 4 augmented matrix [q, q', p, p'].
  // Modes above the cutoff (modal_cutoff_hz, or when it is 0 the Nyquist frequency 1/(2h) of
  // the step) cannot be seen at the step's ends; they drop their inertia instead and follow
  // c_i q_i' + w_i^2 q_i = p_i + p'_i s exactly (q_i = p_i(t + h) / w_i^2 when c_i = 0), as an
  // L-stable integrator would give them; their damping stays (a stiffness-proportional c_i
  // delays the response by beta in every mode, and these modes carry much of a structure's
  // compliance at its ports).
  // Without this they alias: a mode with w_i h = 2 pi k returns to its start at every step end
  // and its compliance vanishes from a coupled co-simulation (docs/coupling.md).
  bool advance_exact(double h, const Eigen::VectorXd& u, const Eigen::VectorXd& du,
                     Eigen::VectorXd& x) const override;

  // Frequency (Hz) above which advance_exact relaxes modes to their quasi-static response; 0:
  // the Nyquist frequency of each step. A huge value resolves every mode.
  void set_modal_cutoff(double hz) { modal_cutoff_hz_ = hz; }
  double modal_cutoff() const { return modal_cutoff_hz_; }

  const StructuralModel& structure() const { return structure_; }
  int num_dofs() const { return num_dofs_; }

 protected:
  // Declares the states q.<dof> and v.<dof> for each DOF name with its unit ("m" or "rad", or
  // "1" for generalized coordinates), then the ports. Call from declare().
  // `may_damp`: whether C can be non-zero for some parameter values (fixes the declared
  // dependency of v' on v, whatever the current damping is).
  void declare_structure(VariableTable& table, const std::vector<std::string>& dof_names,
                         const std::vector<std::string>& dof_units, std::vector<Port>& ports,
                         const std::vector<std::string>& port_descriptions, bool may_damp);

  // Declares the parameter cs_modal_cutoff (Hz) bound to the cutoff of advance_exact.
  void declare_modal_cutoff(VariableTable& table);

  // Declares the parameter damping_cutoff (Hz, default 0 = none) of the numerical damping
  // that assemble() adds to C:
  //   C_num = (2 / w_c^3) K M^-1 K,  w_c = 2 pi damping_cutoff,
  // the K M^-1 K term of Caughey's series (T. K. Caughey, J. Appl. Mech. 27 (1960) 269-271).
  // It is diagonal in the undamped modes, with damping ratio zeta_i = (w_i / w_c)^3: modes
  // above the cut-off become over-damped (real, decaying eigenvalues a BDF integrator steps
  // over at any order), a mode at w_c / 20 gets 1.25e-4; undamped frequencies and statics do
  // not change. With a node-block M^-1 its pattern is that of K M^-1 K (nodes two elements
  // apart); declare the structure with may_damp = true to use it.
  void declare_numerical_damping(VariableTable& table);

  // Sets the matrices. `port_maps[k]` is T_k (6 x ndof) for ports[k] and must carry its full
  // structural pattern. Gravity acts as -g M e_z, with e_z the rigid vertical translation of
  // the structure's nodes (DOF 6i+2 of each node i, generalized DOF untouched). Throws
  // InvalidParameter if M is not positive definite. `inverse_mass` declares the pattern of
  // M^-1; kNodeBlocks throws std::logic_error if M has an entry outside its nodes' 6 x 6
  // blocks or DOF without a node. Call from setup().
  void assemble(StructuralModel structure, std::vector<SparseMatrix> port_maps, double gravity_m_s2,
                InverseMassPattern inverse_mass = InverseMassPattern::kDense);

 private:
  int num_dofs_ = 0;
  bool may_damp_ = false;
  double modal_cutoff_hz_ = 0.0;
  double damping_cutoff_hz_ = 0.0;
  std::vector<Port>* ports_ = nullptr;
  StructuralModel structure_;
  std::vector<SparseMatrix> port_maps_;
  // The port maps stacked (6 rows per port, port order), row-major: outputs() touches only
  // their non-zeros (column-major 6 x n maps cost a pass over every column per port: 8 % of a
  // co-simulation of the MTR 122).
  Eigen::SparseMatrix<double, Eigen::RowMajor> stacked_ports_;
  // Jacobian blocks in the declared pattern (explicit zeros kept), row-major for products.
  Eigen::SparseMatrix<double, Eigen::RowMajor> a_q_;  // -M^-1 K
  Eigen::SparseMatrix<double, Eigen::RowMajor> a_v_;  // -M^-1 C (empty unless may_damp)
  Eigen::SparseMatrix<double, Eigen::RowMajor> b_;    //  M^-1 T^T (all ports stacked)
  Eigen::VectorXd g_;                                 //  M^-1 f_gravity
  // Dense copies for derivatives() when the pattern is dense (a dense product is about twice
  // as fast as a sparse one with every entry stored).
  bool dense_ = true;
  Eigen::MatrixXd a_q_dense_, a_v_dense_, b_dense_;
  SparseMatrix jacobian_;
  // Modal data for advance_exact (empty if C is not proportional), computed by modal_data() on
  // the first exact step after assemble().
  void modal_data() const;
  mutable bool modal_computed_ = false;
  mutable bool modal_ok_ = false;
  mutable Eigen::MatrixXd phi_;      // mass-normalized modes, columns
  mutable Eigen::MatrixXd phi_t_m_;  // Phi^T M: modal coordinates from DOF
  mutable Eigen::MatrixXd modal_b_;  // Phi^T T^T
  mutable Eigen::VectorXd modal_g_;  // Phi^T f_gravity
  mutable Eigen::VectorXd omega2_;   // w_i^2, rad^2/s^2
  mutable Eigen::VectorXd modal_c_;  // c_i = phi_i^T C phi_i, 1/s
  mutable double cached_h_ = -1.0;
  mutable std::vector<Eigen::Matrix4d> cached_exp_;
  // The inertia-free modes taken together, when they share one lag tau = c_i / w_i^2 (C = beta
  // K, the vehicle's structures): their response is G T^T (u - tau u' + u' s) + G f_g plus a
  // start that decays as exp(-s / tau), with G = Phi_Q W_Q^-2 Phi_Q^T, and the projection of a
  // state onto them is x - Phi_D Phi_D^T M x. The step then costs O(n (n_D + inputs)) instead
  // of the O(n^2) of the full modal transform (4.4 times fewer operations on a 48-element
  // longeron at 0.5 ms). Set for each step length by prepare_step().
  void prepare_step(double h) const;
  mutable double prepared_cut_ = -1.0;
  mutable int dynamic_count_ = 0;        // modes 0 .. n_D - 1 are dynamic (omega2_ ascending)
  mutable bool collective_ = false;      // the inertia-free modes share one lag
  mutable double collective_tau_ = 0.0;  // s
  mutable Eigen::MatrixXd phi_d_;        // Phi_D
  mutable Eigen::MatrixXd phi_d_t_m_;    // Phi_D^T M
  mutable Eigen::MatrixXd b_d_;          // Phi_D^T T^T
  mutable Eigen::MatrixXd g_t_;          // G T^T
  mutable Eigen::VectorXd g_gravity_;    // G f_g
 public:
  // Tests: whether the collective form is used where it applies (default true).
  void set_collective_quasi_static(bool on) { allow_collective_ = on; prepared_cut_ = -1.0; }

 private:
  bool allow_collective_ = true;
};

}  // namespace mowersim::core
