// Analytic FRF H = C (jw E - A)^-1 B of linearized assemblies against closed forms: a tire on
// the ground (one vertical DOF: receptance peak 1 / (2 zeta k), -90 degrees at resonance) and
// a body on a bushing on that tire (two vertical DOF: the inverse of the 2 x 2 dynamic
// stiffness).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "components/rigid_body/rigid_body.hpp"
#include "components/shaker/shaker.hpp"
#include "components/tire/tire.hpp"
#include "master/analysis/frf.hpp"
#include "master/analysis/krylov_frf.hpp"
#include "master/coupling/model_subsystem.hpp"
#include "master/coupling/statics.hpp"

namespace mowersim::analysis {
namespace {

using coupling::Assembly;
using coupling::ModelSubsystem;
using Complex = std::complex<double>;

system::ParameterValue real(const std::string& name, double v) {
  system::ParameterValue p;
  p.name = name;
  p.real = v;
  return p;
}

// A rear tire: 10.5 kg, 2.5e5 N/m, 10 % of its critical damping, hub 0.254 m up.
constexpr double kM1 = 10.5, kK1 = 2.5e5, kZeta = 0.10, kHubZ = 0.254;
const double kC1 = 2 * kZeta * std::sqrt(kK1 * kM1);

std::unique_ptr<coupling::Subsystem> tire() {
  return std::make_unique<ModelSubsystem>(
      "tire", std::make_unique<tire::Tire>(),
      std::vector<system::ParameterValue>{real("wheel_mass", kM1), real("radial_stiffness", kK1),
                                          real("damping_ratio", kZeta), real("hub_z", kHubZ)},
      true);
}

system::ProbeSpec probe(const std::string& name, const std::string& component,
                        const std::string& port) {
  system::ProbeSpec p;
  p.name = name;
  p.at.component = component;
  p.at.port = port;
  return p;
}

int state(const Assembly& a, const std::string& name) {
  const auto& n = a.state_names();
  const auto it = std::find(n.begin(), n.end(), name);
  if (it == n.end()) throw std::runtime_error("no state " + name);
  return static_cast<int>(it - n.begin());
}

// Statics from a guess with the tire in contact (from the undeformed tire, z = 0, the contact
// has no stiffness yet and Newton cannot start), then the descriptor there.
coupling::Descriptor linearized(Assembly& a, double tire_z_guess) {
  Eigen::VectorXd guess = a.start_states();
  guess[state(a, "tire.z")] = tire_z_guess;
  const coupling::StaticEquilibrium eq = solve_static_equilibrium(a, guess);
  return coupling::linearize(a, 0.0, eq.x, eq.lambda);
}

// Every solver must give the closed forms (the Krylov basis spans these small state spaces).
constexpr FrfSolver kSolvers[] = {FrfSolver::sparse_lu, FrfSolver::hessenberg, FrfSolver::krylov};
const char* solver_name(FrfSolver s) {
  return s == FrfSolver::sparse_lu ? "sparse_lu" : s == FrfSolver::hessenberg ? "hessenberg" : "krylov";
}

// The LU of a few dozen unknowns loses a few digits at most: 1e-10 relative to |H|.
constexpr double kRelative = 1e-10;

TEST(AnalyticFrf, TireOnTheGroundIsTheSingleDofClosedFormWithPeakOneOverTwoZetaK) {
  std::vector<std::unique_ptr<coupling::Subsystem>> subs;
  subs.push_back(tire());
  Assembly a(std::move(subs), {}, {probe("P1", "tire", "hub")});
  const coupling::Descriptor d = linearized(a, -kM1 * 9.80665 / kK1);
  const double fn = std::sqrt(kK1 / kM1) / (2 * std::numbers::pi);
  std::vector<double> lines = frequency_lines(1.0, 50.0, 197);
  lines.push_back(fn);
  for (const FrfSolver solver : kSolvers) {
    SCOPED_TRACE(solver_name(solver));
    const FrfSet r = analytic_frf(d, lines, FrfQuantity::receptance, solver);
    const FrfSet v = analytic_frf(d, lines, FrfQuantity::mobility, solver);
    const FrfSet acc = analytic_frf(d, lines, FrfQuantity::accelerance, solver);
    ASSERT_EQ(r.h.size(), lines.size());
    EXPECT_EQ(r.input_names, (std::vector<std::string>{"P1.force"}));
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const double w = 2 * std::numbers::pi * lines[i];
      const Complex h = 1.0 / Complex(kK1 - kM1 * w * w, kC1 * w);
      ASSERT_EQ(r.h[i].rows(), 1);
      EXPECT_NEAR(std::abs(r.h[i](0, 0) - h), 0.0, kRelative * std::abs(h)) << lines[i];
      EXPECT_NEAR(std::abs(v.h[i](0, 0) - Complex(0, w) * h), 0.0, kRelative * w * std::abs(h));
      EXPECT_NEAR(std::abs(acc.h[i](0, 0) + w * w * h), 0.0, kRelative * w * w * std::abs(h));
    }
    // At resonance: |H| = 1 / (c wn) = 1 / (2 zeta k), phase -90 degrees.
    const Complex peak = r.h.back()(0, 0);
    EXPECT_NEAR(std::abs(peak), 1.0 / (2 * kZeta * kK1), kRelative / (2 * kZeta * kK1));
    EXPECT_NEAR(std::arg(peak) * 180 / std::numbers::pi, -90.0, 1e-8);
    // And it is the largest receptance of the sweep's lines (the maximum of |H| of a 10 % damped
    // oscillator is at wn sqrt(1 - 2 zeta^2), 1 % below: within a 0.25 Hz line of fn).
    double largest = 0.0;
    for (std::size_t i = 0; i + 1 < lines.size(); ++i)
      largest = std::max(largest, std::abs(r.h[i](0, 0)));
    EXPECT_LT(largest, std::abs(peak) * 1.006);
  }
}

TEST(AnalyticFrf, BodyOnABushingOnATireIsTheInverseTwoDofDynamicStiffness) {
  constexpr double kM2 = 40.0, kK2 = 6.0e4, kC2 = 300.0;  // kg, N/m, N s/m
  std::vector<std::unique_ptr<coupling::Subsystem>> subs;
  subs.push_back(tire());
  subs.push_back(std::make_unique<ModelSubsystem>(
      "body", std::make_unique<rigid_body::RigidBody>(),
      std::vector<system::ParameterValue>{real("mass", kM2), real("cog_z", kHubZ),
                                          real("p1_z", kHubZ), real("ixx", 2.0), real("iyy", 2.0),
                                          real("izz", 2.0)},
      true));
  system::JointSpec bushing;
  bushing.name = "mount";
  bushing.type = system::JointType::bushing;
  bushing.a = {"tire", "hub"};
  bushing.b = {"body", "p1"};
  // Every direction sprung (the body has no other support); vertical: k2, c2.
  bushing.stiffness.diagonal() << kK2, kK2, kK2, 1e3, 1e3, 1e3;
  bushing.damping.diagonal() << kC2, kC2, kC2, 1.0, 1.0, 1.0;
  Assembly a(std::move(subs), {bushing}, {probe("P1", "tire", "hub"), probe("P2", "body", "p1")});
  const coupling::Descriptor d = linearized(a, -(kM1 + kM2) * 9.80665 / kK1);
  const std::vector<double> lines = frequency_lines(0.5, 50.0, 100);
  for (const FrfSolver solver : kSolvers) {
    SCOPED_TRACE(solver_name(solver));
    const FrfSet r = analytic_frf(d, lines, FrfQuantity::receptance, solver);
    ASSERT_EQ(r.h.front().rows(), 2);
    ASSERT_EQ(r.h.front().cols(), 2);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const double w = 2 * std::numbers::pi * lines[i];
      const Complex jw(0.0, w);
      Eigen::Matrix2cd z;
      z << kK1 + kK2 - kM1 * w * w + jw * (kC1 + kC2), -(kK2 + jw * kC2), -(kK2 + jw * kC2),
          kK2 - kM2 * w * w + jw * kC2;
      const Eigen::Matrix2cd h = z.inverse();
      EXPECT_LT((r.h[i] - h).norm(), kRelative * h.norm()) << lines[i] << " Hz";
    }
  }
}

