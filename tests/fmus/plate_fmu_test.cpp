// CraigBamptonPlate FMU as a black box through the master's importer: its ModelExchange
// Jacobian (directional derivatives) against the reduced matrices read directly from the FMU's
// unpacked resources with plate::read_resource, its 20 region ports, the plate's mass, and
// resource_path pointing to corrupt, other-sized and modified resources.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "components/plate/resource.hpp"
#include "master/import/temp_dir.hpp"
#include "tests/fmus/fmu_test_support.hpp"

namespace mowersim::testing {
namespace {

using import::Fmu;
using import::FmuInstance;
using ::testing::HasSubstr;

constexpr int kRigid = 6;
constexpr int kCompared = 10;      // elastic modes compared
constexpr int kInterfaceNodes = 20;  // 16 weld + 4 bolt regions (docs/plate.md)
constexpr int kModes = 30;           // retained fixed-interface modes of the default resource
constexpr double kG = 9.80665;       // m/s^2, the FMU's standard gravity
// FMU vs resource elastic frequencies: 1e-8 relative (measured up to 5e-11, mode 1).
constexpr double kFrequencyTolerance = 1e-8;
// A rigid-body eigenvalue of -M^-1 K counts as zero below this fraction of the first elastic
// omega^2: a frequency under 1e-3 of the first elastic frequency.
constexpr double kZeroFraction = 1e-6;
// Craig-Bampton with 30 modes vs the full 7176-DOF FE model, first 10 elastic modes: the
// issue's 0.5 %; docs/plate.md measures 0.15 % and prints the full-FE values to 0.01 Hz.
constexpr double kReductionTolerance = 5e-3;
// Accelerations relative to the largest one the load gives; rounding of M^-1.
constexpr double kAccelerationTolerance = 1e-9;

// docs/plate.md, "MTR 122 plate": 0.72 x 0.64 m, 4 mm steel (7850 kg/m^3), a 120 x 120 mm
// opening (resolved exactly by the 20 mm mesh). Mass rho t (A - A_opening) = 14.017 kg.
constexpr double kPlateMass = 7850.0 * 0.004 * (0.72 * 0.64 - 0.12 * 0.12);  // kg
// docs/plate.md, full FE free-free, default mesh (r = 1), first 10 elastic modes, Hz.
constexpr double kFullFeHz[kCompared] = {28.33, 38.53, 52.35, 72.21, 78.72,
                                         115.67, 138.03, 143.57, 145.51, 172.95};

plate::ReducedResource fmu_resource(const Fmu& fmu) {
  return plate::read_resource(fmu.resource_dir().string());
}

void initialize_plate(FmuInstance& f, const std::string& resource_path = "", bool gravity = false) {
  f.setup_experiment();
  f.enter_initialization_mode();
  f.set_boolean("gravity", gravity);
  if (!resource_path.empty()) f.set_string("resource_path", resource_path);
  f.exit_initialization_mode();
}


// omega^2 of K phi = omega^2 M phi, ascending.
Eigen::VectorXd resource_omega2(const core::StructuralModel& m) {
  const Eigen::MatrixXd k(m.stiffness), mass(m.mass);
  return Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(k, mass, Eigen::EigenvaluesOnly)
      .eigenvalues();
}

// -eigenvalues of d der(v) / d q (= -M^-1 K) from the FMU's directional derivatives, ascending;
// the undamped state Jacobian is [0 I; A 0], whose eigenvalues are +-sqrt(eig A).
struct FmuSpectrum {
  Eigen::VectorXd omega2;
  double max_imaginary = 0.0;
  double structure_error = 0.0;
};
FmuSpectrum fmu_spectrum(FmuInstance& me, const std::vector<std::string>& dofs) {
  const auto& md = me.fmu().description();
  const Roles all = roles_of(md);
  const Eigen::MatrixXd j = jacobian_from_fmu(me, Roles{all.states, all.derivatives, {}, {}});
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

void expect_same_spectrum(const FmuSpectrum& fmu, const Eigen::VectorXd& reference,
                          double frequency_factor = 1.0) {
  EXPECT_EQ(fmu.structure_error, 0.0) << "J must be [0 I; A 0] without damping";
  const double omega2_1 = reference(kRigid);
  EXPECT_LT(fmu.max_imaginary, kZeroFraction * omega2_1 * frequency_factor * frequency_factor);
  int zeros = 0;
  for (int i = 0; i < fmu.omega2.size(); ++i) {
    zeros += std::abs(fmu.omega2(i)) < kZeroFraction * omega2_1 * frequency_factor * frequency_factor;
  }
  EXPECT_EQ(zeros, kRigid);
  for (int i = kRigid; i < kRigid + kCompared; ++i) {
    const double f_fmu = std::sqrt(fmu.omega2(i)) / (2 * M_PI);
    const double f_ref = frequency_factor * std::sqrt(reference(i)) / (2 * M_PI);
    EXPECT_NEAR(f_fmu / f_ref - 1.0, 0.0, kFrequencyTolerance)
        << "elastic mode " << i - kRigid + 1 << ": FMU " << f_fmu << " Hz, expected " << f_ref
        << " Hz";
  }
}

// A copy of the FMU's resource in a fresh temporary folder.
import::TempDir copy_resource(const Fmu& fmu) {
  import::TempDir dir("mowersim_plate_fmu_test");
  for (const auto& e : std::filesystem::directory_iterator(fmu.resource_dir())) {
    std::filesystem::copy_file(e.path(), dir.path() / e.path().filename());
  }
  return dir;
}

TEST(CraigBamptonPlateFmu, FreeFreeJacobianHasSixRigidZerosAndTheResourcesElasticFrequencies) {
  const Fmu fmu(fmu_path("CraigBamptonPlate"));
  const plate::ReducedResource res = fmu_resource(fmu);
  ASSERT_EQ(res.model.num_dofs(), 6 * kInterfaceNodes + kModes);
  FmuInstance me(fmu, "modes", fmi2ModelExchange);
  initialize_plate(me);
  me.enter_continuous_time_mode();
  ASSERT_EQ(me.num_states(), 2 * res.model.num_dofs());
  const Eigen::VectorXd omega2 = resource_omega2(res.model);
  expect_same_spectrum(fmu_spectrum(me, res.model.dof_names), omega2);
  // And the resource is the documented reduction of the full plate (independent FE run).
  for (int i = 0; i < kCompared; ++i) {
    const double f = std::sqrt(omega2(kRigid + i)) / (2 * M_PI);
    EXPECT_NEAR(f / kFullFeHz[i] - 1.0, 0.0, kReductionTolerance) << "elastic mode " << i + 1;
  }
}

TEST(CraigBamptonPlateFmu, TwentyPortsNamedAfterTheRegionsAtTheInterfacePositions) {
  const Fmu fmu(fmu_path("CraigBamptonPlate"));
  const plate::ReducedResource res = fmu_resource(fmu);
  ASSERT_EQ(res.interface.size(), static_cast<std::size_t>(kInterfaceNodes));
  const auto& md = fmu.description();
  // Ports as the description has them: every input "<port>.fx" .. "<port>.mz".
  std::set<std::string> ports;
  int inputs = 0;
  for (const auto& v : md.variables) {
    if (v.causality != "input") continue;
    ++inputs;
    ports.insert(v.name.substr(0, v.name.rfind('.')));
  }
  EXPECT_EQ(inputs, 6 * kInterfaceNodes);
  std::set<std::string> regions;
  for (const auto& n : res.interface) regions.insert(n.region);
  EXPECT_EQ(ports, regions);
  std::set<std::string> expected{"bolt_RR", "bolt_RL", "bolt_FR", "bolt_FL"};
  for (int k = 1; k <= 8; ++k) {
    expected.insert("weld_L" + std::to_string(k));
    expected.insert("weld_R" + std::to_string(k));
  }
  EXPECT_EQ(ports, expected);

  FmuInstance me(fmu, "ports", fmi2ModelExchange);
  initialize_plate(me);
  me.enter_continuous_time_mode();
  static const char* kPerPort[] = {"x",  "y",  "z",  "rx", "ry", "rz", "vx", "vy", "vz", "wx", "wy", "wz",
                                   "fx", "fy", "fz", "mx", "my", "mz", "x0", "y0", "z0"};
  for (const auto& n : res.interface) {
    for (const char* s : kPerPort) EXPECT_NO_THROW(md.variable(n.region + "." + s)) << n.region;
    EXPECT_EQ(md.variable(n.region + ".x0").causality, "calculatedParameter");
    EXPECT_EQ(me.get_real(n.region + ".x0"), n.position.x()) << n.region;
    EXPECT_EQ(me.get_real(n.region + ".y0"), n.position.y()) << n.region;
    EXPECT_EQ(me.get_real(n.region + ".z0"), n.position.z()) << n.region;
  }
  // docs/plate.md: welds on y = +-0.30 m, bolts at (0.96 | 1.36, +-0.16) m, all at z = 0.352 m.
  EXPECT_NEAR(me.get_real("weld_L1.y0"), 0.30, 1e-12);
  EXPECT_NEAR(me.get_real("weld_R8.y0"), -0.30, 1e-12);
  EXPECT_NEAR(me.get_real("bolt_FL.x0"), 1.36, 1e-12);
  EXPECT_NEAR(me.get_real("bolt_FL.y0"), 0.16, 1e-12);
  EXPECT_NEAR(me.get_real("bolt_RR.z0"), 0.352, 1e-12);
}

// Rigid translation e (1 on the interface translations along one axis, 0 on the modal
// coordinates: constraint modes reproduce rigid motion exactly) carries the whole mass:
// e^T M e = rho t (A - A_opening).
TEST(CraigBamptonPlateFmu, RigidTranslationCarriesThePlatesMass) {
  const Fmu fmu(fmu_path("CraigBamptonPlate"));
  const plate::ReducedResource res = fmu_resource(fmu);
  const int n = res.model.num_dofs();
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < kInterfaceNodes; ++k) e(6 * k + axis) = 1.0;
    EXPECT_NEAR(e.dot(res.model.mass * e), kPlateMass, 1e-9 * kPlateMass) << "axis " << axis;
  }
  EXPECT_NEAR(kPlateMass, 14.017, 5e-4);  // the value docs/plate.md prints
}

// Port convention: M der(v) = T^T w with the resource's M (so the FMU's translational inertia
// is the plate's mass: e_z^T M der(v) = sum of f_z), and gravity gives exactly -g on every
// interface uz and nothing on the modal coordinates.
TEST(CraigBamptonPlateFmu, PortForcesAccelerateByTheResourcesMassInverseAndGravityByMinusG) {
  const Fmu fmu(fmu_path("CraigBamptonPlate"));
  const plate::ReducedResource res = fmu_resource(fmu);
  const auto& md = fmu.description();
  const StateIndex s = state_index(md, roles_of(md), res.model.dof_names);
  const int n = res.model.num_dofs();
  {
    FmuInstance me(fmu, "ports", fmi2ModelExchange);
    initialize_plate(me);
    me.enter_continuous_time_mode();
    // Engine weight on the four bolts plus a lateral pull and a moment at one weld.
    Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
    static const char* kInput[] = {"fx", "fy", "fz", "mx", "my", "mz"};
    for (int k = 0; k < kInterfaceNodes; ++k) {
      Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
      if (res.interface[k].region.rfind("bolt_", 0) == 0) w(2) = -100.0;  // N
      if (res.interface[k].region == "weld_L3") w << 0.0, 50.0, 0.0, 0.0, 3.0, 0.0;
      for (int d = 0; d < 6; ++d) me.set_real(res.interface[k].region + "." + kInput[d], w(d));
      f.segment<6>(6 * k) = w;
    }
    const std::vector<double> dx = me.derivatives();
    const Eigen::VectorXd expected = Eigen::SimplicialLDLT<core::SparseMatrix>(res.model.mass).solve(f);
    const double scale = expected.cwiseAbs().maxCoeff();
    Eigen::VectorXd dv(n);
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(dx[s.q[i]], 0.0) << res.model.dof_names[i];
      EXPECT_NEAR(dx[s.v[i]], expected(i), kAccelerationTolerance * scale) << res.model.dof_names[i];
      dv(i) = dx[s.v[i]];
    }
    Eigen::VectorXd e_z = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < kInterfaceNodes; ++k) e_z(6 * k + 2) = 1.0;
    EXPECT_NEAR(e_z.dot(res.model.mass * dv), -400.0, 1e-9 * 400.0);
  }
  {
    FmuInstance me(fmu, "gravity", fmi2ModelExchange);
    initialize_plate(me, "", /*gravity=*/true);
    me.enter_continuous_time_mode();
    const std::vector<double> dx = me.derivatives();
    for (int i = 0; i < n; ++i) {
      const bool uz = i < 6 * kInterfaceNodes && i % 6 == 2;
      EXPECT_NEAR(dx[s.v[i]], uz ? -kG : 0.0, kAccelerationTolerance * kG) << res.model.dof_names[i];
    }
  }
}

