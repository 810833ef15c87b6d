// Static equilibrium (master/coupling/statics.cpp) of FMU assemblies against closed forms and
// global force balances: a lone tire, a 48-element beam on two tires (fixed and revolute
// joints), the bundled example systems, directions that nothing loads (left where they are) and
// loads that nothing carries (a clear error naming them).
#include "master/coupling/statics.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "components/beam/section.hpp"
#include "master/coupling/fmu_subsystem.hpp"
#include "master/system/ssd_reader.hpp"

namespace mowersim::coupling::testing {
namespace {

constexpr double kG = 9.80665;  // m/s2, the FMUs' standard gravity
// Tire FMU defaults (components/tire/tire.hpp).
constexpr double kWheelMass = 6.0, kTireStiffness = 1.2e5;

system::ParameterValue real(const std::string& n, double v) {
  system::ParameterValue p;
  p.name = n;
  p.real = v;
  return p;
}

std::unique_ptr<Subsystem> fmu(const std::string& name, const std::string& fmu_name,
                               std::vector<system::ParameterValue> p, bool gravity = true) {
  return std::make_unique<FmuSubsystem>(
      system::ComponentSpec{name, std::string(MOWERSIM_FMU_DIR) + "/" + fmu_name + ".fmu",
                            std::move(p), 0},
      gravity);
}

int index_of(const Assembly& a, const std::string& name) {
  const auto& n = a.state_names();
  const auto it = std::find(n.begin(), n.end(), name);
  if (it == n.end()) throw std::runtime_error("no state " + name);
  return static_cast<int>(it - n.begin());
}

std::unique_ptr<Assembly> lone_tire() {
  std::vector<std::unique_ptr<Subsystem>> subs;
  subs.push_back(fmu("t", "Tire", {}));
  return std::make_unique<Assembly>(std::move(subs), std::vector<system::JointSpec>{});
}

// The tire starts on the undeformed tire (z = 0, the kink of its contact force): its weight
// alone compresses it by m g / k. The spring is linear in contact, so the Newton step from the
// kink is exact; the tolerance is rounding (1e-12 of the deflection).
TEST(Statics, LoneTireRestsAtMgOverK) {
  auto a = lone_tire();
  const StaticEquilibrium eq = solve_static_equilibrium(*a, a->start_states());
  const double sag = kWheelMass * kG / kTireStiffness;  // m
  EXPECT_NEAR(eq.x[index_of(*a, "t.z")], -sag, 1e-12 * sag);
  EXPECT_NEAR(eq.x[index_of(*a, "t.vz")], 0.0, 1e-15);  // m/s: rounding of the step
  std::printf("  z = %.15g m (closed form %.15g m), %d Newton iterations\n",
              eq.x[index_of(*a, "t.z")], -sag, eq.iterations);
}

// x, tilt and spin of a lone tire have no stiffness and no load: whatever the guess says, the
// equilibrium keeps (exactly: the step has no component there).
TEST(Statics, LoneTireLeavesItsUnloadedFloatingDirectionsWhereTheyAre) {
  auto a = lone_tire();
  Eigen::VectorXd guess = a->start_states();
  guess[index_of(*a, "t.x")] = 0.25;   // m
  guess[index_of(*a, "t.rx")] = 0.1;   // rad
  guess[index_of(*a, "t.ry")] = -0.5;  // rad
  const StaticEquilibrium eq = solve_static_equilibrium(*a, guess);
  EXPECT_EQ(eq.x[index_of(*a, "t.x")], 0.25);
  EXPECT_EQ(eq.x[index_of(*a, "t.rx")], 0.1);
  EXPECT_EQ(eq.x[index_of(*a, "t.ry")], -0.5);
  const double sag = kWheelMass * kG / kTireStiffness;
  EXPECT_NEAR(eq.x[index_of(*a, "t.z")], -sag, 1e-12 * sag);
}

// A 1.2 m TimoshenkoBeam (48 elements, the FMU's 40 x 80 x 3 mm steel tube) from (0, 0, 0.3)
// along x, a Tire under each end (node n0 and n48), joined by fixed joints or by revolute joints
// about y. Either way the tires hold no moment (their tilt and spin are free), so the beam is
// simply supported on two springs: each tire carries half the beam's weight plus its wheel,
//   z_end = -(w L / 2 + m_w g) / k,
// and the midspan sags further by the Timoshenko simply supported beam's
//   delta = 5 w L^4 / (384 E Iy) + w L^2 / (8 kappa G A),   w = rho A g
// (Timoshenko & Gere, bending plus shear). Floating and unloaded: the surge (tires have no x
// stiffness) and the roll about the beam axis (through the tires' tilt).
constexpr double kLength = 1.2, kBeamZ = 0.3;                   // m
constexpr double kWidth = 0.04, kHeight = 0.08, kWall = 0.003;  // m, FMU defaults
constexpr double kYoung = 210e9, kPoisson = 0.29, kDensity = 7850.0;

std::unique_ptr<Assembly> beam_on_two_tires(system::JointType type) {
  std::vector<std::unique_ptr<Subsystem>> subs;
  subs.push_back(fmu("beam", "TimoshenkoBeam", {real("length", kLength), real("start_z", kBeamZ)}));
  std::vector<system::JointSpec> joints;
  for (int end = 0; end < 2; ++end) {
    const std::string t = end == 0 ? "tire_rear" : "tire_front";
    subs.push_back(fmu(t, "Tire", {real("hub_x", end * kLength), real("hub_z", kBeamZ)}));
    system::JointSpec j;
    j.name = t + "_hub";
    j.type = type;
    j.axis = Eigen::Vector3d::UnitY();
    j.a = {"beam", end == 0 ? "n0" : "n48"};
    j.b = {t, "hub"};
    joints.push_back(j);
  }
  return std::make_unique<Assembly>(std::move(subs), joints);
}

class BeamOnTwoTires : public ::testing::TestWithParam<system::JointType> {};

TEST_P(BeamOnTwoTires, MatchesTimoshenkoDeflectionPlusTireSag) {
  auto a = beam_on_two_tires(GetParam());
  const auto t0 = std::chrono::steady_clock::now();
  const StaticEquilibrium eq = solve_static_equilibrium(*a, a->start_states());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const beam::RectangularTube tube(kWidth, kHeight, kWall);
  const double area = tube.area(), w = kDensity * area * kG;  // N/m
  const double shear_modulus = kYoung / (2.0 * (1.0 + kPoisson));
  const double end_sag = (w * kLength / 2.0 + kWheelMass * kG) / kTireStiffness;  // m
  const double bending = 5.0 * w * std::pow(kLength, 4) / (384.0 * kYoung * tube.iy());
  const double shear =
      w * kLength * kLength / (8.0 * tube.shear_coefficient_z(kPoisson) * shear_modulus * area);
  const double z_rear = eq.x[index_of(*a, "tire_rear.z")];
  const double z_front = eq.x[index_of(*a, "tire_front.z")];
  const double mid = eq.x[index_of(*a, "beam.q.n24.uz")];
  const double sag = 0.5 * (z_rear + z_front) - mid;
  std::printf(
      "  ends %.12g %.12g m (closed form %.12g), midspan sag %.12g m (closed form %.12g: "
      "bending %.6g, shear %.6g), %d iterations, %.2f s\n",
      z_rear, z_front, -end_sag, sag, bending + shear, bending, shear, eq.iterations, seconds);
  // The end reactions are the global force balance with symmetry: exact up to rounding.
  EXPECT_NEAR(z_rear, -end_sag, 1e-10 * end_sag);
  EXPECT_NEAR(z_front, -end_sag, 1e-10 * end_sag);
  // The joint is closed to rounding (measured 1.4e-15 m).
  EXPECT_NEAR(eq.x[index_of(*a, "beam.q.n0.uz")], z_rear, 1e-11 * end_sag);
  // 48 Timoshenko elements with consistent gravity loads give the nodal deflections of the
  // continuum beam (measured below 1e-10 of the sag: rounding, K ~ 1e10 N/m per 25 mm element
  // against a 1.2e-5 m sag); the tolerance 1e-8 leaves room for that rounding only (a shear term
  // missing would be 2e-2, a wrong support 1).
  EXPECT_NEAR(sag, bending + shear, 1e-8 * (bending + shear));
  // The unloaded floating directions stay at the guess (0): surge and roll.
  EXPECT_LT(std::abs(eq.x[index_of(*a, "beam.q.n24.ux")]), 1e-12);  // m
  EXPECT_LT(std::abs(eq.x[index_of(*a, "beam.q.n24.rx")]), 1e-12);  // rad
}

INSTANTIATE_TEST_SUITE_P(Joints, BeamOnTwoTires,
                         ::testing::Values(system::JointType::fixed, system::JointType::revolute),
                         [](const auto& info) {
                           return info.param == system::JointType::fixed ? "Fixed" : "Revolute";
                         });

// The same beam released from a guess shifted 0.1 m forward (every x state, consistently with
// the joints): the surge carries no load and no stiffness, so the equilibrium keeps the shift.
TEST(Statics, BeamOnTwoTiresKeepsAnUnloadedSurgeOfTheGuess) {
  auto a = beam_on_two_tires(system::JointType::revolute);
  Eigen::VectorXd guess = a->start_states();
  const auto& names = a->state_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    if ((n.starts_with("beam.q.") && n.ends_with(".ux")) || n.ends_with("tire_rear.x") ||
        n.ends_with("tire_front.x")) {
      guess[static_cast<long>(i)] = 0.1;
    }
  }
  const StaticEquilibrium eq = solve_static_equilibrium(*a, guess);
  for (const char* s : {"beam.q.n0.ux", "beam.q.n24.ux", "tire_front.x"}) {
    // m: rounding of the solves along the null direction (condition sigma_max / delta = 1e12 of
    // the regularized matrix), measured 1.5e-10 m; an unloaded direction moved by the step
    // would move by the step's size, ~1e-3 m here.
    EXPECT_NEAR(eq.x[index_of(*a, s)], 0.1, 1e-9) << s;
  }
}

// Bundled examples: the sum of the tires' contact forces k (-z) (velocities are zero) is the
// total weight m g of every component (masses from the system's parameters, FMU defaults
// where none is set). Tolerance: rounding, 1e-9 of the weight.
double parameter(const system::ComponentSpec& c, const std::string& name, double fallback) {
  for (const auto& p : c.parameters) {
    if (p.name == name) return p.real;
  }
  return fallback;
}

class BundledSystem : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledSystem, TiresCarryTheWholeWeight) {
  const std::filesystem::path ssd =
      std::filesystem::path(MOWERSIM_SOURCE_DIR) / "vehicles/example" / GetParam();
  const system::SystemSpec spec = system::read_ssd(ssd);
  std::vector<std::unique_ptr<Subsystem>> subs;
  double weight = 0.0;
  std::vector<std::pair<std::string, double>> tires;  // name, radial stiffness
  for (const auto& c : spec.components) {
    const std::string type = c.fmu.stem().string();
    if (type == "Tire") {
      weight += parameter(c, "wheel_mass", kWheelMass) * kG;
      tires.emplace_back(c.name, parameter(c, "radial_stiffness", kTireStiffness));
    } else if (type == "RigidBody") {
      weight += parameter(c, "mass", 1.0) * kG;
    } else if (type.rfind("TimoshenkoBeam", 0) == 0) {  // either mass form
      const beam::RectangularTube tube(parameter(c, "width", kWidth),
                                       parameter(c, "height", kHeight),
                                       parameter(c, "wall_thickness", kWall));
      weight +=
          parameter(c, "density", kDensity) * tube.area() * parameter(c, "length", 48 * 0.033) * kG;
    } else {
      FAIL() << "no weight formula for " << type;
    }
    subs.push_back(std::make_unique<FmuSubsystem>(c, spec.gravity));
  }
  Assembly a(std::move(subs), spec.joints, spec.probes);
  const auto t0 = std::chrono::steady_clock::now();
  const StaticEquilibrium eq = solve_static_equilibrium(a, a.start_states());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double carried = 0.0;
  for (const auto& [name, k] : tires) carried += -k * eq.x[index_of(a, name + ".z")];
  std::printf(
      "  %s: %d states, %d joint rows, weight %.10g N, tires carry %.10g N; statics "
      "%.3f s wall, %d Newton iterations, %d refinements\n",
      GetParam(), a.num_states(), a.num_multipliers(), weight, carried, seconds, eq.iterations,
      eq.refinements);
  EXPECT_NEAR(carried, weight, 1e-9 * weight);
}

