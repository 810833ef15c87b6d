// mowersim simulate --var with outputs and port quantities, run as a user runs it: the columns
// carry the variables' units and hold the values an independent reference predicts.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv read_csv(const std::string& file) {
  std::ifstream in(file);
  Csv c;
  std::string line, cell;
  std::getline(in, line);
  std::istringstream h(line);
  while (std::getline(h, cell, ',')) c.header.push_back(cell);
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::vector<double> row;
    while (std::getline(r, cell, ',')) row.push_back(std::stod(cell));
    c.rows.push_back(row);
  }
  return c;
}

// Runs simulate on the bundled example from its static equilibrium with the given coupling.
Csv simulate_from_equilibrium(const std::string& coupling) {
  const std::string out = std::string(MOWERSIM_TEST_OUT) + "/" + coupling;
  const std::string command = std::string(MOWERSIM_EXE) + " simulate " + MOWERSIM_EXAMPLE +
                              " --from-equilibrium --stop-time 0.002 --coupling " + coupling +
                              " --var tire_fl.contact_force --var tire_fr.contact_force"
                              " --var tire_rl.contact_force --var tire_rr.contact_force"
                              " --var body.p5.z --var tire_fl.hub.fz --var body.q.cog.uz --out " +
                              out + " > /dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return read_csv(out + "/" + coupling + ".csv");
}

// The example's masses (vehicles/example/rigid_body_on_tires.ssv): body 167 kg, front wheels
// 6.0 kg, rear wheels 10.5 kg, 200 kg in all; standard gravity.
constexpr double kTotalMass = 167.0 + 2 * 6.0 + 2 * 10.5;  // kg
constexpr double kGravity = 9.80665;                       // m/s2
constexpr double kFrontWheelMass = 6.0;                    // kg

void expect_equilibrium_columns(const Csv& c) {
  ASSERT_FALSE(c.rows.empty());
  const auto& r0 = c.rows.front();  // t = 0, the static equilibrium
  // At rest the four contact forces carry the whole vehicle. The statics converge to a
  // relative step of 1e-11 (statics.hpp) and the tires are linear in contact: 1e-6 N is far
  // above that and far below any mistake (a wheel's own weight is 59 N).
  double sum = 0.0;
  for (const char* t : {"tire_fl", "tire_fr", "tire_rl", "tire_rr"}) {
    sum += r0[c.column(std::string(t) + ".contact_force_N")];
  }
  EXPECT_NEAR(sum, kTotalMass * kGravity, 1e-6);
  // The hub's joint force on the front left tire plus the tire's own weight is its contact
  // force (vertical equilibrium of the wheel): fz on the hub is the load from the body, -F_body.
  const double fl = r0[c.column("tire_fl.contact_force_N")];
  EXPECT_NEAR(r0[c.column("tire_fl.hub.fz_N")], -(fl - kFrontWheelMass * kGravity), 1e-6);
  // The port quantity body.p5.z and probe P1 (the motion of body.p5 along z) are one number
  // read two ways: through the FMU's output and through the assembly's probe row.
  for (const auto& r : c.rows) EXPECT_NEAR(r[c.column("body.p5.z_m")], r[c.column("P1_m")], 1e-15);
}

}  // namespace

TEST(CliVar, OutputAndPortColumnsCarryTheirUnitsAndTheWeightWithCosimulation) {
  expect_equilibrium_columns(simulate_from_equilibrium("cosim"));
}

TEST(CliVar, OutputAndPortColumnsCarryTheirUnitsAndTheWeightWithStrongCoupling) {
  const Csv c = simulate_from_equilibrium("strong");
  expect_equilibrium_columns(c);
  EXPECT_EQ(c.header.back(), "body.q.cog.uz_m");  // a state column, with its unit
}
