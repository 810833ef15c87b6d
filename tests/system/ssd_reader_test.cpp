// The SSP reader: the bundled example systems parse to the values written in their files (and
// those values to the physics they claim), and every bad input gives a SystemError naming the
// .ssd or .ssv and the line of the offending element. Expected lines are found by searching
// the test's own text, independently of the reader's offset-to-line arithmetic.
#include "master/system/ssd_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <string>

#include "master/import/temp_dir.hpp"

namespace mowersim::system {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kFmuDir = MOWERSIM_FMU_DIR;
const fs::path kSourceDir = MOWERSIM_SOURCE_DIR;

std::string fmu(const std::string& name) { return (kFmuDir / (name + ".fmu")).string(); }

// 1-based line of the first occurrence of `needle` in `text`.
int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) ADD_FAILURE() << "'" << needle << "' not in the test text";
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

fs::path write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

std::string component(const std::string& name, const std::string& fmu_name,
                      const std::string& inner = "") {
  return "      <ssd:Component name=\"" + name +
         "\" type=\"application/x-fmu-sharedlibrary\" source=\"" + fmu(fmu_name) + "\">\n" + inner +
         "      </ssd:Component>\n";
}

std::string inline_set(const std::string& parameters) {
  return "        <ssd:ParameterBindings>\n"
         "          <ssd:ParameterBinding>\n"
         "            <ssd:ParameterValues>\n"
         "              <ssv:ParameterSet version=\"1.0\" name=\"inline\">\n"
         "                <ssv:Parameters>\n" +
         parameters +
         "                </ssv:Parameters>\n"
         "              </ssv:ParameterSet>\n"
         "            </ssd:ParameterValues>\n"
         "          </ssd:ParameterBinding>\n"
         "        </ssd:ParameterBindings>\n";
}

std::string real(const std::string& name, const std::string& value, const std::string& unit) {
  return "                  <ssv:Parameter name=\"" + name + "\"><ssv:Real value=\"" + value +
         "\"" + (unit.empty() ? "" : " unit=\"" + unit + "\"") + "/></ssv:Parameter>\n";
}

// An .ssd assembled from parts; the defaults give a valid body-on-one-tire system.
struct Ssd {
  std::string system_bindings;
  std::string elements = component("body", "RigidBody") + component("tire", "Tire");
  std::string connections;
  std::string mechanics_attributes = " gravity=\"true\"";
  std::string mechanics =
      "          <mech:Joint name=\"hub\" type=\"fixed\" a=\"body.p1\" b=\"tire.hub\"/>\n";

  std::string str() const {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<ssd:SystemStructureDescription\n"
           "    xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"\n"
           "    xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"\n"
           "    xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"\n"
           "    xmlns:mech=\"urn:mowersim:mechanics:1\" version=\"1.0\" name=\"test\">\n"
           "  <ssd:System name=\"test_system\">\n" +
           (system_bindings.empty() ? ""
                                    : "    <ssd:ParameterBindings>\n" + system_bindings +
                                          "    </ssd:ParameterBindings>\n") +
           "    <ssd:Elements>\n" + elements + "    </ssd:Elements>\n" +
           (connections.empty()
                ? ""
                : "    <ssd:Connections>\n" + connections + "    </ssd:Connections>\n") +
           "    <ssd:Annotations>\n"
           "      <ssc:Annotation type=\"org.mowersim.mechanics\">\n"
           "        <mech:Mechanics" +
           mechanics_attributes + ">\n" + mechanics +
           "        </mech:Mechanics>\n"
           "      </ssc:Annotation>\n"
           "    </ssd:Annotations>\n"
           "  </ssd:System>\n"
           "</ssd:SystemStructureDescription>\n";
  }
};

std::string ssv(const std::string& parameters) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/"
         "SystemStructureParameterValues\"\n"
         "    version=\"1.0\" name=\"values\">\n"
         "  <ssv:Parameters>\n" +
         parameters +
         "  </ssv:Parameters>\n"
         "</ssv:ParameterSet>\n";
}

class SsdReader : public ::testing::Test {
 protected:
  // Writes `ssd` as test.ssd and expects read_ssd to fail at `file`:`line` with a message
  // containing `part`.
  void expect_error(const std::string& text, const fs::path& file, int line,
                    const std::string& part) {
    expect_error_in(write(ssd_path(), text), file, line, part);
  }
  void expect_error(const Ssd& ssd, const std::string& needle, const std::string& part) {
    const std::string text = ssd.str();
    expect_error(text, ssd_path(), line_of(text, needle), part);
  }
  static void expect_error_in(const fs::path& ssd, const fs::path& file, int line,
                              const std::string& part) {
    try {
      read_ssd(ssd);
      ADD_FAILURE() << "no error; expected " << file << ":" << line << ": ..." << part;
    } catch (const SystemError& e) {
      EXPECT_EQ(e.file(), file);
      EXPECT_EQ(e.line(), line);
      EXPECT_THAT(std::string(e.what()),
                  ::testing::StartsWith(file.string() + ":" + std::to_string(line) + ": "));
      EXPECT_THAT(e.message(), HasSubstr(part));
    }
  }

  fs::path ssd_path() const { return dir_.path() / "test.ssd"; }
  SystemSpec read(const Ssd& ssd) { return read_ssd(write(ssd_path(), ssd.str())); }

  import::TempDir dir_{"mowersim-ssd-test"};
};