// resource_path reaches the physics: a copy with K x 4 doubles every frequency.
TEST(CraigBamptonPlateFmu, ResourcePathToFourTimesStifferMatricesDoublesTheFrequencies) {
  const Fmu fmu(fmu_path("CraigBamptonPlate"));
  plate::ReducedResource res = fmu_resource(fmu);
  const Eigen::VectorXd omega2 = resource_omega2(res.model);
  import::TempDir dir("mowersim_plate_fmu_test");
  res.model.stiffness *= 4.0;
  for (double& f : res.mode_frequencies_hz) f *= 2.0;
  plate::write_resource(dir.path().string(), res);
  FmuInstance me(fmu, "stiffer", fmi2ModelExchange);
  initialize_plate(me, dir.path().string());
  me.enter_continuous_time_mode();
  expect_same_spectrum(fmu_spectrum(me, res.model.dof_names), omega2, /*frequency_factor=*/2.0);
}

TEST(CraigBamptonPlateFmu, CorruptResourceFailsExitInitializationNamingTheFile) {
  const Fmu fmu(fmu_path("CraigBamptonPlate"));
  const import::TempDir dir = copy_resource(fmu);
  const std::filesystem::path k = dir.path() / plate::kStiffnessFile;
  {
    // Replace the value of the 5th line (an entry) by a word.
    std::ifstream in(k);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    ASSERT_GT(lines.size(), 5u);
    lines[4] = lines[4].substr(0, lines[4].rfind(' ')) + " abc";
    std::ofstream out(k, std::ios::trunc);
    for (const auto& line : lines) out << line << '\n';
  }
  FmuInstance me(fmu, "corrupt", fmi2ModelExchange);
  me.setup_experiment();
  me.enter_initialization_mode();
  me.set_string("resource_path", dir.path().string());
  EXPECT_EQ(me.raw().ExitInitializationMode(me.component()), fmi2Error);
  EXPECT_THAT(me.last_message(), HasSubstr(k.string()));
  EXPECT_THAT(me.last_message(), HasSubstr("abc"));
}