INSTANTIATE_TEST_SUITE_P(Examples, BundledSystem,
                         ::testing::Values("rigid_body_on_tires.ssd", "beam_on_tires.ssd"),
                         [](const auto& info) {
                           std::string n = info.param;
                           n = n.substr(0, n.find('.'));
                           std::string out;
                           for (char c : n) out += c == '_' ? 'X' : c;
                           return out;
                         });

// A ladder frame of the MTR 122's size class: two 48-element TimoshenkoBeam longerons
// (1.584 m, the FMU's default, at y = +-0.3 m, z = 0.4 m), a rear and a front axle body fixed
// to both beams' end nodes, four tires on revolute joints about y, and four more rigid bodies
// (engine, seat, deck, battery) fixed to beam nodes: 1280 states, the scale the statics must
// handle sparse. Reference: the global force balance (tires carry m g, 1e-9).
TEST(Statics, LadderFrameOnFourTiresCarriesItsWeight) {
  constexpr double kRail = 0.3, kFrameZ = 0.4, kHubY = 0.5, kHubZ = 0.254;  // m
  const double length = 48 * 0.033;
  std::vector<std::unique_ptr<Subsystem>> subs;
  std::vector<system::JointSpec> joints;
  double mass = 0.0;
  auto fixed = [&](const std::string& name, system::PortRef a, system::PortRef b) {
    system::JointSpec j;
    j.name = name;
    j.a = std::move(a);
    j.b = std::move(b);
    joints.push_back(j);
  };
  for (int side = 0; side < 2; ++side) {
    const std::string beam = side == 0 ? "left" : "right";
    subs.push_back(fmu(beam, "TimoshenkoBeam",
                       {real("start_y", side == 0 ? kRail : -kRail), real("start_z", kFrameZ)}));
    mass += kDensity * beam::RectangularTube(kWidth, kHeight, kWall).area() * length;
  }
  for (int axle = 0; axle < 2; ++axle) {
    const std::string body = axle == 0 ? "rear_axle" : "front_axle";
    const double x = axle * length, m = axle == 0 ? 104.0 : 55.0;
    std::vector<system::ParameterValue> p = {real("mass", m),        real("cog_x", x),
                                             real("cog_z", kFrameZ), real("ixx", 10.0),
                                             real("iyy", 5.0),       real("izz", 12.0)};
    const double ys[4] = {kRail, -kRail, kHubY, -kHubY}, zs[4] = {kFrameZ, kFrameZ, kHubZ, kHubZ};
    for (int k = 0; k < 4; ++k) {
      const std::string n = "p" + std::to_string(k + 1);
      p.push_back(real(n + "_x", x));
      p.push_back(real(n + "_y", ys[k]));
      p.push_back(real(n + "_z", zs[k]));
    }
    subs.push_back(fmu(body, "RigidBody", p));
    mass += m;
    const std::string node = axle == 0 ? "n0" : "n48";
    fixed(body + "_left", {body, "p1"}, {"left", node});
    fixed(body + "_right", {body, "p2"}, {"right", node});
    for (int side = 0; side < 2; ++side) {
      const std::string t = body + (side == 0 ? "_tire_l" : "_tire_r");
      subs.push_back(
          fmu(t, "Tire",
              {real("hub_x", x), real("hub_y", side == 0 ? kHubY : -kHubY), real("hub_z", kHubZ)}));
      mass += kWheelMass;
      system::JointSpec h;
      h.name = t + "_hub";
      h.type = system::JointType::revolute;
      h.axis = Eigen::Vector3d::UnitY();
      h.a = {body, "p" + std::to_string(side + 3)};
      h.b = {t, "hub"};
      joints.push_back(h);
    }
  }
  struct Mounted {
    const char* name;
    double mass;
    int node;
    bool left;
  };
  for (const Mounted& b : {Mounted{"engine", 30.0, 40, true}, Mounted{"seat", 12.0, 18, false},
                           Mounted{"deck", 25.0, 24, true}, Mounted{"battery", 8.0, 30, false}}) {
    const double x = b.node * 0.033, y = b.left ? kRail : -kRail;
    subs.push_back(
        fmu(b.name, "RigidBody",
            {real("mass", b.mass), real("cog_x", x), real("cog_y", 0.5 * y),
             real("cog_z", kFrameZ + 0.1), real("ixx", 1.0), real("iyy", 1.0), real("izz", 1.0),
             real("p1_x", x), real("p1_y", y), real("p1_z", kFrameZ)}));
    mass += b.mass;
    fixed(std::string(b.name) + "_mount", {b.name, "p1"},
          {b.left ? "left" : "right", "n" + std::to_string(b.node)});
  }
  Assembly a(std::move(subs), joints);
  const auto t0 = std::chrono::steady_clock::now();
  const StaticEquilibrium eq = solve_static_equilibrium(a, a.start_states());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double carried = 0.0;
  for (const char* t :
       {"rear_axle_tire_l", "rear_axle_tire_r", "front_axle_tire_l", "front_axle_tire_r"}) {
    carried += -kTireStiffness * eq.x[index_of(a, std::string(t) + ".z")];
  }
  std::printf(
      "  %d states, %d joint rows: weight %.10g N, tires carry %.10g N; statics %.3f s "
      "wall, %d Newton iterations, %d refinements\n",
      a.num_states(), a.num_multipliers(), mass * kG, carried, seconds, eq.iterations,
      eq.refinements);
  EXPECT_NEAR(carried, mass * kG, 1e-9 * mass * kG);
}