const ParameterValue& parameter(const ComponentSpec& c, const std::string& name) {
  for (const ParameterValue& p : c.parameters)
    if (p.name == name) return p;
  throw std::out_of_range("component " + c.name + " has no parameter " + name);
}

double value(const SystemSpec& s, const std::string& component, const std::string& name) {
  for (const ComponentSpec& c : s.components)
    if (c.name == component) return parameter(c, name).real;
  throw std::out_of_range("no component " + component);
}

// --- The bundled examples. --------------------------------------------------------------------

// Copies vehicles/example into a temporary tree whose build/fmus is this build's FMU folder, so
// the example's relative sources (../../build/fmus/...) resolve to the FMUs just built.
class ExampleSystem : public SsdReader {
 protected:
  fs::path install(const std::string& name) {
    const fs::path example = dir_.path() / "vehicles" / "example";
    fs::create_directories(example);
    for (const char* ext : {".ssd", ".ssv"})
      fs::copy_file(kSourceDir / "vehicles" / "example" / (name + ext), example / (name + ext),
                    fs::copy_options::overwrite_existing);
    fs::create_directories(dir_.path() / "build");
    if (!fs::exists(dir_.path() / "build" / "fmus"))
      fs::create_directory_symlink(kFmuDir, dir_.path() / "build" / "fmus");
    return example / (name + ".ssd");
  }
};

TEST_F(ExampleSystem, RigidBodyOnTiresHasTheDocumentedComponentsAndValues) {
  const SystemSpec s = read_ssd(install("rigid_body_on_tires"));
  EXPECT_EQ(s.name, "rigid_body_on_tires");
  EXPECT_TRUE(s.gravity);
  ASSERT_EQ(s.components.size(), 5u);
  const std::vector<std::string> names{"body", "tire_fl", "tire_fr", "tire_rl", "tire_rr"};
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(s.components[i].name, names[i]);
  EXPECT_EQ(s.components[0].fmu, dir_.path() / "build" / "fmus" / "RigidBody.fmu");
  EXPECT_EQ(s.components[1].fmu, dir_.path() / "build" / "fmus" / "Tire.fmu");
  EXPECT_TRUE(s.connections.empty());

  // Values exactly as written in the .ssv (decimal literals, compared exactly).
  EXPECT_EQ(value(s, "body", "mass"), 167.0);
  EXPECT_EQ(value(s, "body", "cog_x"), 0.569);
  EXPECT_EQ(value(s, "body", "cog_z"), 0.45);
  EXPECT_EQ(value(s, "body", "ixx"), 18.9);
  EXPECT_EQ(value(s, "body", "iyy"), 40.6);
  EXPECT_EQ(value(s, "body", "izz"), 49.5);
  EXPECT_EQ(value(s, "tire_fl", "wheel_mass"), 6.0);
  EXPECT_EQ(value(s, "tire_rr", "wheel_mass"), 10.5);
  EXPECT_EQ(value(s, "tire_fr", "radial_stiffness"), 110000.0);
  EXPECT_EQ(value(s, "tire_rl", "radial_stiffness"), 140000.0);
  EXPECT_EQ(value(s, "tire_rl", "damping_ratio"), 0.1);
  EXPECT_EQ(parameter(s.components[0], "mass").line, 9);  // line in the .ssv

  // The physics the .ssv claims. Tolerances: the values are rounded to 3 significant digits.
  double mass = value(s, "body", "mass"), k = 0.0, kx = 0.0, mx = mass * value(s, "body", "cog_x");
  for (const char* t : {"tire_fl", "tire_fr", "tire_rl", "tire_rr"}) {
    mass += value(s, t, "wheel_mass");
    k += value(s, t, "radial_stiffness");
    kx += value(s, t, "radial_stiffness") * value(s, t, "hub_x");
    mx += value(s, t, "wheel_mass") * value(s, t, "hub_x");
  }
  EXPECT_DOUBLE_EQ(mass, 200.0);  // the tractor's total mass (paper)
  EXPECT_NEAR(k, 0.5e6, 0.05e6);  // VEHICLE.md: about 0.5 MN/m in all
  const double heave_hz = std::sqrt(k / mass) / (2.0 * std::numbers::pi);
  EXPECT_NEAR(heave_hz, 8.0, 0.2);       // rigid body on vertical springs
  EXPECT_NEAR(kx / k, mx / mass, 1e-3);  // spring centre under the CoG: heave, pitch decoupled
  EXPECT_DOUBLE_EQ(value(s, "tire_fl", "hub_x") - value(s, "tire_rl", "hub_x"), 1.25);  // m
  EXPECT_DOUBLE_EQ(value(s, "tire_fl", "hub_y") - value(s, "tire_fr", "hub_y"), 1.0);   // m

  // Fixed joints at the hubs, where the body's ports coincide with the wheel centres.
  ASSERT_EQ(s.joints.size(), 4u);
  const std::map<std::string, std::string> port_of{
      {"tire_fl", "p1"}, {"tire_fr", "p2"}, {"tire_rl", "p3"}, {"tire_rr", "p4"}};
  for (const JointSpec& j : s.joints) {
    EXPECT_EQ(j.type, JointType::fixed);
    EXPECT_EQ(j.a.component, "body");
    EXPECT_EQ(j.b.port, "hub");
    ASSERT_TRUE(port_of.count(j.b.component)) << j.b.component;
    EXPECT_EQ(j.a.port, port_of.at(j.b.component));
    for (const char* axis : {"x", "y", "z"})
      EXPECT_EQ(value(s, "body", j.a.port + "_" + axis),
                value(s, j.b.component, std::string("hub_") + axis))
          << j.name << " " << axis;
  }

  ASSERT_EQ(s.probes.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(s.probes[i].name, "P" + std::to_string(i + 1));
    EXPECT_EQ(s.probes[i].at.component, "body");
    EXPECT_EQ(s.probes[i].direction, Eigen::Vector3d::UnitZ());
  }
  EXPECT_EQ(s.probes[1].at.port, "p6");  // P2, the shaker point
}

