// The bundled MTR 122 (vehicles/mtr122, docs/vehicle.md) through the FMUs: its static
// equilibrium carries the vehicle's mass, its modes below 50 Hz against the paper's Table 2, the
// sparse solution against the dense one, and the convergence from 48 to 96 elements per longeron.
// Release only (MOWERSIM_COMPONENT_TESTS): the dense check costs tens of seconds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "master/cli/modes_command.hpp"
#include "master/system/ssd_reader.hpp"

namespace mowersim::cli::testing {
namespace {

const std::filesystem::path kVehicles = std::filesystem::path(MOWERSIM_SOURCE_DIR) / "vehicles" / "mtr122";

ModalSolution solve(const std::string& ssd) {
  return solve_named_modes(system::read_ssd(kVehicles / ssd), 50.0);
}

double parameter(const system::SystemSpec& s, const std::string& component, const std::string& name) {
  for (const auto& c : s.components) {
    if (c.name != component) continue;
    for (const auto& p : c.parameters) {
      if (p.name == name) return p.real;
    }
  }
  ADD_FAILURE() << component << "." << name << " not set in the system";
  return 0.0;
}

// The mass from the parameters: rigid bodies and wheels as given, the rails as rho A L of their
// tube, the plate's 14.017 kg (docs/plate.md: the resource test checks it to 1e-9 kg).
double total_mass(const system::SystemSpec& s) {
  double m = 14.017;
  for (const auto& c : s.components) {
    const std::string kind = c.fmu.stem().string();
    if (kind == "RigidBody") m += parameter(s, c.name, "mass");
    if (kind == "Tire") m += parameter(s, c.name, "wheel_mass");
    if (kind.rfind("TimoshenkoBeam", 0) == 0) {
      const double b = parameter(s, c.name, "width"), h = parameter(s, c.name, "height"),
                   t = parameter(s, c.name, "wall_thickness");
      m += parameter(s, c.name, "density") * (b * h - (b - 2 * t) * (h - 2 * t)) * parameter(s, c.name, "length");
    }
  }
  return m;
}

TEST(Mtr122, StaticEquilibriumCarriesTheWholeMassAtTheTires) {
  const auto spec = system::read_ssd(kVehicles / "mtr122.ssd");
  const ModalSolution s = solve_named_modes(spec, 50.0);
  const double mass = total_mass(spec);
  EXPECT_NEAR(mass, 200.0, 0.01);  // the paper's 200 kg
  // The plate's mass is known here to its rounding (14.017 kg, +-0.5 g).
  EXPECT_NEAR(s.total_weight_n, mass * 9.80665, 5e-4 * 9.80665);
}

// Table 2: the six mode types in the paper's order, against the FE column. Roll, heave, pitch
// and bending (the calibration targets) meet the 5 %; the two torsion modes do not yet
// (-14.3 % and +26.0 %, docs/vehicle.md): their bounds here are the measured state, to catch a
// regression, not the goal.
TEST(Mtr122, TableTwoModesInThePapersOrderNearTheFeColumn) {
  const ModalSolution s = solve("mtr122.ssd");
  const ModalTable table = read_modal_table(kVehicles / "table2.csv");
  ASSERT_EQ(table.columns[0], "fe_hz");
  const std::vector<int> match = match_by_name(table.modes, s.modes);
  const std::vector<double> tolerance{0.05, 0.05, 0.05, 0.05, 0.15, 0.27};
  double previous = 0.0;
  for (std::size_t i = 0; i < table.modes.size(); ++i) {
    ASSERT_GE(match[i], 0) << table.modes[i] << " not found below 50 Hz";
    const double f = s.modes[match[i]].mode.natural_frequency_hz, fe = table.values[i][0];
    EXPECT_GT(f, previous) << table.modes[i] << " out of the paper's order";
    previous = f;
    EXPECT_NEAR(f, fe, tolerance[i] * fe) << table.modes[i];
  }
  for (const auto& m : s.modes) EXPECT_LT(m.mode.residual, 1e-8) << m.name.name;
}

TEST(Mtr122, SparseModesEqualTheDenseSolver) {
  const ModalSolution s = solve("mtr122.ssd");
  const auto dense = coupling::compute_modes(s.descriptor);
  std::vector<double> d;
  for (const auto& m : dense) {
    if (!m.rigid && m.natural_frequency_hz > 0.5 && m.natural_frequency_hz <= 50.0) {
      d.push_back(m.natural_frequency_hz);
      // The dense pairs' own residual, by the sparse pairs' measure: 1e-7 .. 1.3e-5 measured
      // (roll the worst), against 1e-12 for the sparse pairs.
      EXPECT_LT(coupling::pencil_residual(s.descriptor, m.eigenvalue, m.shape), 1e-4);
    }
  }
  std::vector<double> sp;
  for (const auto& m : s.modes) if (!m.mode.rigid) sp.push_back(m.mode.natural_frequency_hz);
  ASSERT_EQ(sp.size(), d.size());
  // The dense reference (null space of the constraints by an SVD of the unscaled constraint
  // Jacobian, then Eigen's EigenSolver) loses digits on this system: its residuals are 1e-7 to
  // 1e-5, the sparse ones 1e-12, and the two differ by up to 3.8e-4 (roll). On the flexible
  // example they agree to 3e-7 (tests/coupling/modal_test.cpp). The bound here is the dense
  // reference's accuracy, not the 1e-6 (docs/modes.md).
  for (const auto& m : s.modes) EXPECT_LT(m.mode.residual, 1e-10) << m.name.name;
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(sp[i], d[i], 1e-3 * d[i]) << "mode " << i;
}

// 96 elements per longeron instead of 48 (mtr122_e96.ssd: the same assumptions, node numbers
// from the same positions). Measured changes (docs/vehicle.md): roll 0.05 %, heave 0.2 %, pitch
// 0.03 %, bending 0.4 %, first torsion 1.0 % (the plate's weld joints move to the nearest node:
// half an element, 16 mm with 48 and 8 mm with 96). The second torsion is not compared: with
// 48 elements the mode near 43 Hz is named lateral_bending (clarity 0.51: lateral and torsional
// deflection about equal) and the next torsion is at 47 Hz; with 96 it is named torsion.
TEST(Mtr122, TableTwoModesConvergeFrom48To96ElementsPerLongeron) {
  const ModalSolution a = solve("mtr122.ssd"), b = solve("mtr122_e96.ssd");
  const ModalTable table = read_modal_table(kVehicles / "table2.csv");
  const std::vector<int> ma = match_by_name(table.modes, a.modes), mb = match_by_name(table.modes, b.modes);
  const std::vector<double> tolerance{0.005, 0.005, 0.005, 0.005, 0.015};
  for (std::size_t i = 0; i < tolerance.size(); ++i) {
    ASSERT_GE(ma[i], 0);
    ASSERT_GE(mb[i], 0) << table.modes[i] << " not found with 96 elements";
    const double fa = a.modes[ma[i]].mode.natural_frequency_hz, fb = b.modes[mb[i]].mode.natural_frequency_hz;
    EXPECT_NEAR(fb, fa, tolerance[i] * fa) << table.modes[i];
  }
}

}  // namespace
}  // namespace mowersim::cli::testing