TEST(CraigBamptonPlateFmu, ResourceWithOtherSizesIsRefusedWithBothSizesNamed) {
  const Fmu fmu(fmu_path("CraigBamptonPlate"));
  plate::ReducedResource res = fmu_resource(fmu);
  // A valid resource with 25 instead of 30 modes: the leading principal block (M stays positive
  // definite, K positive semi-definite).
  const int n = res.model.num_dofs() - 5;
  res.model.mass = core::SparseMatrix(res.model.mass.topLeftCorner(n, n));
  res.model.stiffness = core::SparseMatrix(res.model.stiffness.topLeftCorner(n, n));
  res.model.dof_names.resize(n);
  res.num_modes -= 5;
  res.mode_frequencies_hz.resize(res.num_modes);
  import::TempDir dir("mowersim_plate_fmu_test");
  plate::write_resource(dir.path().string(), res);
  FmuInstance me(fmu, "sizes", fmi2ModelExchange);
  me.setup_experiment();
  me.enter_initialization_mode();
  me.set_string("resource_path", dir.path().string());
  EXPECT_EQ(me.raw().ExitInitializationMode(me.component()), fmi2Error);
  EXPECT_THAT(me.last_message(), HasSubstr(dir.path().string()));
  EXPECT_THAT(me.last_message(), HasSubstr(std::to_string(n) + " DOF"));
  EXPECT_THAT(me.last_message(), HasSubstr(std::to_string(n + 5)));
}

}  // namespace
}  // namespace mowersim::testing