TEST_F(ExampleSystem, BeamOnTiresCombinesInlineAndFileBindings) {
  const SystemSpec s = read_ssd(install("beam_on_tires"));
  ASSERT_EQ(s.components.size(), 7u);
  EXPECT_EQ(s.components[0].name, "longeron");
  EXPECT_EQ(s.components[0].fmu.filename(), "TimoshenkoBeamLumped.fmu");
  EXPECT_EQ(value(s, "tire_fl", "wheel_mass"), 6.0);           // inline, in the .ssd
  EXPECT_EQ(value(s, "tire_rr", "radial_stiffness"), 140000);  // inline
  EXPECT_EQ(value(s, "tire_rr", "spin_inertia"), 0.41);        // from the .ssv
  EXPECT_EQ(value(s, "longeron", "start_x"), -0.125);

  // Nodes are length / 48 apart: n4 and n44 sit on the axles the axle bodies are fixed to.
  const double h = value(s, "longeron", "length") / 48.0;
  EXPECT_DOUBLE_EQ(value(s, "longeron", "start_x") + 4 * h, value(s, "rear_axle", "p1_x"));
  EXPECT_DOUBLE_EQ(value(s, "longeron", "start_x") + 44 * h, value(s, "front_axle", "p1_x"));

  // About 200 kg in all: two bodies, four tires and the tube, rho A L.
  const double a =
      value(s, "longeron", "width") * value(s, "longeron", "height") -
      (value(s, "longeron", "width") - 2 * value(s, "longeron", "wall_thickness")) *
          (value(s, "longeron", "height") - 2 * value(s, "longeron", "wall_thickness"));
  const double mass = value(s, "rear_axle", "mass") + value(s, "front_axle", "mass") + 2 * 6.0 +
                      2 * 10.5 +
                      value(s, "longeron", "density") * a * value(s, "longeron", "length");
  EXPECT_NEAR(mass, 200.0, 0.5);

  ASSERT_EQ(s.joints.size(), 6u);
  EXPECT_EQ(s.joints[0].type, JointType::fixed);
  EXPECT_EQ(s.joints[0].b.component, "longeron");
  EXPECT_EQ(s.joints[0].b.port, "n4");
  for (int i = 2; i < 6; ++i) {
    EXPECT_EQ(s.joints[i].type, JointType::revolute);
    EXPECT_EQ(s.joints[i].axis, Eigen::Vector3d::UnitY());
  }
  ASSERT_EQ(s.probes.size(), 6u);
  EXPECT_EQ(s.probes[0].at.port, "n48");
}

TEST_F(SsdReader, ExampleSourcesResolveRelativeToTheSsdFile) {
  // Read in place, the example's FMUs are the source tree's build/fmus: found if that build
  // exists, and otherwise named in the error.
  const fs::path ssd = kSourceDir / "vehicles" / "example" / "rigid_body_on_tires.ssd";
  const fs::path expected = (kSourceDir / "build" / "fmus" / "RigidBody.fmu").lexically_normal();
  if (fs::exists(kSourceDir / "build" / "fmus" / "RigidBody.fmu") &&
      fs::exists(kSourceDir / "build" / "fmus" / "Tire.fmu")) {
    EXPECT_EQ(read_ssd(ssd).components[0].fmu, expected);
  } else {
    EXPECT_THROW(
        {
          try {
            read_ssd(ssd);
          } catch (const SystemError& e) {
            EXPECT_THAT(e.message(), HasSubstr(expected.string()));
            throw;
          }
        },
        SystemError);
  }
}

// --- Valid inputs beyond the examples. ---------------------------------------------------------

