// Natural frequencies of the assembled beam against independent references: the exact
// Timoshenko frequency equations (tests/beam/timoshenko_exact.hpp), closed-form bar and shaft
// frequencies, and mesh sweeps that show the error falling at the element's order.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "components/beam/builder.hpp"
#include "components/beam/section.hpp"
#include "tests/beam/modal_support.hpp"
#include "tests/beam/timoshenko_exact.hpp"

namespace mowersim::beam {
namespace {

using testing::EndCondition;
using testing::TimoshenkoBeamData;

// Required accuracy of the 48-element frequencies against the exact continuum values.
constexpr double kFrequencyTolerance = 0.005;  // 0.5 %
// Eigen-residual ||K phi - w^2 M phi|| / ||K phi|| of every mode compared: the dense solver
// in inverted form leaves ~1e-12; 1e-8 flags a wrong mode or an ill-conditioned solve.
constexpr double kResidualTolerance = 1e-8;
constexpr double kPi = 3.14159265358979323846;
constexpr int kModes = 5;

constexpr double kHeight = 0.060;  // tube height (local z), m: L/h refers to it
const SectionProperties& tube() {
  static const SectionProperties section = RectangularTube(0.040, kHeight, 0.003).properties(0.29);
  return section;
}

BeamProperties beam_of_length(double length) {
  BeamProperties p;
  p.length = length;
  p.material = {210e9, 0.29, 7850.0};
  p.section = tube();
  return p;
}

// One bending plane of a beam along global x: the DOF components and section constants.
struct Plane {
  const char* name;
  int deflection;  // 2 = uz (x-z plane), 1 = uy (x-y plane)
  int rotation;    // 4 = ry, 5 = rz
  double second_moment;
  double shear_coefficient;
};

Plane plane_xz() { return {"x-z", 2, 4, tube().iy, tube().shear_coefficient_z}; }
Plane plane_xy() { return {"x-y", 1, 5, tube().iz, tube().shear_coefficient_y}; }

TimoshenkoBeamData continuum(const BeamProperties& p, const Plane& plane) {
  TimoshenkoBeamData d;
  d.length = p.length;
  d.youngs_modulus = p.material.youngs_modulus;
  d.shear_modulus = p.material.shear_modulus();
  d.density = p.material.density;
  d.area = p.section.area;
  d.second_moment = plane.second_moment;
  d.shear_coefficient = plane.shear_coefficient;
  return d;
}

// First clamped-free Euler-Bernoulli frequency, rad/s: the scale for shifts.
double reference_omega(const BeamProperties& p, double second_moment) {
  return 1.8751 * 1.8751 *
         std::sqrt(p.material.youngs_modulus * second_moment /
                   (p.material.density * p.section.area)) /
         (p.length * p.length);
}

// Lowest `count` flexible circular frequencies (rad/s) of the FE beam restricted to `dofs`,
// skipping `rigid` zero modes. Checks the eigen-residual of every returned mode.
std::vector<double> fe_frequencies(const core::StructuralModel& model, const std::vector<int>& dofs,
                                   int rigid, int count, double shift) {
  const Eigen::MatrixXd k = testing::restrict_to(model.stiffness, dofs);
  const Eigen::MatrixXd m = testing::restrict_to(model.mass, dofs);
  const testing::Modes modes = testing::solve_modes(k, m, shift);
  std::vector<double> omegas;
  for (int i = rigid; i < rigid + count; ++i) {
    EXPECT_LT(testing::eigen_residual(k, m, modes, i), kResidualTolerance) << "mode " << i;
    omegas.push_back(std::sqrt(modes.eigenvalues(i)));
  }
  return omegas;
}

enum class Support { kFreeFree, kClampedFree, kPinnedPinned };

std::vector<double> fe_bending(const BeamProperties& p, const Plane& plane, Support support,
                               int num_elements, int count) {
  const core::StructuralModel model = build_beam(p, num_elements);
  const int n = num_elements;
  std::vector<std::pair<int, int>> removed;
  int rigid = 0;
  switch (support) {
    case Support::kFreeFree:
      rigid = 2;  // translation and rotation in the plane
      break;
    case Support::kClampedFree:
      removed = {{0, plane.deflection}, {0, plane.rotation}};
      break;
    case Support::kPinnedPinned:
      removed = {{0, plane.deflection}, {n, plane.deflection}};
      break;
  }
  const std::vector<int> dofs =
      testing::select_dofs(n + 1, {plane.deflection, plane.rotation}, removed);
  const double shift = std::pow(0.1 * reference_omega(p, plane.second_moment), 2);
  return fe_frequencies(model, dofs, rigid, count, shift);
}

std::vector<double> exact_bending(const BeamProperties& p, const Plane& plane, Support support,
                                  int count) {
  const TimoshenkoBeamData d = continuum(p, plane);
  switch (support) {
    case Support::kFreeFree:
      return testing::exact_frequencies(d, EndCondition::kFree, EndCondition::kFree, count);
    case Support::kClampedFree:
      return testing::exact_frequencies(d, EndCondition::kClamped, EndCondition::kFree, count);
    case Support::kPinnedPinned:
      return testing::simply_supported_frequencies(d, count);
  }
  return {};
}

const char* support_name(Support s) {
  switch (s) {
    case Support::kFreeFree:
      return "free-free";
    case Support::kClampedFree:
      return "clamped-free";
    case Support::kPinnedPinned:
      return "pinned-pinned";
  }
  return "";
}

// ---------------------------------------------------------------------------------------------
// The reference solver itself.

TEST(TimoshenkoExact, DeterminantRootsReproduceSimplySupportedClosedForm) {
  // The pinned-pinned frequency determinant goes through the same basis and root finder as the
  // free and clamped cases; its roots must equal the closed-form quadratic, on both spectra
  // (stocky beam: several roots above the cut-off). Bisection to 4e-16: 1e-11 relative.
  const BeamProperties p = beam_of_length(5 * kHeight);
  for (const Plane& plane : {plane_xz(), plane_xy()}) {
    const TimoshenkoBeamData d = continuum(p, plane);
    const std::vector<double> closed = testing::simply_supported_frequencies(d, 8);
    const std::vector<double> roots =
        testing::exact_frequencies(d, EndCondition::kPinned, EndCondition::kPinned, 8);
    ASSERT_GT(closed.back(), d.cutoff()) << "test should reach the second spectrum";
    for (int i = 0; i < 8; ++i) {
      EXPECT_NEAR(roots[i], closed[i], 1e-11 * closed[i]) << plane.name << " mode " << i;
    }
  }
}

TEST(TimoshenkoExact, ShearRigidSlenderLimitIsEulerBernoulli) {
  // G -> 1e6 G and L/r = 1e4: shear and rotary inertia corrections ~ (beta L r / L)^2 < 1e-5.
  // Euler-Bernoulli beta_n L from the textbook frequency equations cos cosh = -1 (clamped-free)
  // and cos cosh = 1 (free-free), e.g. Blevins, Formulas for Natural Frequency, Table 8-1.
  TimoshenkoBeamData d;
  d.youngs_modulus = 210e9;
  d.shear_modulus = 81.4e9 * 1e6;
  d.density = 7850.0;
  d.area = 1e-4;
  d.second_moment = 1e-4 * 1e-4 * 1e-4;  // r = 1e-4 m
  d.shear_coefficient = 0.5;
  d.length = 1.0;
  const double clamped_free[5] = {1.875104069, 4.694091133, 7.854757438, 10.99554073, 14.13716839};
  const double free_free[5] = {4.730040745, 7.853204624, 10.99560784, 14.13716549, 17.27875966};
  const double scale = std::sqrt(d.youngs_modulus * d.second_moment / (d.density * d.area));
  const auto cf = testing::exact_frequencies(d, EndCondition::kClamped, EndCondition::kFree, 5);
  const auto ff = testing::exact_frequencies(d, EndCondition::kFree, EndCondition::kFree, 5);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(cf[i], clamped_free[i] * clamped_free[i] * scale, 1e-5 * cf[i]) << i;
    EXPECT_NEAR(ff[i], free_free[i] * free_free[i] * scale, 1e-5 * ff[i]) << i;
  }
}

// ---------------------------------------------------------------------------------------------
// Rigid-body modes and mass definiteness of the full 3D model.

TEST(TimoshenkoBeam, FreeFreeStiffnessHasExactlySixRigidBodyModes) {
  BeamProperties p = beam_of_length(1.584);
  p.direction = {0.7, 0.2, -0.1};  // skewed, so all DOFs couple in global axes
  const core::StructuralModel model = build_beam(p, 48);
  const Eigen::MatrixXd k(model.stiffness);
  const Eigen::MatrixXd m(model.mass);
  EXPECT_LT((k - k.transpose()).norm(), 1e-14 * k.norm());
  EXPECT_LT((m - m.transpose()).norm(), 1e-14 * m.norm());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> mass_eigen(m);
  EXPECT_GT(mass_eigen.eigenvalues().minCoeff(), 0.0) << "M must be positive definite";
  const double omega_ref = reference_omega(p, tube().iz);
  const testing::Modes modes = testing::solve_modes(k, m, std::pow(0.1 * omega_ref, 2));
  // Rigid: |omega^2| below 1e-8 of the first flexible value (round-off after the shift is
  // ~1e-13 of it); the seventh is the first x-y bending mode, ~ (4.73/1.875)^4 omega_ref^2 / ...
  const double first_flexible = modes.eigenvalues(6);
  int zero = 0;
  for (int i = 0; i < modes.eigenvalues.size(); ++i) {
    if (std::abs(modes.eigenvalues(i)) < 1e-8 * first_flexible) ++zero;
  }
  EXPECT_EQ(zero, 6);
  EXPECT_GT(first_flexible, omega_ref * omega_ref);  // free-free bending 1 is 6.4 x omega_ref
}

// ---------------------------------------------------------------------------------------------
// Bending frequencies against the exact Timoshenko solution.

struct BendingCase {
  const char* name;
  double slenderness;  // L / h
  bool vertical;       // x-z plane (Iy) or x-y plane (Iz)
};

class BendingFrequencies : public ::testing::TestWithParam<BendingCase> {
 protected:
  BeamProperties beam() const { return beam_of_length(GetParam().slenderness * kHeight); }
  Plane plane() const { return GetParam().vertical ? plane_xz() : plane_xy(); }