TEST(AnalyticFrf, ShakerArmatureOnAStingerAddsItsMassStiffnessAndDampingAtTheDrivingPoint) {
  // A shaker 0.1 m below the hub, pushing up through a rod joint (the stinger): the armature
  // (m_a on k_a, c_a to the ground) moves with the hub, so the driving-point receptance is the
  // single-DOF closed form with m1 + m_a, k1 + k_a, c1 + c_a.
  constexpr double kMa = 1.5, kKa = 2.0e4, kCa = 40.0;
  std::vector<std::unique_ptr<coupling::Subsystem>> subs;
  subs.push_back(tire());
  subs.push_back(std::make_unique<ModelSubsystem>(
      "shaker", std::make_unique<shaker::Shaker>(),
      std::vector<system::ParameterValue>{
          real("armature_mass", kMa), real("suspension_stiffness", kKa),
          real("suspension_damping", kCa), real("armature_z", kHubZ - 0.1)}));
  system::JointSpec stinger;
  stinger.name = "stinger";
  stinger.type = system::JointType::rod;
  stinger.a = {"tire", "hub"};
  stinger.b = {"shaker", "armature"};
  Assembly a(std::move(subs), {stinger}, {probe("P1", "tire", "hub")});
  // The stinger carries no static load (the suspension is centred at s = 0): the tire alone
  // holds its weight, and the shaker's spring is pulled by the same static sag.
  const coupling::Descriptor d = linearized(a, -kM1 * 9.80665 / (kK1 + kKa));
  const std::vector<double> lines = frequency_lines(1.0, 50.0, 50);
  for (const FrfSolver solver : kSolvers) {
    SCOPED_TRACE(solver_name(solver));
    const FrfSet r = analytic_frf(d, lines, FrfQuantity::receptance, solver);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const double w = 2 * std::numbers::pi * lines[i];
      const Complex h = 1.0 / Complex(kK1 + kKa - (kM1 + kMa) * w * w, (kC1 + kCa) * w);
      EXPECT_NEAR(std::abs(r.h[i](0, 0) - h), 0.0, kRelative * std::abs(h)) << lines[i];
    }
  }
}