TEST_F(SsdReader, JointKindsBushingMatricesGroundAndGravityOff) {
  Ssd ssd;
  ssd.mechanics_attributes = " gravity=\"false\"";
  ssd.mechanics =
      "          <mech:Joint name=\"s\" type=\"spherical\" a=\"body.p1\" b=\"tire.hub\"/>\n"
      "          <mech:Joint name=\"r\" type=\"revolute\" a=\"body.p2\" b=\"ground\""
      " axis=\"0.6 0 0.8\"/>\n"
      "          <mech:Joint name=\"rod\" type=\"rod\" a=\"body.p3\" b=\"tire.hub\"/>\n"
      "          <mech:Joint name=\"bd\" type=\"bushing\" a=\"body.p4\" b=\"ground\">\n"
      "            <mech:Stiffness diagonal=\"1e5 2e5 3e5 10 20 30\"/>\n"
      "            <mech:Damping diagonal=\"1 2 3 4 5 6\"/>\n"
      "          </mech:Joint>\n"
      "          <mech:Joint name=\"bm\" type=\"bushing\" a=\"body.p5\" b=\"tire.hub\">\n"
      "            <mech:Stiffness matrix=\"1 2 0 0 0 0  2 3 0 0 0 0  0 0 4 0 0 0"
      "  0 0 0 5 0 0  0 0 0 0 6 0  0 0 0 0 0 7\"/>\n"
      "          </mech:Joint>\n"
      "          <mech:Probe name=\"P1\" at=\"body.p6\" direction=\"1 0 0\"/>\n"
      "          <mech:Probe name=\"P2\" at=\"tire.hub\"/>\n";
  const std::string text = ssd.str();
  const SystemSpec s = read_ssd(write(ssd_path(), text));
  EXPECT_FALSE(s.gravity);
  ASSERT_EQ(s.joints.size(), 5u);
  EXPECT_EQ(s.joints[0].type, JointType::spherical);
  EXPECT_EQ(s.joints[0].line, line_of(text, "name=\"s\""));
  EXPECT_EQ(s.joints[1].type, JointType::revolute);
  EXPECT_TRUE(s.joints[1].b.is_ground());
  EXPECT_TRUE(s.joints[1].axis.isApprox(Eigen::Vector3d(0.6, 0.0, 0.8), 1e-15));
  EXPECT_EQ(s.joints[2].type, JointType::rod);
  Eigen::Matrix<double, 6, 6> k = Eigen::Matrix<double, 6, 6>::Zero();
  k.diagonal() << 1e5, 2e5, 3e5, 10, 20, 30;
  EXPECT_EQ(s.joints[3].type, JointType::bushing);
  EXPECT_EQ(s.joints[3].stiffness, k);
  EXPECT_EQ(s.joints[3].damping.diagonal(),
            (Eigen::Matrix<double, 6, 1>() << 1, 2, 3, 4, 5, 6).finished());
  EXPECT_EQ(s.joints[4].stiffness(0, 1), 2.0);  // row-major
  EXPECT_EQ(s.joints[4].stiffness(1, 1), 3.0);
  EXPECT_EQ(s.joints[4].stiffness(5, 5), 7.0);
  EXPECT_EQ(s.joints[4].damping, (Eigen::Matrix<double, 6, 6>::Zero()));
  ASSERT_EQ(s.probes.size(), 2u);
  EXPECT_EQ(s.probes[0].direction, Eigen::Vector3d::UnitX());
  EXPECT_EQ(s.probes[1].direction, Eigen::Vector3d::UnitZ());  // default: vertical
  EXPECT_EQ(s.probes[1].line, line_of(text, "name=\"P2\""));
}

TEST_F(SsdReader, SystemBindingOverridesComponentBindingAndTypesAreKept) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody",
                           inline_set(real("mass", "50", "kg") + real("ixx", "2", "")) + "") +
                 component("tire", "Tire");
  ssd.system_bindings = "      <ssd:ParameterBinding source=\"values.ssv\"/>\n";
  const std::string values = ssv(
      "    <ssv:Parameter name=\"body.mass\"><ssv:Real value=\"80\" unit=\"kg\"/></ssv:Parameter>\n"
      "    <ssv:Parameter name=\"tire.hub_z\"><ssv:Real value=\"0.25\"/></ssv:Parameter>\n");
  write(dir_.path() / "values.ssv", values);
  const SystemSpec s = read(ssd);
  const ParameterValue& mass = parameter(s.components[0], "mass");
  EXPECT_EQ(mass.kind, ParameterValue::Kind::real);
  EXPECT_EQ(mass.real, 80.0);
  EXPECT_EQ(mass.line, line_of(values, "body.mass"));
  EXPECT_EQ(value(s, "body", "ixx"), 2.0);
  EXPECT_EQ(value(s, "tire", "hub_z"), 0.25);
  EXPECT_EQ(s.components[0].parameters.size(), 2u);  // mass once, ixx
}

TEST_F(SsdReader, SignalConnectionBetweenEqualUnits) {
  Ssd ssd;
  ssd.connections =
      "      <ssd:Connection startElement=\"tire\" startConnector=\"contact_force\""
      " endElement=\"body\" endConnector=\"p5.fz\"/>\n";
  const std::string text = ssd.str();
  const SystemSpec s = read_ssd(write(ssd_path(), text));
  ASSERT_EQ(s.connections.size(), 1u);
  EXPECT_EQ(s.connections[0].from_component, "tire");
  EXPECT_EQ(s.connections[0].from_variable, "contact_force");
  EXPECT_EQ(s.connections[0].to_component, "body");
  EXPECT_EQ(s.connections[0].to_variable, "p5.fz");
  EXPECT_EQ(s.connections[0].line, line_of(text, "<ssd:Connection "));
}

// --- Every bad input: file, line and message. --------------------------------------------------

TEST_F(SsdReader, MissingSsdFile) {
  expect_error_in(dir_.path() / "none.ssd", dir_.path() / "none.ssd", 0, "cannot open");
}

TEST_F(SsdReader, MalformedSsdXmlGivesThePugixmlLine) {
  std::string text = Ssd().str();
  text.replace(text.find("    </ssd:Elements>"), 19, "    </ssd:Element>");
  expect_error(text, ssd_path(), line_of(text, "</ssd:Element>"), "malformed XML");
}

TEST_F(SsdReader, MalformedSsvXmlNamesTheSsv) {
  Ssd ssd;
  ssd.system_bindings = "      <ssd:ParameterBinding source=\"values.ssv\"/>\n";
  std::string values = ssv(real("body.mass", "80", "kg"));
  values.replace(values.find("<ssv:Real"), 9, "<ssv:Real <");
  write(dir_.path() / "values.ssv", values);
  expect_error(ssd.str(), dir_.path() / "values.ssv", line_of(values, "<ssv:Real"),
               "malformed XML");
}

