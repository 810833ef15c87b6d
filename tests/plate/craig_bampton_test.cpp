// Craig-Bampton reduction of the MTR 122 plate against the full FE model and an independent
// dense eigensolver.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "components/plate/assembly.hpp"
#include "components/plate/modes.hpp"
#include "components/plate/plate_model.hpp"

namespace mowersim::plate {
namespace {

Eigen::VectorXd dense_generalized_eigenvalues(const core::SparseMatrix& k,
                                              const core::SparseMatrix& m) {
  const Eigen::MatrixXd kd(k), md(m);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(kd, md);
  return eig.eigenvalues();
}

// Coarse MTR 122 plate (60 x 80 mm elements, 702 DOF) small enough for dense references.
PlateSpec coarse_mtr122() {
  PlateSpec s = mtr122_plate();
  s.nx = 12;
  s.ny = 8;
  return s;
}

TEST(CraigBampton, FreeInterfaceFrequenciesMatchFullModelAndErrorFallsWithModes) {
  const PlateSpec spec = mtr122_plate();
  const auto full = assemble(spec, generate_mesh(spec));
  // 6 rigid-body modes + 10 elastic ones of the unreduced free-free plate (7176 DOF).
  const Modes full_modes = solve_modes(full.stiffness, full.mass, 16, -10.0);
  // Independent check of the reference eigenpairs (threshold as in plate_fe_test).
  EXPECT_LT(max_relative_residual(full.stiffness, full.mass, full_modes, 6), 1e-6);
  // One reduction with 40 modes; the model with n < 40 modes is its leading
  // (120 + n) x (120 + n) block, because the modes are ordered by frequency and K_bm = 0.
  const PlateReduction r = reduce_plate(spec, 40);
  const Eigen::MatrixXd k40(r.reduction.reduced.stiffness), m40(r.reduction.reduced.mass);
  std::vector<double> worst_errors;
  for (int num_modes : {10, 20, 30, 40}) {
    const int nr = 120 + num_modes;
    const Eigen::MatrixXd k_n = k40.topLeftCorner(nr, nr), m_n = m40.topLeftCorner(nr, nr);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(k_n, m_n);
    const Eigen::VectorXd w2 = eig.eigenvalues();
    // Six rigid-body modes survive the reduction (constraint modes span them exactly).
    EXPECT_LT(std::abs(w2(5)), 1e-6 * w2(6)) << num_modes << " modes";
    double worst = 0.0;
    for (int k = 6; k < 16; ++k) {
      // Reduction is a Ritz projection: reduced frequencies are upper bounds.
      EXPECT_GE(w2(k), full_modes.omega2(k) * (1.0 - 1e-9));
      worst = std::max(worst, std::sqrt(w2(k) / full_modes.omega2(k)) - 1.0);
    }
    worst_errors.push_back(worst);
    std::printf("CB %2d modes (highest retained %.0f Hz): max error of 10 elastic modes %.3f %%\n",
                num_modes, frequency_hz(r.reduction.fixed_interface_omega2(num_modes - 1)),
                100 * worst);
  }
  // The documented default (30 modes, up to ~930 Hz): within 0.5 % for the first 10 elastic
  // modes (28 to 173 Hz); measured 0.15 %.
  EXPECT_LT(worst_errors[2], 0.005);
  for (std::size_t i = 1; i < worst_errors.size(); ++i) {
    EXPECT_LT(worst_errors[i], worst_errors[i - 1]) << "error must fall as modes are added";
  }
}

TEST(CraigBampton, ClampedInterfaceFrequenciesEqualRetainedNormalModes) {
  const PlateSpec spec = coarse_mtr122();
  const int num_modes = 12;
  const PlateReduction r = reduce_plate(spec, num_modes);
  // Independent reference: dense generalized eigenproblem of the full model with the interface
  // DOF removed (Eigen's dense solver, no CHOLMOD or Spectra).
  std::vector<int> interior;
  std::vector<char> fixed(r.full.num_dofs(), 0);
  for (const InterfacePoint& p : r.interface)
    for (int d = 0; d < 6; ++d) fixed[6 * p.node + d] = 1;
  for (int d = 0; d < r.full.num_dofs(); ++d)
    if (!fixed[d]) interior.push_back(d);
  const Eigen::VectorXd ref = dense_generalized_eigenvalues(
      restrict_dofs(r.full.stiffness, interior), restrict_dofs(r.full.mass, interior));
  // Reduced model with the interface clamped: the modal block.
  const Eigen::MatrixXd k_r(r.reduction.reduced.stiffness);
  const Eigen::MatrixXd m_r(r.reduction.reduced.mass);
  const Eigen::MatrixXd k_mm = k_r.bottomRightCorner(num_modes, num_modes);
  const Eigen::MatrixXd m_mm = m_r.bottomRightCorner(num_modes, num_modes);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> clamped(k_mm, m_mm);
  for (int k = 0; k < num_modes; ++k) {
    // Lanczos vs dense LAPACK-style solver: agreement to 1e-9 relative (both converged to
    // round-off; 1e-9 allows the conditioning of K_ii).
    EXPECT_NEAR(r.reduction.fixed_interface_omega2(k), ref(k), 1e-9 * ref(k)) << "mode " << k;
    // Clamped reduced model: exactly the retained modes (mass block I, stiffness Omega^2).
    EXPECT_NEAR(clamped.eigenvalues()(k), ref(k), 1e-9 * ref(k)) << "mode " << k;
  }
}

TEST(CraigBampton, BasisProjectsFullMatricesAndModesSatisfyTheirEigenEquation) {
  const PlateSpec spec = coarse_mtr122();
  const int num_modes = 8;
  const PlateReduction r = reduce_plate(spec, num_modes, /*keep_basis=*/true);
  const Eigen::MatrixXd& t = r.reduction.basis;
  const Eigen::MatrixXd k(r.full.stiffness), m(r.full.mass);
  const Eigen::MatrixXd k_r(r.reduction.reduced.stiffness), m_r(r.reduction.reduced.mass);
  // T^T K T and T^T M T reproduce the block formulas (1e-9 of the largest entry: round-off of
  // the cancellation K_bb + K_bi Psi).
  EXPECT_LE((t.transpose() * k * t - k_r).cwiseAbs().maxCoeff(), 1e-9 * k_r.cwiseAbs().maxCoeff());
  EXPECT_LE((t.transpose() * m * t - m_r).cwiseAbs().maxCoeff(), 1e-9 * m_r.cwiseAbs().maxCoeff());
  // Constraint modes are static: K T has no force on interior DOF (relative to ||K||||T||).
  std::vector<char> boundary(r.full.num_dofs(), 0);
  for (const InterfacePoint& p : r.interface)
    for (int d = 0; d < 6; ++d) boundary[6 * p.node + d] = 1;
  const int nb = 6 * static_cast<int>(r.interface.size());
  const Eigen::MatrixXd kt = k * t;
  // Scale of each residual row: sum_j |K_ij t_j| + omega^2 sum_j |M_ij t_j|, the size of the
  // terms that cancel (so the ratio measures round-off and solver error, not units).
  const Eigen::MatrixXd k_abs_t = k.cwiseAbs() * t.cwiseAbs();
  const Eigen::MatrixXd m_abs_t = m.cwiseAbs() * t.cwiseAbs();
  for (int j = 0; j < nb + num_modes; ++j) {
    const double omega2 = j < nb ? 0.0 : r.reduction.fixed_interface_omega2(j - nb);
    // Residual of K phi - omega^2 M phi on interior rows (interface rows carry reactions).
    const Eigen::VectorXd res = kt.col(j) - omega2 * (m * t.col(j));
    const Eigen::VectorXd scale = k_abs_t.col(j) + omega2 * m_abs_t.col(j);
    double num = 0.0, den = 0.0;
    for (int i = 0; i < r.full.num_dofs(); ++i) {
      if (boundary[i]) continue;
      num += res(i) * res(i);
      den += scale(i) * scale(i);
    }
    // Constraint modes: exact solves (1e-10); normal modes: Lanczos residual (1e-6 as in
    // plate_fe_test).
    EXPECT_LT(std::sqrt(num / den), j < nb ? 1e-10 : 1e-6) << "basis column " << j;
  }
}

TEST(CraigBampton, RefusesBadInterfaceOrModeCount) {
  const PlateSpec spec = coarse_mtr122();
  const auto full = assemble(spec, generate_mesh(spec));
  EXPECT_THROW(craig_bampton(full, {1, 1}, {"a", "b"}, 2), std::invalid_argument);
  EXPECT_THROW(craig_bampton(full, {-1}, {"a"}, 2), std::invalid_argument);
  EXPECT_THROW(craig_bampton(full, {1}, {"a", "b"}, 2), std::invalid_argument);
  EXPECT_THROW(craig_bampton(full, {1}, {"a"}, full.num_dofs()), std::invalid_argument);
}

}  // namespace
}  // namespace mowersim::plate