  void check(Support support) {
    const BeamProperties p = beam();
    const std::vector<double> fe = fe_bending(p, plane(), support, 48, kModes);
    const std::vector<double> exact = exact_bending(p, plane(), support, kModes);
    const double cutoff = continuum(p, plane()).cutoff();
    for (int i = 0; i < kModes; ++i) {
      const double error = fe[i] / exact[i] - 1.0;
      std::printf("[ measured ] L/h=%g %s %s mode %d: exact %.6f Hz, FE %.6f Hz, error %+.3e%s\n",
                  GetParam().slenderness, plane().name, support_name(support), i + 1,
                  exact[i] / (2 * kPi), fe[i] / (2 * kPi), error,
                  exact[i] > cutoff ? " (above cut-off)" : "");
      EXPECT_LT(std::abs(error), kFrequencyTolerance) << "mode " << i + 1;
    }
  }
};

TEST_P(BendingFrequencies, FreeFreeFrequenciesMatchExactSolution) { check(Support::kFreeFree); }
TEST_P(BendingFrequencies, ClampedFreeFrequenciesMatchExactSolution) {
  check(Support::kClampedFree);
}
TEST_P(BendingFrequencies, SimplySupportedFrequenciesMatchClosedForm) {
  check(Support::kPinnedPinned);
}

INSTANTIATE_TEST_SUITE_P(SlenderAndStocky, BendingFrequencies,
                         ::testing::Values(BendingCase{"SlenderVertical", 40.0, true},
                                           BendingCase{"SlenderLateral", 40.0, false},
                                           BendingCase{"StockyVertical", 5.0, true},
                                           BendingCase{"StockyLateral", 5.0, false}),
                         [](const ::testing::TestParamInfo<BendingCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(TimoshenkoBeam, StockyBeamSecondSpectrumMatchesExactSolution) {
  // L/h = 5, x-z plane: the cut-off omega_c / 2 pi = 17.4 kHz lies between modes 4 and 5
  // (free-free) and modes 5 and 6 (clamped-free). Modes up to 8 per end condition, i.e. three
  // or four above the cut-off, with the same 0.5 % requirement at 48 elements.
  const BeamProperties p = beam_of_length(5 * kHeight);
  const Plane plane = plane_xz();
  const double cutoff = continuum(p, plane).cutoff();
  for (Support support : {Support::kFreeFree, Support::kClampedFree}) {
    const int count = 8;
    const std::vector<double> fe = fe_bending(p, plane, support, 48, count);
    const std::vector<double> exact = exact_bending(p, plane, support, count);
    int above = 0;
    for (int i = 0; i < count; ++i) {
      const double error = fe[i] / exact[i] - 1.0;
      above += exact[i] > cutoff;
      std::printf("[ measured ] L/h=5 x-z %s mode %d: exact %.3f Hz, FE %.3f Hz, error %+.3e%s\n",
                  support_name(support), i + 1, exact[i] / (2 * kPi), fe[i] / (2 * kPi), error,
                  exact[i] > cutoff ? " (above cut-off)" : "");
      EXPECT_LT(std::abs(error), kFrequencyTolerance) << support_name(support) << " " << i + 1;
    }
    EXPECT_GE(above, 3) << "the comparison must reach the second spectrum";
  }
}

// ---------------------------------------------------------------------------------------------
// Axial and torsional frequencies: free-free bar and shaft, omega_n = n pi / L sqrt(E / rho)
// and n pi / L sqrt(G J / (rho Ip)).

std::vector<double> fe_single_component(const BeamProperties& p, int component, int num_elements,
                                        double omega_1) {
  const core::StructuralModel model = build_beam(p, num_elements);
  const std::vector<int> dofs = testing::select_dofs(num_elements + 1, {component});
  return fe_frequencies(model, dofs, 1, kModes, std::pow(0.1 * omega_1, 2));
}

double axial_omega_1(const BeamProperties& p) {
  return kPi / p.length * std::sqrt(p.material.youngs_modulus / p.material.density);
}
double torsion_omega_1(const BeamProperties& p) {
  return kPi / p.length *
         std::sqrt(p.material.shear_modulus() * p.section.torsion_constant /
                   (p.material.density * p.section.polar_moment));
}

TEST(TimoshenkoBeam, AxialAndTorsionalFreeFreeFrequenciesMatchClosedForm) {
  const BeamProperties p = beam_of_length(1.584);
  const std::vector<double> axial = fe_single_component(p, 0, 48, axial_omega_1(p));
  const std::vector<double> torsion = fe_single_component(p, 3, 48, torsion_omega_1(p));
  for (int n = 1; n <= kModes; ++n) {
    const double axial_error = axial[n - 1] / (n * axial_omega_1(p)) - 1.0;
    const double torsion_error = torsion[n - 1] / (n * torsion_omega_1(p)) - 1.0;
    std::printf(
        "[ measured ] free-free n=%d: axial %.3f Hz error %+.3e, torsion %.3f Hz error "
        "%+.3e\n",
        n, n * axial_omega_1(p) / (2 * kPi), axial_error, n * torsion_omega_1(p) / (2 * kPi),
        torsion_error);
    EXPECT_LT(std::abs(axial_error), kFrequencyTolerance) << "axial n = " << n;
    EXPECT_LT(std::abs(torsion_error), kFrequencyTolerance) << "torsion n = " << n;
  }
}

// ---------------------------------------------------------------------------------------------
// Convergence. Theory: the element space holds every static solution of the element (cubic
// deflection, quadratic rotation, linear bending moment, CONSTANT shear strain), so the
// Rayleigh-Ritz eigenvalue error is the square of the energy-norm interpolation error.
// Inertia loads q = rho A omega^2 w over an element of length h leave an error in the bending
// curvature O(q h^2 / EI) (bending energy O(h^4)) and in the shear strain O(q h / kappa G A)
// (shear energy O(h^2)). Hence
//   e(h) = C2 h^2 + C4 h^4,  C2 proportional to the shear flexibility 1 / (kappa G A),
// the observed order tends to 2 for every Timoshenko beam (faster for stocky ones, where C2
// dominates from the start) and to 4 in the shear-rigid limit Phi = 0 (Rayleigh beam: Hermite
// cubic plus rotary inertia, the classical O(h^4)). Linear axial/torsion elements: O(h^2).
// All errors are positive: consistent mass gives upper bounds.

struct Sweep {
  std::vector<int> elements = {6, 12, 24, 48, 96};
  std::vector<std::vector<double>> errors;  // [sweep index][mode], relative frequency error
};

// Prints log2(e(N)/e(2N)) for every pair and mode; from pair `first_checked` on asserts it is
// within `order_tolerance` of `order` wherever e(2N) > `floor` (below it, rounding in the
// eigen-solve and in the reference start to show).
void expect_order(const Sweep& sweep, const std::string& label, size_t first_checked, double order,
                  double order_tolerance, double floor) {
  for (size_t s = 0; s + 1 < sweep.elements.size(); ++s) {
    for (size_t mode = 0; mode < sweep.errors[s].size(); ++mode) {
      const double coarse = sweep.errors[s][mode], fine = sweep.errors[s + 1][mode];
      const double observed = std::log2(coarse / fine);
      std::printf("[ measured ] %s mode %zu: N=%d err %.3e -> N=%d err %.3e, order %.3f\n",
                  label.c_str(), mode + 1, sweep.elements[s], coarse, sweep.elements[s + 1], fine,
                  observed);
      if (fine <= floor) continue;
      EXPECT_GT(fine, 0.0) << label << " N=" << sweep.elements[s + 1] << " mode " << mode + 1;
      EXPECT_GT(coarse, fine) << label << " N=" << sweep.elements[s] << " mode " << mode + 1;
      if (s >= first_checked) {
        EXPECT_NEAR(observed, order, order_tolerance)
            << label << " N=" << sweep.elements[s] << " mode " << mode + 1;
      }
    }
  }
}

TEST(TimoshenkoBeam, BendingFrequencyErrorFallsAtSecondOrder) {
  for (double slenderness : {40.0, 5.0}) {
    const BeamProperties p = beam_of_length(slenderness * kHeight);
    const Plane plane = plane_xz();
    const std::vector<double> exact = exact_bending(p, plane, Support::kClampedFree, kModes);
    Sweep sweep;
    for (int n : sweep.elements) {
      const std::vector<double> fe = fe_bending(p, plane, Support::kClampedFree, n, kModes);
      std::vector<double> errors;
      for (int i = 0; i < kModes; ++i) errors.push_back(fe[i] / exact[i] - 1.0);
      sweep.errors.push_back(errors);
    }
    // From 24 -> 48 on: order 2 +- 0.1. The C4 h^4 contamination of the slender beam shifts the
    // observed order by ~ 2 C4 h^2 / (C2 ln 2) (0.07 at 24 -> 48, 0.02 at 48 -> 96, measured);
    // 1e-10 is ~100 x the rounding level of the inverted dense eigen-solve.
    const std::string label =
        std::string("clamped-free L/h=") + (slenderness > 10 ? "40" : "5") + " Timoshenko";
    expect_order(sweep, label, 2, 2.0, 0.1, 1e-10);
  }
}

// Clamped-free beam of the x-z plane assembled in the test from the element's plane matrices
// with Phi = 0 (no shear deformation, rotary inertia kept), n equal elements.
std::vector<double> rayleigh_beam_frequencies(const BeamProperties& p, int n, int count) {
  const double h = p.length / n;
  const double rho = p.material.density;
  const Eigen::Matrix4d ke = plane_stiffness(p.material.youngs_modulus * p.section.iy, 0.0, h);
  const Eigen::Matrix4d me = plane_mass(rho * p.section.area, rho * p.section.iy, 0.0, h);
  const int dofs = 2 * (n + 1);
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(dofs, dofs), m = Eigen::MatrixXd::Zero(dofs, dofs);
  for (int e = 0; e < n; ++e) {
    k.block<4, 4>(2 * e, 2 * e) += ke;
    m.block<4, 4>(2 * e, 2 * e) += me;
  }
  const Eigen::MatrixXd kc = k.bottomRightCorner(dofs - 2, dofs - 2);  // clamp node 0
  const Eigen::MatrixXd mc = m.bottomRightCorner(dofs - 2, dofs - 2);
  const testing::Modes modes = testing::solve_modes(kc, mc, 0.0);
  std::vector<double> omegas;
  for (int i = 0; i < count; ++i) omegas.push_back(std::sqrt(modes.eigenvalues(i)));
  return omegas;
}

TEST(TimoshenkoBeam, ShearRigidLimitConvergesAtFourthOrder) {
  // Reference: the exact solver with kappa G scaled by 1e8, i.e. a Rayleigh beam up to a
  // relative shear correction ~1e-8 * (shear correction of the real beam, < 1e-2 here) = 1e-10.
  const BeamProperties p = beam_of_length(40 * kHeight);
  TimoshenkoBeamData d = continuum(p, plane_xz());
  d.shear_modulus *= 1e8;
  const std::vector<double> exact =
      testing::exact_frequencies(d, EndCondition::kClamped, EndCondition::kFree, kModes);
  Sweep sweep;
  for (int n : sweep.elements) {
    const std::vector<double> fe = rayleigh_beam_frequencies(p, n, kModes);
    std::vector<double> errors;
    for (int i = 0; i < kModes; ++i) errors.push_back(fe[i] / exact[i] - 1.0);
    sweep.errors.push_back(errors);
  }
  // Order 4 +- 0.25 from 12 -> 24 on, for errors above 1e-9 (10 x the reference's own error).
  expect_order(sweep, "clamped-free L/h=40 Phi=0", 1, 4.0, 0.25, 1e-9);
}

TEST(TimoshenkoBeam, AxialFrequencyErrorFallsAtSecondOrder) {
  const BeamProperties p = beam_of_length(1.584);
  Sweep sweep;
  for (int n : sweep.elements) {
    const std::vector<double> fe = fe_single_component(p, 0, n, axial_omega_1(p));
    std::vector<double> errors;
    for (int i = 0; i < kModes; ++i) errors.push_back(fe[i] / ((i + 1) * axial_omega_1(p)) - 1.0);
    sweep.errors.push_back(errors);
  }
  // Order 2 +- 0.05 from 12 -> 24 on: the consistent linear bar's error is
  // (n pi h / L)^2 / 24 + O(h^4); at 6 elements modes 4 and 5 are pre-asymptotic.
  expect_order(sweep, "axial free-free", 1, 2.0, 0.05, 1e-10);
}

// ---------------------------------------------------------------------------------------------
// Frame invariance and decoupling: the full 3D spectrum of a skewed beam equals the union of
// the plane, axial and torsion sub-problems of the aligned beam.

TEST(TimoshenkoBeam, SkewedBeamSpectrumIsUnionOfDecoupledProblems) {
  const int n = 24;
  BeamProperties skewed = beam_of_length(1.584);
  skewed.direction = {0.3, -0.8, 0.5};
  skewed.orientation = {0.0, 0.4, 1.0};
  const BeamProperties aligned = beam_of_length(1.584);
  const double omega_ref = reference_omega(aligned, tube().iz);
  const double shift = std::pow(0.1 * omega_ref, 2);
  const core::StructuralModel model = build_beam(skewed, n);
  const std::vector<int> all = testing::select_dofs(n + 1, {0, 1, 2, 3, 4, 5});
  const std::vector<double> full = fe_frequencies(model, all, 6, 20, shift);

  std::vector<double> parts;
  for (const Plane& plane : {plane_xz(), plane_xy()}) {
    const auto w = fe_bending(aligned, plane, Support::kFreeFree, n, 20);
    parts.insert(parts.end(), w.begin(), w.end());
  }
  const core::StructuralModel straight = build_beam(aligned, n);
  for (int component : {0, 3}) {
    const auto w = fe_frequencies(straight, testing::select_dofs(n + 1, {component}), 1, 20, shift);
    parts.insert(parts.end(), w.begin(), w.end());
  }
  std::sort(parts.begin(), parts.end());
  for (int i = 0; i < 20; ++i) {
    // Same matrices up to the rounding of the rotation: 1e-9 relative.
    EXPECT_NEAR(full[i], parts[i], 1e-9 * parts[i]) << "mode " << i + 7;
  }
}

}  // namespace
}  // namespace mowersim::beam
