// TimoshenkoBeam FMU (48 elements) as a black box through the master's importer: the
// ModelExchange Jacobian from directional derivatives against the beam component built
// independently with the same parameters (components/beam, dense generalized eigen of K, M),
// parameters set by fmi2SetReal reaching the physics, and the port convention against M^-1 and
// closed-form statics.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "components/beam/builder.hpp"
#include "components/beam/section.hpp"
#include "tests/fmus/fmu_test_support.hpp"

namespace mowersim::testing {
namespace {

using import::Fmu;
using import::FmuInstance;

constexpr int kElements = 48;  // the default FMU
constexpr int kRigid = 6;
constexpr int kCompared = 10;  // elastic modes compared
constexpr double kG = 9.80665;  // m/s^2, the FMU's standard gravity
// Elastic frequencies, FMU vs component: the 1e-8 relative. Both sides are computed in
// double precision from the same formulas; the FMU's side passes through -M^-1 K and a
// non-symmetric eigen-solver; measured differences up to 6e-11 (first elastic mode).
constexpr double kFrequencyTolerance = 1e-8;
// A rigid-body eigenvalue of -M^-1 K counts as zero when it is below this fraction of the first
// elastic one (omega^2 in (rad/s)^2): 1e-6 of omega_1^2 is a frequency 1e-3 of the first
// elastic frequency. Rounding puts the rigid ones at ~1e-12 of omega_1^2.
constexpr double kZeroFraction = 1e-6;
// Port and static checks: accelerations relative to the largest acceleration the load alone
// gives (m/s^2 or rad/s^2 against the same unit); rounding of M^-1 and K q.
constexpr double kAccelerationTolerance = 1e-9;

// Port name of node i: "n<i>".
std::string node(int i) {
  std::string name("n");
  name += std::to_string(i);
  return name;
}

// The FMU's parameters, SI units.
struct BeamParameters {
  double length = 1.584, width = 0.040, height = 0.080, wall_thickness = 0.003;
  double youngs_modulus = 2.1e11, poissons_ratio = 0.29, density = 7850.0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  Eigen::Vector3d orientation = Eigen::Vector3d::UnitZ();
};

// The 30 x 50 x 2.5 mm aluminium tube of 1.2 m along global y, started off the origin.
BeamParameters other_beam() {
  BeamParameters p;
  p.length = 1.2;
  p.width = 0.030;
  p.height = 0.050;
  p.wall_thickness = 0.0025;
  p.youngs_modulus = 70e9;
  p.poissons_ratio = 0.33;
  p.density = 2700.0;
  p.start = Eigen::Vector3d(0.8, -0.3, 0.32);
  p.axis = Eigen::Vector3d::UnitY();
  return p;
}

// The independent reference: the component's own builder with the same parameters.
core::StructuralModel reference_model(const BeamParameters& p) {
  beam::BeamProperties b;
  b.start = p.start;
  b.direction = p.axis;
  b.orientation = p.orientation;
  b.length = p.length;
  b.material = {p.youngs_modulus, p.poissons_ratio, p.density};
  b.section = beam::RectangularTube(p.width, p.height, p.wall_thickness).properties(p.poissons_ratio);
  return beam::build_beam(b, kElements);
}

// Instantiates, sets the parameters (gravity off unless asked) and initializes.
void initialize_beam(FmuInstance& f, const BeamParameters& p, bool gravity = false) {
  f.setup_experiment();
  f.enter_initialization_mode();
  f.set_real("length", p.length);
  f.set_real("width", p.width);
  f.set_real("height", p.height);
  f.set_real("wall_thickness", p.wall_thickness);
  f.set_real("youngs_modulus", p.youngs_modulus);
  f.set_real("poissons_ratio", p.poissons_ratio);
  f.set_real("density", p.density);
  static const char* kAxis[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    f.set_real(std::string("start_") + kAxis[i], p.start(i));
    f.set_real(std::string("axis_") + kAxis[i], p.axis(i));
    f.set_real(std::string("orientation_") + kAxis[i], p.orientation(i));
  }
  f.set_boolean("gravity", gravity);
  f.exit_initialization_mode();
}


// Eigenvalues lambda = omega^2 of the generalized problem K phi = lambda M phi, ascending.
Eigen::VectorXd reference_omega2(const core::StructuralModel& m) {
  const Eigen::MatrixXd k(m.stiffness), mass(m.mass);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> s(k, mass, Eigen::EigenvaluesOnly);
  return s.eigenvalues();
}

struct FmuSpectrum {
  Eigen::VectorXd omega2;  // -eigenvalues of d der(v) / d q, ascending
  double max_imaginary = 0.0;
  double structure_error = 0.0;  // max |J_qq|, |J_qv - I|, |J_vv| (no damping)
};

// The FMU's ME state Jacobian from directional derivatives. Undamped, its blocks are
// [0 I; A 0] with A = -M^-1 K, and its eigenvalues are +-sqrt(eigenvalues of A): the spectrum
// is read from A.
FmuSpectrum fmu_spectrum(FmuInstance& me, const std::vector<std::string>& dofs) {
  const auto& md = me.fmu().description();
  const Roles all = roles_of(md);
  const Roles states{all.states, all.derivatives, {}, {}};
  const Eigen::MatrixXd j = jacobian_from_fmu(me, states);
  const StateIndex s = state_index(md, all, dofs);
  const int n = static_cast<int>(dofs.size());
  Eigen::MatrixXd a(n, n);
  FmuSpectrum out;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      a(r, c) = j(s.v[r], s.q[c]);
      out.structure_error = std::max({out.structure_error, std::abs(j(s.q[r], s.q[c])),
                                      std::abs(j(s.q[r], s.v[c]) - (r == c ? 1.0 : 0.0)),
                                      std::abs(j(s.v[r], s.v[c]))});
    }
  }
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
  out.omega2.resize(n);
  for (int i = 0; i < n; ++i) {
    out.omega2(i) = -ev(i).real();
    out.max_imaginary = std::max(out.max_imaginary, std::abs(ev(i).imag()));
  }
  std::sort(out.omega2.data(), out.omega2.data() + n);
  return out;
}