TEST_F(SsdReader, WrongRootElement) {
  const std::string text = "<?xml version=\"1.0\"?>\n<System name=\"x\"/>\n";
  expect_error(text, ssd_path(), 2, "not ssd:SystemStructureDescription");
}

TEST_F(SsdReader, FmuFileThatDoesNotExist) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody") +
                 "      <ssd:Component name=\"tire\" source=\"fmus/Missing.fmu\"/>\n";
  expect_error(
      ssd, "name=\"tire\"",
      (dir_.path() / "fmus" / "Missing.fmu").string() + "' of component 'tire' does not exist");
}

TEST_F(SsdReader, FmuThatIsNotAnArchive) {
  write(dir_.path() / "Broken.fmu", "not a zip file");
  Ssd ssd;
  ssd.elements = component("body", "RigidBody") +
                 "      <ssd:Component name=\"tire\" source=\"Broken.fmu\"/>\n";
  expect_error(ssd, "name=\"tire\"", "cannot read FMU");
}

TEST_F(SsdReader, ComponentOfAnotherType) {
  Ssd ssd;
  ssd.elements = "      <ssd:Component name=\"body\" type=\"application/x-ssp-package\" source=\"" +
                 fmu("RigidBody") + "\"/>\n" + component("tire", "Tire");
  expect_error(ssd, "name=\"body\"", "only application/x-fmu-sharedlibrary");
}

TEST_F(SsdReader, DuplicateComponentName) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody") + component("tire", "Tire") +
                 "      <ssd:Component name=\"tire\" source=\"" + fmu("Tire") + "\"/> <!--dup-->\n";
  const std::string text = ssd.str();
  expect_error(text, ssd_path(), line_of(text, "<!--dup-->"),
               "duplicate component name 'tire' (first at line " +
                   std::to_string(line_of(text, "name=\"tire\"")) + ")");
}

TEST_F(SsdReader, ComponentNameWithADotOrNamedGround) {
  Ssd ssd;
  ssd.elements = component("body.front", "RigidBody");
  ssd.mechanics = "";
  expect_error(ssd, "name=\"body.front\"", "contains '.'");
  ssd.elements = component("ground", "RigidBody");
  expect_error(ssd, "name=\"ground\"", "reserved");
}

TEST_F(SsdReader, UnknownComponentInAConnection) {
  Ssd ssd;
  ssd.connections =
      "      <ssd:Connection startElement=\"tyre\" startConnector=\"contact_force\""
      " endElement=\"body\" endConnector=\"p5.fz\"/>\n";
  expect_error(ssd, "<ssd:Connection ", "unknown component 'tyre' in connection");
}

TEST_F(SsdReader, UnknownComponentInAJoint) {
  Ssd ssd;
  ssd.mechanics =
      "          <mech:Joint name=\"j\" type=\"fixed\" a=\"chassis.p1\" b=\"ground\"/>\n";
  expect_error(ssd, "name=\"j\"", "unknown component 'chassis' in joint 'j'");
}

TEST_F(SsdReader, UnknownComponentInAProbe) {
  Ssd ssd;
  ssd.mechanics += "          <mech:Probe name=\"P1\" at=\"frame.p1\"/>\n";
  expect_error(ssd, "name=\"P1\"", "unknown component 'frame' in probe 'P1'");
}

TEST_F(SsdReader, UnknownComponentInASystemParameter) {
  Ssd ssd;
  ssd.system_bindings = "      <ssd:ParameterBinding source=\"values.ssv\"/>\n";
  const std::string values = ssv(real("engine.mass", "29.5", "kg"));
  write(dir_.path() / "values.ssv", values);
  expect_error(ssd.str(), dir_.path() / "values.ssv", line_of(values, "engine.mass"),
               "unknown component 'engine' in parameter 'engine.mass'");
}

TEST_F(SsdReader, UnknownConnectorInAConnection) {
  Ssd ssd;
  ssd.connections =
      "      <ssd:Connection startElement=\"tire\" startConnector=\"force\""
      " endElement=\"body\" endConnector=\"p5.fz\"/>\n";
  expect_error(ssd, "<ssd:Connection ", "unknown connector 'tire.force'");
}

TEST_F(SsdReader, ConnectionToAConnectorTheComponentDoesNotDeclare) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody") +
                 component("tire", "Tire",
                           "        <ssd:Connectors>\n"
                           "          <ssd:Connector name=\"hub.z\" kind=\"output\"><ssc:Real "
                           "unit=\"m\"/></ssd:Connector>\n"
                           "        </ssd:Connectors>\n");
  ssd.connections =
      "      <ssd:Connection startElement=\"tire\" startConnector=\"contact_force\""
      " endElement=\"body\" endConnector=\"p5.fz\"/>\n";
  expect_error(ssd, "<ssd:Connection ", "not among the component's ssd:Connectors");
}

TEST_F(SsdReader, DeclaredConnectorTheFmuDoesNotHave) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody") +
                 component("tire", "Tire",
                           "        <ssd:Connectors>\n"
                           "          <ssd:Connector name=\"hub.q\" kind=\"output\"/>\n"
                           "        </ssd:Connectors>\n");
  expect_error(ssd, "name=\"hub.q\"", "unknown connector 'hub.q'");
}