// A tire released above the ground (z = 1 cm) has no stiffness where it starts: the statics do
// not search for the contact (docs/coupling.md, limits) and say so.
TEST(Statics, TireStartedAboveTheGroundIsReportedNotCarried) {
  auto a = lone_tire();
  Eigen::VectorXd guess = a->start_states();
  guess[index_of(*a, "t.z")] = 0.01;  // m
  try {
    solve_static_equilibrium(*a, guess);
    FAIL() << "no stiffness above the ground";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    std::printf("  %s\n", m.c_str());
    EXPECT_NE(m.find("the load on t.z is not carried"), std::string::npos) << m;
  }
}

// A rigid body under gravity with nothing holding it: no equilibrium. The error names the
// body's unsupported direction in the user's terms and what to add.
TEST(Statics, UnsupportedBodyUnderGravityIsNamedInTheError) {
  std::vector<std::unique_ptr<Subsystem>> subs;
  subs.push_back(fmu("body", "RigidBody", {real("mass", 50.0)}));
  Assembly a(std::move(subs), {});
  try {
    solve_static_equilibrium(a, a.start_states());
    FAIL() << "an unsupported body under gravity has no equilibrium";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    std::printf("  %s\n", m.c_str());
    EXPECT_NE(m.find("body.cog"), std::string::npos) << m;
    EXPECT_NE(m.find("uz"), std::string::npos) << m;
    EXPECT_NE(m.find("not carried"), std::string::npos) << m;
    EXPECT_NE(m.find("add a joint or a support"), std::string::npos) << m;
  }
}

// A body hinged to the ground about y at a point 0.5 m behind its COG: gravity has a moment
// about the hinge that no stiffness resists (small-motion model: no pendulum stiffness). The
// error names the rotation about y.
TEST(Statics, UncarriedMomentAboutAHingeIsNamedInTheError) {
  std::vector<std::unique_ptr<Subsystem>> subs;
  subs.push_back(
      fmu("arm", "RigidBody",
          {real("mass", 10.0), real("cog_x", 0.5), real("p1_x", 0.0), real("p1_z", 0.0)}));
  system::JointSpec hinge;
  hinge.name = "hinge";
  hinge.type = system::JointType::revolute;
  hinge.axis = Eigen::Vector3d::UnitY();
  hinge.a = {"arm", "p1"};
  hinge.b = {};  // the ground
  Assembly a(std::move(subs), {hinge});
  try {
    solve_static_equilibrium(a, a.start_states());
    FAIL() << "a hinged arm under gravity has no small-motion equilibrium";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    std::printf("  %s\n", m.c_str());
    EXPECT_NE(m.find("arm."), std::string::npos) << m;
    EXPECT_NE(m.find("ry"), std::string::npos) << m;
    EXPECT_NE(m.find("not carried"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace mowersim::coupling::testing