// The claim of issue 3: six rigid-body zeros and the component's elastic frequencies.
void expect_same_spectrum(const FmuSpectrum& fmu, const Eigen::VectorXd& reference) {
  EXPECT_EQ(fmu.structure_error, 0.0) << "J must be [0 I; A 0] without damping";
  const double omega2_1 = reference(kRigid);
  // Real spectrum: -M^-1 K is similar to a symmetric matrix.
  EXPECT_LT(fmu.max_imaginary, kZeroFraction * omega2_1);
  int zeros = 0;
  for (int i = 0; i < fmu.omega2.size(); ++i) zeros += std::abs(fmu.omega2(i)) < kZeroFraction * omega2_1;
  EXPECT_EQ(zeros, kRigid);
  for (int i = kRigid; i < kRigid + kCompared; ++i) {
    const double f_fmu = std::sqrt(fmu.omega2(i)) / (2 * M_PI);
    const double f_ref = std::sqrt(reference(i)) / (2 * M_PI);
    EXPECT_NEAR(f_fmu / f_ref - 1.0, 0.0, kFrequencyTolerance)
        << "elastic mode " << i - kRigid + 1 << ": FMU " << f_fmu << " Hz, component " << f_ref
        << " Hz";
  }
}

TEST(TimoshenkoBeamFmu, JacobianHasSixRigidZerosAndTheComponentsElasticFrequencies) {
  const Fmu fmu(fmu_path("TimoshenkoBeam"));
  FmuInstance me(fmu, "modes", fmi2ModelExchange);
  const BeamParameters p;
  initialize_beam(me, p);
  me.enter_continuous_time_mode();
  const core::StructuralModel ref = reference_model(p);
  ASSERT_EQ(me.num_states(), 2 * ref.num_dofs());
  const Eigen::VectorXd omega2 = reference_omega2(ref);
  expect_same_spectrum(fmu_spectrum(me, ref.dof_names), omega2);
  // The reference is the default longeron of docs/fmus.md: 40 x 80 x 3 mm, 1.584 m.
  EXPECT_GT(std::sqrt(omega2(kRigid)) / (2 * M_PI), 50.0);
}