TEST_F(SsdReader, DeclaredConnectorWithWrongKindOrUnit) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody") +
                 component("tire", "Tire",
                           "        <ssd:Connectors>\n"
                           "          <ssd:Connector name=\"hub.z\" kind=\"input\"/>\n"
                           "        </ssd:Connectors>\n");
  expect_error(ssd, "name=\"hub.z\"", "kind 'input' but the FMU variable's causality is 'output'");
  ssd.elements = component("body", "RigidBody") +
                 component("tire", "Tire",
                           "        <ssd:Connectors>\n"
                           "          <ssd:Connector name=\"hub.z\" kind=\"output\">\n"
                           "            <ssc:Real unit=\"mm\"/>\n"
                           "          </ssd:Connector>\n"
                           "        </ssd:Connectors>\n");
  expect_error(ssd, "unit=\"mm\"", "unit mismatch on connector 'tire.hub.z': declared 'mm'");
}

TEST_F(SsdReader, DuplicateConnector) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody") +
                 component("tire", "Tire",
                           "        <ssd:Connectors>\n"
                           "          <ssd:Connector name=\"hub.z\" kind=\"output\"/>\n"
                           "          <ssd:Connector name=\"hub.z\" kind=\"output\"/> <!--2-->\n"
                           "        </ssd:Connectors>\n");
  expect_error(ssd, "<!--2-->", "duplicate connector 'hub.z'");
}

TEST_F(SsdReader, SignalConnectionWhoseUnitsDiffer) {
  Ssd ssd;
  ssd.connections =
      "      <ssd:Connection startElement=\"tire\" startConnector=\"hub.z\""
      " endElement=\"body\" endConnector=\"p5.fz\"/>\n";
  expect_error(ssd, "<ssd:Connection ",
               "unit mismatch in connection 'tire.hub.z' ('m') -> 'body.p5.fz' ('N')");
}

TEST_F(SsdReader, SignalConnectionNotFromOutputToInput) {
  Ssd ssd;
  ssd.connections =
      "      <ssd:Connection startElement=\"body\" startConnector=\"p5.fz\""
      " endElement=\"tire\" endConnector=\"hub.fz\"/>\n";
  expect_error(ssd, "<ssd:Connection ", "'body.p5.fz', which is not an output");
}

TEST_F(SsdReader, InputConnectedTwice) {
  Ssd ssd;
  ssd.connections =
      "      <ssd:Connection startElement=\"tire\" startConnector=\"contact_force\""
      " endElement=\"body\" endConnector=\"p5.fz\"/>\n"
      "      <ssd:Connection startElement=\"tire\" startConnector=\"contact_force\""
      " endElement=\"body\" endConnector=\"p5.fz\"/> <!--2-->\n";
  expect_error(ssd, "<!--2-->", "input 'body.p5.fz' is already connected");
}

TEST_F(SsdReader, ParameterTheFmuDoesNotHaveInAnSsv) {
  Ssd ssd;
  ssd.system_bindings = "      <ssd:ParameterBinding source=\"values.ssv\"/>\n";
  const std::string values =
      ssv(real("body.mass", "80", "kg") + real("tire.stiffness", "1e5", "N/m"));
  write(dir_.path() / "values.ssv", values);
  expect_error(ssd.str(), dir_.path() / "values.ssv", line_of(values, "tire.stiffness"),
               "unknown parameter 'tire.stiffness': component 'tire' (Tire.fmu) has no variable");
}

TEST_F(SsdReader, ParameterTheFmuDoesNotHaveInline) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody", inline_set(real("weight", "80", "kg"))) +
                 component("tire", "Tire");
  expect_error(ssd, "name=\"weight\"", "unknown parameter 'body.weight'");
}

TEST_F(SsdReader, ParameterOfTheWrongType) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody",
                           inline_set("                  <ssv:Parameter name=\"mass\"><ssv:Boolean "
                                      "value=\"true\"/></ssv:Parameter>\n")) +
                 component("tire", "Tire");
  expect_error(ssd, "name=\"mass\"", "'body.mass' is Real in the FMU, but the value is Boolean");
}

TEST_F(SsdReader, ValueForAVariableThatIsNotAParameter) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody", inline_set(real("p1.x0", "1", "m"))) +
                 component("tire", "Tire");
  expect_error(ssd, "name=\"p1.x0\"",
               "is not a parameter of component 'body' (RigidBody.fmu) "
               "(causality 'calculatedParameter')");
}

TEST_F(SsdReader, ValueThatIsNotANumber) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody", inline_set(real("mass", "80 kg", ""))) +
                 component("tire", "Tire");
  expect_error(ssd, "value=\"80 kg\"", "value=\"80 kg\" is not a finite number");
}

TEST_F(SsdReader, UnsupportedIntegerValue) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody",
                           inline_set("                  <ssv:Parameter name=\"mass\">"
                                      "<ssv:Integer value=\"80\"/></ssv:Parameter>\n")) +
                 component("tire", "Tire");
  expect_error(ssd, "<ssv:Integer", "ssv:Integer values are not supported");
}

TEST_F(SsdReader, UnitMismatchBetweenValueAndFmuVariable) {
  Ssd ssd;
  ssd.system_bindings = "      <ssd:ParameterBinding source=\"values.ssv\"/>\n";
  const std::string values = ssv(real("body.mass", "80000", "g"));
  write(dir_.path() / "values.ssv", values);
  expect_error(ssd.str(), dir_.path() / "values.ssv", line_of(values, "body.mass"),
               "unit mismatch for parameter 'body.mass': value in 'g', FMU variable in 'kg'");
}

