// The TimoshenkoBeam component's first-order form with the lumped mass and the numerical
// damping: the declared Jacobian pattern, its values against a dense reference built from the
// builder's matrices, and the modal damping ratios against the closed form (f / f_c)^3.
#include "components/beam/beam_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "components/beam/builder.hpp"
#include "components/beam/section.hpp"

namespace mowersim::beam {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A declared, set-up beam model; `configure` sets parameters through the variable table.
struct Beam {
  TimoshenkoBeamModel model;
  core::VariableTable table;
  Beam(int elements, bool sparse_pattern) : model(elements, sparse_pattern) {
    model.declare(table);
  }
  void set(const std::string& name, double value) { *table.find(name).real = value; }
  void set(const std::string& name, bool value) { *table.find(name).boolean = value; }
  Eigen::SparseMatrix<double> jacobian() {
    model.setup({});
    const Eigen::VectorXd x = Eigen::VectorXd::Zero(table.num_states());
    const Eigen::VectorXd u = Eigen::VectorXd::Zero(table.num_inputs());
    return model.jacobian(0.0, x, u);
  }
};

void skew(Beam& b) {
  b.set("axis_x", 0.7);
  b.set("axis_y", 0.2);
  b.set("axis_z", -0.1);
}

// Same beam through the builder (the model's defaults), lumped or consistent, for references.
core::StructuralModel reference_beam(int elements, MassForm form, bool skewed) {
  BeamProperties p;
  p.length = 48 * 0.033;
  p.material = {210e9, 0.29, 7850.0};
  p.section = RectangularTube(0.040, 0.080, 0.003).properties(0.29);
  if (skewed) p.direction = {0.7, 0.2, -0.1};
  p.mass_form = form;
  return build_beam(p, elements);
}

TEST(TimoshenkoBeamModel, LumpedMassJacobianHasTheSparsityOfTheStiffness) {
  const int n_el = 48, n = 6 * (n_el + 1);
  Beam sparse(n_el, true);
  skew(sparse);
  const Eigen::SparseMatrix<double> j = sparse.jacobian();
  Beam dense(n_el, false);
  skew(dense);
  dense.set("lumped_mass", true);
  const Eigen::SparseMatrix<double> jd = dense.jacobian();
  // dv/dq block: with a node-block M^-1 each row couples the 3 nodes of K's row, 18 DOF (16
  // at the two end nodes), against all n with the consistent pattern.
  const Eigen::SparseMatrix<double> a_q = j.block(n, 0, n, n);
  EXPECT_EQ(a_q.nonZeros(), 6 * (18 * (n_el + 1) - 2 * 6));
  EXPECT_EQ(Eigen::SparseMatrix<double>(jd.block(n, 0, n, n)).nonZeros(), n * n);
  std::printf("[ measured ] Jacobian non-zeros, 48 elements: sparse pattern %ld, dense %ld\n",
              static_cast<long>(j.nonZeros()), static_cast<long>(jd.nonZeros()));

  // Values: the same -M^-1 K as the dense reference (dense LU of the builder's matrices), and
  // the dense-pattern model with lumped_mass agrees entry by entry. Relative to max |M^-1 K|.
  const core::StructuralModel ref = reference_beam(n_el, MassForm::kLumped, true);
  const Eigen::MatrixXd expected =
      -Eigen::MatrixXd(ref.mass).partialPivLu().solve(Eigen::MatrixXd(ref.stiffness));
  const double scale = expected.cwiseAbs().maxCoeff();
  EXPECT_LT((Eigen::MatrixXd(a_q) - expected).cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_LT((Eigen::MatrixXd(jd) - Eigen::MatrixXd(j)).cwiseAbs().maxCoeff(), 1e-12 * scale);
}

// FMI 2.0 dependencies are static: the declared pattern must not move with parameter values.
TEST(TimoshenkoBeamModel, SparsePatternDoesNotDependOnParameters) {
  Beam aligned(12, true);
  const Eigen::SparseMatrix<double> j0 = aligned.jacobian();
  Beam other(12, true);
  skew(other);
  other.set("rayleigh_alpha", 2.0);
  other.set("rayleigh_beta", 1e-4);
  other.set("damping_cutoff", 500.0);
  const Eigen::SparseMatrix<double> j1 = other.jacobian();
  ASSERT_EQ(j0.nonZeros(), j1.nonZeros());
  for (int c = 0; c < j0.outerSize(); ++c) {
    ASSERT_EQ(j0.outerIndexPtr()[c + 1], j1.outerIndexPtr()[c + 1]) << "column " << c;
  }
  for (int k = 0; k < j0.nonZeros(); ++k) {
    ASSERT_EQ(j0.innerIndexPtr()[k], j1.innerIndexPtr()[k]) << "entry " << k;
  }
}

TEST(TimoshenkoBeamModel, SparsePatternRefusesTheConsistentMass) {
  Beam b(6, true);
  b.set("lumped_mass", false);
  EXPECT_THROW(b.jacobian(), core::InvalidParameter);
}

// Numerical damping C = 2/w_c^3 K M^-1 K: every eigenvalue pair of the first-order matrix
// has |lambda| = w_i (undamped frequency, from K, M alone) and damping ratio (w_i / w_c)^3,
// for both mass forms. Reference: dense generalized eigenvalues of the builder's K, M.
TEST(TimoshenkoBeamModel, NumericalDampingRatioIsCubeOfFrequencyOverCutoff) {
  const int n_el = 12, n = 6 * (n_el + 1);
  const double cutoff_hz = 3000.0;
  for (const bool lumped : {false, true}) {
    Beam b(n_el, lumped);
    b.set("lumped_mass", lumped);
    b.set("damping_cutoff", cutoff_hz);
    const Eigen::MatrixXd a = Eigen::MatrixXd(b.jacobian()).topLeftCorner(2 * n, 2 * n);
    Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
    const core::StructuralModel ref =
        reference_beam(n_el, lumped ? MassForm::kLumped : MassForm::kConsistent, false);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(Eigen::MatrixXd(ref.stiffness),
                                                                  Eigen::MatrixXd(ref.mass));
    // Every underdamped flexible mode (w_i > 1 rad/s, zeta < 1): find its pair by |lambda|.
    const Eigen::VectorXcd lambda = es.eigenvalues();
    int checked = 0;
    for (int i = 6; i < n; ++i) {
      const double w = std::sqrt(ges.eigenvalues()(i));
      const double zeta = std::pow(w / (2 * kPi * cutoff_hz), 3);
      if (zeta >= 0.9) continue;  // near critical the pair's |lambda| split is ill-conditioned
      double best = 1e300;
      std::complex<double> pick;
      for (int k = 0; k < lambda.size(); ++k) {
        const double d = std::abs(std::abs(lambda[k]) - w) + (lambda[k].imag() < 0 ? 1e300 : 0);
        if (d < best) best = d, pick = lambda[k];
      }
      // Tolerances: 1e-5 relative on w (the unsymmetric QR of the 156 x 156 first-order
      // matrix, entries spanning 1e10, leaves up to 1.3e-6), 1e-6 absolute on zeta.
      EXPECT_NEAR(std::abs(pick), w, 1e-5 * w) << "mode " << i;
      EXPECT_NEAR(-pick.real() / std::abs(pick), zeta, 1e-6) << "mode " << i;
      ++checked;
    }
    EXPECT_GT(checked, 10);
    std::printf("[ measured ] %s mass: %d modes below the cut-off checked\n",
                lumped ? "lumped" : "consistent", checked);
  }
}

}  // namespace
}  // namespace mowersim::beam