TEST(TimoshenkoBeamFmu, SectionLengthMaterialAndAxisSetByFmi2SetRealReachThePhysics) {
  const Fmu fmu(fmu_path("TimoshenkoBeam"));
  FmuInstance me(fmu, "other", fmi2ModelExchange);
  const BeamParameters p = other_beam();
  initialize_beam(me, p);
  me.enter_continuous_time_mode();
  const core::StructuralModel ref = reference_model(p);
  const Eigen::VectorXd omega2 = reference_omega2(ref);
  expect_same_spectrum(fmu_spectrum(me, ref.dof_names), omega2);
  // Not the default beam's spectrum: the parameters changed the physics.
  const Eigen::VectorXd default_omega2 = reference_omega2(reference_model(BeamParameters{}));
  EXPECT_GT(std::abs(omega2(kRigid) / default_omega2(kRigid) - 1.0), 0.1);
  // Ports along the new axis: n<i> at start + i L / N * axis.
  for (int i : {0, 17, kElements}) {
    const std::string n = node(i);
    const Eigen::Vector3d expected = p.start + p.length * i / kElements * p.axis;
    EXPECT_NEAR(me.get_real(n + ".x0"), expected.x(), 1e-15);
    EXPECT_NEAR(me.get_real(n + ".y0"), expected.y(), 1e-15);
    EXPECT_NEAR(me.get_real(n + ".z0"), expected.z(), 1e-15);
  }
}

// der(v) for the given inputs (port name -> wrench [f; m]) at the current states.
std::vector<double> derivatives_with_wrenches(FmuInstance& me,
                                              const std::map<std::string, Eigen::Matrix<double, 6, 1>>& w) {
  static const char* kInput[] = {"fx", "fy", "fz", "mx", "my", "mz"};
  for (const auto& [port, wrench] : w) {
    for (int d = 0; d < 6; ++d) me.set_real(port + "." + kInput[d], wrench(d));
  }
  return me.derivatives();
}

TEST(TimoshenkoBeamFmu, PortWrenchAcceleratesTheBeamByMassInverse) {
  const Fmu fmu(fmu_path("TimoshenkoBeam"));
  FmuInstance me(fmu, "port", fmi2ModelExchange);
  const BeamParameters p = other_beam();
  initialize_beam(me, p);
  me.enter_continuous_time_mode();
  const core::StructuralModel ref = reference_model(p);
  const auto& md = fmu.description();
  const StateIndex s = state_index(md, roles_of(md), ref.dof_names);
  // A force and a moment at the free end n48, states at rest: M der(v) = T^T w, der(q) = 0.
  Eigen::Matrix<double, 6, 1> wrench;
  wrench << 120.0, -35.0, 250.0, 4.0, -7.5, 11.0;  // N, N.m
  const std::vector<double> dx = derivatives_with_wrenches(me, {{node(kElements), wrench}});
  Eigen::VectorXd f = Eigen::VectorXd::Zero(ref.num_dofs());
  f.segment<6>(6 * kElements) = wrench;
  const Eigen::VectorXd expected = Eigen::SimplicialLDLT<core::SparseMatrix>(ref.mass).solve(f);
  const double scale = expected.cwiseAbs().maxCoeff();
  for (int i = 0; i < ref.num_dofs(); ++i) {
    EXPECT_EQ(dx[s.q[i]], 0.0) << ref.dof_names[i];
    EXPECT_NEAR(dx[s.v[i]], expected(i), kAccelerationTolerance * scale) << ref.dof_names[i];
  }
}