TEST_F(SsdReader, DuplicateParameterInASet) {
  Ssd ssd;
  ssd.system_bindings = "      <ssd:ParameterBinding source=\"values.ssv\"/>\n";
  const std::string values =
      ssv(real("body.mass", "80", "kg") + real("body.mass", "81", "kg") + "<!--2-->\n");
  write(dir_.path() / "values.ssv", values);
  const int second = line_of(values, "<!--2-->") - 1;
  expect_error(
      ssd.str(), dir_.path() / "values.ssv", second,
      "duplicate parameter 'body.mass' (first at line " + std::to_string(second - 1) + ")");
}

TEST_F(SsdReader, GravityMayNotBeBoundPerComponent) {
  Ssd ssd;
  ssd.elements = component("body", "RigidBody",
                           inline_set("                  <ssv:Parameter name=\"gravity\">"
                                      "<ssv:Boolean value=\"false\"/></ssv:Parameter>\n")) +
                 component("tire", "Tire");
  expect_error(ssd, "name=\"gravity\"", "gravity is set for the whole system");
}

TEST_F(SsdReader, GravityThatIsNotABoolean) {
  Ssd ssd;
  ssd.mechanics_attributes = " gravity=\"on\"";
  expect_error(ssd, "gravity=\"on\"", "gravity=\"on\" is not a boolean");
}

TEST_F(SsdReader, ParameterFileThatDoesNotExist) {
  Ssd ssd;
  ssd.system_bindings = "      <ssd:ParameterBinding source=\"missing.ssv\"/>\n";
  expect_error(ssd, "missing.ssv",
               "parameter file '" + (dir_.path() / "missing.ssv").string() + "' does not exist");
}

TEST_F(SsdReader, SsvWhoseRootIsNotAParameterSet) {
  Ssd ssd;
  ssd.system_bindings = "      <ssd:ParameterBinding source=\"values.ssv\"/>\n";
  write(dir_.path() / "values.ssv", "<?xml version=\"1.0\"?>\n\n<Parameters/>\n");
  expect_error(ssd.str(), dir_.path() / "values.ssv", 3, "expected ssv:ParameterSet");
}

TEST_F(SsdReader, JointOnAPortThatDoesNotExist) {
  Ssd ssd;
  ssd.mechanics =
      "          <mech:Joint name=\"j\" type=\"fixed\" a=\"body.p9\" b=\"tire.hub\"/>\n";
  expect_error(ssd, "name=\"j\"",
               "joint 'j': component 'body' (RigidBody.fmu) has no port 'p9' "
               "(no variable 'p9.x0')");
  ssd.mechanics =
      "          <mech:Joint name=\"j\" type=\"fixed\" a=\"body.p1\" b=\"tire.rim\"/>\n";
  expect_error(ssd, "name=\"j\"", "component 'tire' (Tire.fmu) has no port 'rim'");
}

TEST_F(SsdReader, ProbeOnAPortThatDoesNotExistOrOnTheGround) {
  Ssd ssd;
  ssd.mechanics += "          <mech:Probe name=\"P1\" at=\"tire.p1\"/>\n";
  expect_error(ssd, "name=\"P1\"", "probe 'P1': component 'tire' (Tire.fmu) has no port 'p1'");
  ssd.mechanics = "          <mech:Probe name=\"P1\" at=\"ground\"/>\n";
  expect_error(ssd, "name=\"P1\"", "probe 'P1': at may not be the ground");
}

TEST_F(SsdReader, PortReferenceThatIsNotComponentDotPort) {
  Ssd ssd;
  ssd.mechanics = "          <mech:Joint name=\"j\" type=\"fixed\" a=\"body\" b=\"tire.hub\"/>\n";
  expect_error(ssd, "name=\"j\"", "a=\"body\" is not 'component.port'");
}

TEST_F(SsdReader, GroundOnTheASide) {
  Ssd ssd;
  ssd.mechanics = "          <mech:Joint name=\"j\" type=\"fixed\" a=\"ground\" b=\"tire.hub\"/>\n";
  expect_error(ssd, "name=\"j\"", "joint 'j': a may not be the ground");
}

TEST_F(SsdReader, BadJointType) {
  Ssd ssd;
  ssd.mechanics =
      "          <mech:Joint name=\"j\" type=\"welded\" a=\"body.p1\" b=\"tire.hub\"/>\n";
  expect_error(ssd, "name=\"j\"", "joint 'j': unknown joint type 'welded'");
}

TEST_F(SsdReader, ZeroAxis) {
  Ssd ssd;
  ssd.mechanics =
      "          <mech:Joint name=\"j\" type=\"revolute\" a=\"body.p1\" b=\"tire.hub\""
      " axis=\"0 0 0\"/>\n";
  expect_error(ssd, "name=\"j\"", "axis is the zero vector");
}

TEST_F(SsdReader, NonUnitAxis) {
  Ssd ssd;
  ssd.mechanics =
      "          <mech:Joint name=\"j\" type=\"revolute\" a=\"body.p1\" b=\"tire.hub\""
      " axis=\"0 2 0\"/>\n";
  expect_error(ssd, "name=\"j\"", "axis=\"0 2 0\" is not a unit vector (length 2");
}

