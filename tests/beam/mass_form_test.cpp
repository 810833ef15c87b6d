// Accuracy cost of the lumped (block-diagonal) mass against the consistent mass and the exact
// Timoshenko solution: frequencies of free-free and pinned-pinned beams at 48 and 96 elements,
// and the static deflection under self-weight.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "components/beam/builder.hpp"
#include "components/beam/section.hpp"
#include "tests/beam/modal_support.hpp"
#include "tests/beam/timoshenko_exact.hpp"

namespace mowersim::beam {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.80665;  // m/s^2

// The MTR 122 longeron (vehicles/mtr122/mtr122.ssv): steel tube 40 x 60 x 3 mm, 1.58 m.
BeamProperties longeron(MassForm form) {
  BeamProperties p;
  p.length = 1.58;
  p.material = {210e9, 0.29, 7850.0};
  p.section = RectangularTube(0.040, 0.060, 0.003).properties(0.29);
  p.mass_form = form;
  return p;
}

enum class Support { kFreeFree, kPinnedPinned };

// All flexible circular frequencies (rad/s, ascending) of the full 3D beam. Free-free: the six
// rigid modes are dropped. Pinned-pinned: ux uy uz fixed at both ends and rx at node 0 (no
// rigid motion left).
std::vector<double> frequencies(const BeamProperties& p, int num_elements, Support support) {
  const core::StructuralModel model = build_beam(p, num_elements);
  std::vector<std::pair<int, int>> removed;
  if (support == Support::kPinnedPinned) {
    removed = {{0, 0},           {0, 1}, {0, 2}, {0, 3}, {num_elements, 0}, {num_elements, 1},
               {num_elements, 2}};
  }
  const std::vector<int> dofs = testing::select_dofs(num_elements + 1, {0, 1, 2, 3, 4, 5}, removed);
  const Eigen::MatrixXd k = testing::restrict_to(model.stiffness, dofs);
  const Eigen::MatrixXd m = testing::restrict_to(model.mass, dofs);
  // Shift (rad/s)^2: about (2 pi 10 Hz)^2, below every flexible mode, needed for free-free.
  const testing::Modes modes = testing::solve_modes(k, m, 4e3);
  const int rigid = support == Support::kFreeFree ? 6 : 0;
  std::vector<double> omegas;
  for (int i = rigid; i < modes.eigenvalues.size(); ++i) {
    omegas.push_back(std::sqrt(modes.eigenvalues(i)));
  }
  return omegas;
}

const char* name(Support s) { return s == Support::kFreeFree ? "free-free" : "pinned-pinned"; }

// Relative change lumped / consistent - 1 of every flexible frequency below 1 kHz, printed as
// the measured cost reported in docs/beam.md.
std::vector<double> lumping_change(Support support, int n) {
  const std::vector<double> consistent = frequencies(longeron(MassForm::kConsistent), n, support);
  const std::vector<double> lumped = frequencies(longeron(MassForm::kLumped), n, support);
  std::vector<double> change;
  for (std::size_t i = 0; i < consistent.size() && consistent[i] < 2 * kPi * 1000.0; ++i) {
    change.push_back(lumped[i] / consistent[i] - 1.0);
    std::printf("[ measured ] %s N=%d mode %zu: consistent %.4f Hz, lumped %.4f Hz, %+.3e\n",
                name(support), n, i + 1, consistent[i] / (2 * kPi), lumped[i] / (2 * kPi),
                change.back());
  }
  return change;
}

// Pinned-pinned longeron: its two modes below 100 Hz (vertical and lateral bending 1, 51.6 and
// 71.3 Hz) move by -3.0e-6 and -3.1e-6 at 48 elements. Bound 1e-5: well inside the 0.1 % the
// vehicle's modes may move, and tight enough to catch a wrong rotary inertia (dropping rho I
// changes them by ~1e-4).
TEST(LumpedMass, PinnedBeamFrequenciesBelow100HzChangeLessThan1e5) {
  for (int n : {48, 96}) {
    const std::vector<double> change = lumping_change(Support::kPinnedPinned, n);
    ASSERT_GE(change.size(), 2u);
    EXPECT_LT(std::abs(change[0]), 1e-5) << n << " elements";
    EXPECT_LT(std::abs(change[1]), 1e-5) << n << " elements";
  }
}

// Lumping lowers every frequency, by an amount that falls at second order in the element
// length (the O(h^2) error of the lumped mass): halving h divides the change by 4 (3.5..4.5
// allowed; measured 3.99-4.02 for the bending and torsion modes). The free-free longeron
// has no mode below 100 Hz; its first (lateral bending, 116.6 Hz) moves by -1.3e-3 at 48
// elements, the free ends' lumped half-element masses costing more than pinned ends.
TEST(LumpedMass, FrequencyChangeIsNegativeAndFallsAtSecondOrder) {
  for (Support support : {Support::kFreeFree, Support::kPinnedPinned}) {
    const std::vector<double> coarse = lumping_change(support, 48);
    const std::vector<double> fine = lumping_change(support, 96);
    ASSERT_GE(coarse.size(), 6u);
    for (std::size_t i = 0; i < coarse.size(); ++i) {
      EXPECT_LT(coarse[i], 0.0) << name(support) << " mode " << i + 1;
      EXPECT_LT(std::abs(coarse[i]), 5e-3) << name(support) << " mode " << i + 1;
      if (std::abs(fine[i]) > 1e-6) {  // above the dense solver's rounding of the ratio
        const double ratio = coarse[i] / fine[i];
        EXPECT_GT(ratio, 3.5) << name(support) << " mode " << i + 1;
        EXPECT_LT(ratio, 4.5) << name(support) << " mode " << i + 1;
      }
    }
  }
}

// Static sag of the pinned longeron under its own weight, at mid-span: stiffness is the same
// for both forms, only the gravity load -g M e_z changes (no end moments when lumped).
// Point loads at nodes (the joints) give identical deflections for both forms.
// Closed form, uniform load q = rho A g on a simply supported Timoshenko beam:
//   w = 5 q L^4 / (384 E I) + q L^2 / (8 kappa G A).
TEST(LumpedMass, SelfWeightSagMatchesClosedForm) {
  for (MassForm form : {MassForm::kConsistent, MassForm::kLumped}) {
    for (int n : {48, 96}) {
      const BeamProperties p = longeron(form);
      const core::StructuralModel model = build_beam(p, n);
      const std::vector<int> dofs = testing::select_dofs(
          n + 1, {0, 1, 2, 3, 4, 5}, {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {n, 0}, {n, 1}, {n, 2}});
      Eigen::VectorXd e_z = Eigen::VectorXd::Zero(model.num_dofs());
      for (int i = 0; i <= n; ++i) e_z[6 * i + 2] = 1.0;
      const Eigen::VectorXd f_all = -kGravity * (model.mass * e_z);
      Eigen::VectorXd f(dofs.size());
      for (std::size_t i = 0; i < dofs.size(); ++i) f[i] = f_all[dofs[i]];
      const Eigen::VectorXd u = testing::restrict_to(model.stiffness, dofs).ldlt().solve(f);
      const int mid =
          static_cast<int>(std::find(dofs.begin(), dofs.end(), 6 * (n / 2) + 2) - dofs.begin());
      const double q = p.material.density * p.section.area * kGravity;
      const double l = p.length;
      const double g = p.material.shear_modulus();
      const double exact =
          5 * q * std::pow(l, 4) / (384 * p.material.youngs_modulus * p.section.iy) +
          q * l * l / (8 * p.section.shear_coefficient_z * g * p.section.area);
      const double error = -u[mid] / exact - 1.0;
      std::printf("[ measured ] %s N=%d: sag %.6e m, closed form %.6e m, error %+.3e\n",
                  form == MassForm::kLumped ? "lumped" : "consistent", n, -u[mid], exact, error);
      // Consistent load: nodally exact for this element (1e-9: rounding of the solve).
      // Lumped load: it lacks the consistent vector's end moments -+ q h^2 / 12 on the pinned
      // ends' free rotations, an O(h^2) error: measured -3.44e-4 at 48 elements and
      // -8.61e-5 at 96, bound (h / 0.033 m)^2 4e-4.
      const double h = p.length / n;
      const double bound = form == MassForm::kLumped ? 4e-4 * std::pow(h / 0.033, 2) : 1e-9;
      EXPECT_LT(std::abs(error), bound);
    }
  }
}
}  // namespace
}  // namespace mowersim::beam