// Closed-form statics through the ports: opposite end forces along the axis and opposite end
// torques hold the beam in the exact static solution of a uniform bar and shaft,
// u(s) = F s / (E A) and theta(s) = T s / (G J), with the section constants by hand
// (A: outer minus inner rectangle; J: Bredt-Batho, 4 Am^2 t / pm on the wall midline); then
// every acceleration vanishes. The element is exact for end loads, so any error is the FMU's.
TEST(TimoshenkoBeamFmu, EndForcesAndTorquesHoldTheClosedFormStaticSolution) {
  const Fmu fmu(fmu_path("TimoshenkoBeam"));
  FmuInstance me(fmu, "static", fmi2ModelExchange);
  const BeamParameters p = other_beam();
  initialize_beam(me, p);
  me.enter_continuous_time_mode();
  const double b = p.width, h = p.height, t = p.wall_thickness;
  const double area = b * h - (b - 2 * t) * (h - 2 * t);
  const double am = (b - t) * (h - t), pm = 2 * (b - t) + 2 * (h - t);
  const double torsion_constant = 4 * am * am * t / pm;
  const double shear_modulus = p.youngs_modulus / (2 * (1 + p.poissons_ratio));
  const double force = 5e3, torque = 80.0;  // N, N.m
  const core::StructuralModel ref = reference_model(p);
  const auto& md = fmu.description();
  const Roles r = roles_of(md);
  const StateIndex s = state_index(md, r, ref.dof_names);
  std::vector<double> x(r.states.size(), 0.0);
  for (int i = 0; i <= kElements; ++i) {
    const double along = p.length * i / kElements;  // m from n0
    const Eigen::Vector3d u = p.axis * force * along / (p.youngs_modulus * area);
    const Eigen::Vector3d theta = p.axis * torque * along / (shear_modulus * torsion_constant);
    for (int d = 0; d < 3; ++d) {
      x[s.q[6 * i + d]] = u(d);
      x[s.q[6 * i + 3 + d]] = theta(d);
    }
  }
  me.set_states(x);
  Eigen::Matrix<double, 6, 1> end;
  end << force * p.axis, torque * p.axis;
  const std::vector<double> dx =
      derivatives_with_wrenches(me, {{"n0", -end}, {node(kElements), end}});
  // The load alone (states at rest) gives accelerations of this size.
  Eigen::VectorXd f = Eigen::VectorXd::Zero(ref.num_dofs());
  f.segment<6>(0) = -end;
  f.segment<6>(6 * kElements) = end;
  const double scale =
      Eigen::SimplicialLDLT<core::SparseMatrix>(ref.mass).solve(f).cwiseAbs().maxCoeff();
  for (int i = 0; i < ref.num_dofs(); ++i) {
    EXPECT_NEAR(dx[s.v[i]], 0.0, kAccelerationTolerance * scale) << ref.dof_names[i];
  }
  // The outputs are the states: the free end stretched and twisted by the closed form.
  const std::string n = node(kElements);
  EXPECT_NEAR(me.get_real(n + ".y"), force * p.length / (p.youngs_modulus * area), 1e-15);
  EXPECT_NEAR(me.get_real(n + ".ry"), torque * p.length / (shear_modulus * torsion_constant), 1e-15);
}

// Gravity: f = -g M e_z, so every node accelerates by exactly -g along z and nothing else
// (M^-1 M e_z = e_z, whatever M is).
TEST(TimoshenkoBeamFmu, GravityAcceleratesEveryNodeByMinusGAlongZ) {
  const Fmu fmu(fmu_path("TimoshenkoBeam"));
  FmuInstance me(fmu, "gravity", fmi2ModelExchange);
  const BeamParameters p = other_beam();
  initialize_beam(me, p, /*gravity=*/true);
  me.enter_continuous_time_mode();
  const core::StructuralModel ref = reference_model(p);
  const auto& md = fmu.description();
  const StateIndex s = state_index(md, roles_of(md), ref.dof_names);
  const std::vector<double> dx = me.derivatives();
  for (int i = 0; i < ref.num_dofs(); ++i) {
    EXPECT_NEAR(dx[s.v[i]], i % 6 == 2 ? -kG : 0.0, kAccelerationTolerance * kG) << ref.dof_names[i];
  }
}

}  // namespace
}  // namespace mowersim::testing