TEST_F(SsdReader, AxisWithTwoNumbersOrMissingOrOnAFixedJoint) {
  Ssd ssd;
  ssd.mechanics =
      "          <mech:Joint name=\"j\" type=\"revolute\" a=\"body.p1\" b=\"tire.hub\""
      " axis=\"0 1\"/>\n";
  expect_error(ssd, "name=\"j\"", "axis=\"0 1\" has 2 numbers, expected 3");
  ssd.mechanics =
      "          <mech:Joint name=\"j\" type=\"revolute\" a=\"body.p1\" b=\"tire.hub\"/>\n";
  expect_error(ssd, "name=\"j\"", "a revolute joint needs an axis");
  ssd.mechanics =
      "          <mech:Joint name=\"j\" type=\"fixed\" a=\"body.p1\" b=\"tire.hub\""
      " axis=\"0 1 0\"/>\n";
  expect_error(ssd, "name=\"j\"", "axis applies only to revolute joints");
}

TEST_F(SsdReader, NonUnitProbeDirection) {
  Ssd ssd;
  ssd.mechanics += "          <mech:Probe name=\"P1\" at=\"body.p5\" direction=\"0 0 0.9\"/>\n";
  expect_error(ssd, "name=\"P1\"", "direction=\"0 0 0.9\" is not a unit vector");
}

TEST_F(SsdReader, BushingMatrixErrors) {
  Ssd ssd;
  ssd.mechanics =
      "          <mech:Joint name=\"b\" type=\"bushing\" a=\"body.p1\" b=\"ground\"/>\n";
  expect_error(ssd, "name=\"b\"", "a bushing needs a <Stiffness>");
  ssd.mechanics =
      "          <mech:Joint name=\"b\" type=\"bushing\" a=\"body.p1\" b=\"ground\">\n"
      "            <mech:Stiffness diagonal=\"1 2 3 4 5\"/>\n"
      "          </mech:Joint>\n";
  expect_error(ssd, "<mech:Stiffness", "diagonal=\"1 2 3 4 5\" has 5 numbers, expected 6");
  ssd.mechanics =
      "          <mech:Joint name=\"b\" type=\"bushing\" a=\"body.p1\" b=\"ground\">\n"
      "            <mech:Stiffness diagonal=\"1 2 3 4 5 6\"/>\n"
      "            <mech:Damping diagonal=\"1 2 -3 4 5 6\"/>\n"
      "          </mech:Joint>\n";
  expect_error(ssd, "<mech:Damping", "joint 'b' damping: diagonal entry 3 is negative");
  ssd.mechanics =
      "          <mech:Joint name=\"f\" type=\"fixed\" a=\"body.p1\" b=\"ground\">\n"
      "            <mech:Stiffness diagonal=\"1 2 3 4 5 6\"/>\n"
      "          </mech:Joint>\n";
  expect_error(ssd, "<mech:Stiffness", "stiffness and damping apply only to bushings");
}

TEST_F(SsdReader, DuplicateJointAndProbeNames) {
  Ssd ssd;
  ssd.mechanics =
      "          <mech:Joint name=\"j\" type=\"fixed\" a=\"body.p1\" b=\"tire.hub\"/>\n"
      "          <mech:Joint name=\"j\" type=\"fixed\" a=\"body.p2\" b=\"ground\"/>\n";
  const std::string text = ssd.str();
  expect_error(
      text, ssd_path(), line_of(text, "body.p2"),
      "duplicate joint name 'j' (first at line " + std::to_string(line_of(text, "body.p1")) + ")");
  ssd.mechanics =
      "          <mech:Probe name=\"P1\" at=\"body.p1\"/>\n"
      "          <mech:Probe name=\"P1\" at=\"body.p2\"/>\n";
  expect_error(ssd, "body.p2", "duplicate probe name 'P1'");
}

TEST_F(SsdReader, UnknownElementInTheAnnotation) {
  Ssd ssd;
  ssd.mechanics = "          <mech:Spring name=\"s\"/>\n";
  expect_error(ssd, "<mech:Spring", "unexpected element <mech:Spring> in Mechanics");
}

TEST_F(SsdReader, AnnotationInTheWrongNamespace) {
  std::string text = Ssd().str();
  text.replace(text.find("urn:mowersim:mechanics:1"), 24, "urn:other");
  expect_error(text, ssd_path(), line_of(text, "<ssc:Annotation"),
               "exactly one <Mechanics> element in namespace urn:mowersim:mechanics:1");
}

TEST_F(SsdReader, UnsupportedSspFeatures) {
  Ssd ssd;
  ssd.elements += "      <ssd:System name=\"sub\"/>\n";
  expect_error(ssd, "name=\"sub\"", "nested systems are not supported");
  ssd = Ssd();
  ssd.system_bindings =
      "      <ssd:ParameterBinding source=\"v.ssv\">\n"
      "        <ssd:ParameterMapping source=\"m.ssm\"/>\n"
      "      </ssd:ParameterBinding>\n";
  expect_error(ssd, "source=\"v.ssv\"", "parameter mappings");
  ssd = Ssd();
  ssd.connections =
      "      <ssd:Connection startConnector=\"in\" endElement=\"body\" endConnector=\"p5.fz\"/>\n";
  expect_error(ssd, "<ssd:Connection ", "connectors of the system itself are not supported");
}

}  // namespace
}  // namespace mowersim::system