TEST(AnalyticFrf, UndampedPoleAndBadLinesAreRefusedByName) {
  std::vector<std::unique_ptr<coupling::Subsystem>> subs;
  subs.push_back(tire());
  Assembly a(std::move(subs), {}, {probe("P1", "tire", "hub")});
  const coupling::Descriptor d = linearized(a, -kM1 * 9.80665 / kK1);
  // 0 Hz: the tire's free longitudinal, tilt and spin DOF make jw E - A singular.
  try {
    analytic_frf(d, {0.0});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("jw E - A is singular at 0 Hz"));
  }
  // The Krylov basis holds only what the input excites: the vertical force does not reach the
  // free DOF, and its 0 Hz line is the static compliance 1 / k. A longitudinal force does, and
  // its 0 Hz line is refused.
  const FrfSet vertical = analytic_frf(d, {0.0, 1.0}, FrfQuantity::receptance, FrfSolver::krylov);
  EXPECT_NEAR(std::abs(vertical.h[0](0, 0) - 1.0 / kK1), 0.0, kRelative / kK1);
  std::vector<std::unique_ptr<coupling::Subsystem>> free_subs;
  free_subs.push_back(tire());
  system::ProbeSpec along_x = probe("P1", "tire", "hub");
  along_x.direction = Eigen::Vector3d::UnitX();
  Assembly free_a(std::move(free_subs), {}, {along_x});
  const coupling::Descriptor free_d = linearized(free_a, -kM1 * 9.80665 / kK1);
  // Away from 0 Hz the free direction's response is finite: its Jordan block (x' = v, v' = F/m)
  // makes the reduced eigenvectors parallel, and the lines come from the Hessenberg form.
  KrylovReport report;
  const std::vector<double> away = {0.5, 1.0, 2.0};
  const FrfSet free_k = krylov_frf(free_d, away, FrfQuantity::receptance, {}, &report);
  const FrfSet free_e = analytic_frf(free_d, away, FrfQuantity::receptance, FrfSolver::sparse_lu);
  EXPECT_FALSE(report.modal);
  for (std::size_t i = 0; i < away.size(); ++i) {
    EXPECT_NEAR(std::abs(free_k.h[i](0, 0) - free_e.h[i](0, 0)), 0.0,
                kRelative * std::abs(free_e.h[i](0, 0)))
        << away[i];
  }
  try {
    analytic_frf(free_d, {0.0, 1.0}, FrfQuantity::receptance, FrfSolver::krylov);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("jw E - A is singular at 0 Hz"));
  }
  EXPECT_THROW(analytic_frf(d, {-1.0}), std::invalid_argument);
  EXPECT_THROW(frequency_lines(5.0, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(frf_quantity("inertance"), std::invalid_argument);
}

}  // namespace
}  // namespace mowersim::analysis
