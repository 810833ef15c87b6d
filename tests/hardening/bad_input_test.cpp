// The CLI's bad-input matrix (docs/hardening.md, "Bad input"): every row runs the built
// `mowersim` as a user does, on a copy of the example system with one thing wrong, and checks
// the exit status (1 a failed run, 2 a command-line error), the one line "mowersim: error: ..."
// with the file and line where the input has them, and that nothing was written: no file in the
// output folder (which the commands may have created, empty, to prove it writable) and no file
// anywhere else in the row's folder but its inputs. Rows that concern the system run with every
// command that reads one: simulate, analyze, modes, calibrate, frf, info.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "master/import/temp_dir.hpp"

namespace mowersim {
namespace {

namespace fs = std::filesystem;

const fs::path kExample = fs::path(MOWERSIM_SOURCE_DIR) / "vehicles" / "example";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  ASSERT_TRUE(out.good()) << "cannot write " << p;
}

// `text` with `from` replaced by `to`; the row is wrong if `from` is not there.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the file";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// 1-based line of the first occurrence of `marker` in the file: the line a message must name.
int line_of(const fs::path& file, const std::string& marker) {
  const std::string text = read_text(file);
  const auto at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker << " not in " << file;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

struct Result {
  int exit = -1;  // -1: killed by a signal or by the time limit
  std::string stderr_text;
};

// Runs mowersim with `args` in `cwd`; its stderr goes to `log`. Killed after 60 s: a hang (a
// FIFO opened for reading waits for a writer for ever) is a failure, not a stuck test.
Result run(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& log) {
  std::vector<std::string> argv = {MOWERSIM_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c;
  for (std::string& a : argv) c.push_back(a.data());
  c.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    std::freopen("/dev/null", "w", stdout);
    std::freopen(log.c_str(), "w", stderr);
    ::execv(c[0], c.data());
    ::_exit(127);
  }
  Result r;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.stderr_text = "(killed after 60 s)";
      return r;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status)) r.exit = WEXITSTATUS(status);
  r.stderr_text = read_text(log);
  return r;
}

// Every regular file and symbolic link below `dir`, relative to it.
std::set<fs::path> files_below(const fs::path& dir) {
  std::set<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  // Not following links, and without throwing on a link loop (a row makes one).
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!fs::is_directory(it->symlink_status(ec))) out.insert(it->path().lexically_relative(dir));
  }
  return out;
}

// One system-reading command with the options that make it run on the example.
struct Command {
  std::string name;
  std::vector<std::string> args;  // after the system file
  bool has_out = true;
};

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      {"simulate", {"--stop-time", "0.01"}},
      {"analyze", {"--stop-time", "0.01"}},
      {"modes", {}},
      {"calibrate", {"--targets", "targets.csv", "--parameters", "tire_f?.radial_stiffness"}},
      {"frf", {"--input", "P2", "--fmax", "20"}},  // 20 Hz: the example's modes are below 10 Hz
      {"info", {}, false},
  };
  return all;
}

// A row's folder: the example system, its FMUs named by absolute path, the calibration targets.
class Case {
 public:
  explicit Case(const std::string& system = "rigid_body_on_tires") : system_(system) {
    std::string ssd = read_text(kExample / (system + ".ssd"));
    for (std::size_t at; (at = ssd.find("../../build/fmus")) != std::string::npos;)
      ssd.replace(at, std::string("../../build/fmus").size(), MOWERSIM_FMU_DIR);
    write_text(ssd_path(), ssd);
    fs::copy_file(kExample / (system + ".ssv"), ssv_path());
    fs::copy_file(fs::path(MOWERSIM_SOURCE_DIR) / "tests/cli/heave_pitch_targets.csv",
                  dir() / "targets.csv");
  }
  const fs::path& dir() const { return dir_.path(); }
  fs::path ssd_path() const { return dir() / "system.ssd"; }
  fs::path ssv_path() const { return dir() / (system_ + ".ssv"); }
  void edit_ssd(const std::string& from, const std::string& to) {
    write_text(ssd_path(), replaced(read_text(ssd_path()), from, to));
  }
  void edit_ssv(const std::string& from, const std::string& to) {
    write_text(ssv_path(), replaced(read_text(ssv_path()), from, to));
  }

  // Runs `command` on `system_file` (relative to the folder) with `extra` options, expects
  // `exit` and a one-line error matching `message`, and that nothing was written.
  void expect_refused(const Command& command, const std::string& system_file,
                      const std::vector<std::string>& extra, int exit,
                      const std::string& message) {
    SCOPED_TRACE("mowersim " + command.name + " " + system_file);
    const std::set<fs::path> before = files_below(dir());
    std::vector<std::string> args = {command.name, system_file};
    // An option of `extra` replaces the command's own of that name (each is given once).
    for (std::size_t i = 0; i + 1 < command.args.size(); i += 2) {
      if (std::find(extra.begin(), extra.end(), command.args[i]) == extra.end())
        args.insert(args.end(), {command.args[i], command.args[i + 1]});
    }
    args.insert(args.end(), extra.begin(), extra.end());
    if (command.has_out) args.insert(args.end(), {"--out", "out"});
    const Result r = run(args, dir(), logs_.path() / "stderr.txt");
    EXPECT_EQ(r.exit, exit) << r.stderr_text;
    EXPECT_TRUE(std::regex_search(r.stderr_text, std::regex("^mowersim: error: [^\n]*" + message +
                                                            "[^\n]*\n$")))
        << "stderr: " << r.stderr_text << "expected: " << message;
    EXPECT_EQ(files_below(dir() / "out"), std::set<fs::path>{}) << "files in the output folder";
    std::set<fs::path> after = files_below(dir());
    for (const fs::path& p : files_below(dir() / "out")) after.erase("out" / p);
    EXPECT_EQ(after, before) << "files written beside the inputs";
    fs::remove_all(dir() / "out");
  }
  void expect_refused_by_all(const std::string& system_file, int exit,
                             const std::string& message) {
    for (const Command& c : commands()) expect_refused(c, system_file, {}, exit, message);
  }

 private:
  std::string system_;
  import::TempDir dir_{"hardening-bad-input"};
  import::TempDir logs_{"hardening-bad-input-log"};
};

std::string quoted(const fs::path& p) {
  // Regex-escape a path (only '.' and '+' occur in temporary folder names here).
  std::string out;
  for (char ch : p.string()) {
    if (std::string(".+()[]^$*?{}|\\").find(ch) != std::string::npos) out += '\\';
    out += ch;
  }
  return out;
}

std::string at(const fs::path& file, int line) {
  return quoted(file.filename()) + ":" + std::to_string(line) + ": ";
}

// --- Files that cannot be read. ------------------------------------------------------------
// The tests run as root in CI, where permissions do not stop a read (chmod 000 does not). Each
// row is a way that fails for root too.

TEST(BadInput, MissingSystemFileIsNamedByEveryCommand) {
  Case c;
  c.expect_refused_by_all("no_such.ssd", 1,
                          "cannot read (system file|FMU) no_such\\.ssd: No such file or directory");
}

TEST(BadInput, FolderGivenAsTheSystemFileIsRefusedByEveryCommand) {
  Case c;
  fs::create_directory(c.dir() / "folder.ssd");
  c.expect_refused_by_all("folder.ssd", 1, "cannot read system file folder\\.ssd: it is a folder");
}

TEST(BadInput, FifoGivenAsTheSystemFileIsRefusedWithoutWaitingForAWriter) {
  Case c;
  ASSERT_EQ(::mkfifo((c.dir() / "fifo.ssd").c_str(), 0600), 0);
  c.expect_refused_by_all("fifo.ssd", 1,
                          "cannot read system file fifo\\.ssd: it is not a regular file \\(a FIFO\\)");
}

TEST(BadInput, SymbolicLinkLoopIsUnreadableEvenForRoot) {
  Case c;
  fs::create_symlink("loop_b.ssd", c.dir() / "loop_a.ssd");
  fs::create_symlink("loop_a.ssd", c.dir() / "loop_b.ssd");
  c.expect_refused_by_all("loop_a.ssd", 1,
                          "cannot read system file loop_a\\.ssd: Too many levels of symbolic links");
}

TEST(BadInput, PathThroughAFileIsRefusedWithTheCause) {
  Case c;
  c.expect_refused_by_all("system.ssd/inner.ssd", 1,
                          "cannot read system file system\\.ssd/inner\\.ssd: Not a directory");
}

TEST(BadInput, MissingParameterFileIsNamedWithTheLineThatBindsIt) {
  Case c;
  fs::remove(c.ssv_path());
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "ssd:ParameterBinding source")) +
                              "parameter file '[^']*rigid_body_on_tires\\.ssv' does not exist");
}

TEST(BadInput, FolderGivenAsTheParameterFileIsRefused) {
  Case c;
  fs::remove(c.ssv_path());
  fs::create_directory(c.ssv_path());
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "ssd:ParameterBinding source")) +
                              "parameter file '[^']*rigid_body_on_tires\\.ssv' is not a regular file");
}

TEST(BadInput, FifoGivenAsTheParameterFileIsRefusedWithoutWaiting) {
  Case c;
  fs::remove(c.ssv_path());
  ASSERT_EQ(::mkfifo(c.ssv_path().c_str(), 0600), 0);
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "ssd:ParameterBinding source")) +
                              "parameter file '[^']*rigid_body_on_tires\\.ssv' is not a regular file");
}

TEST(BadInput, MissingFmuIsNamedWithTheComponentsLine) {
  Case c;
  c.edit_ssd("RigidBody.fmu", "NoSuchBody.fmu");
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "name=\"body\"")) +
                              "FMU file '[^']*NoSuchBody\\.fmu' of component 'body' does not exist");
}

TEST(BadInput, UnreadableTablesOfModesAndCalibrateAreNamed) {
  Case c;
  fs::create_directory(c.dir() / "folder.csv");
  const Command& modes = commands()[2];
  const Command calibrate{"calibrate", {"--parameters", "tire_f?.radial_stiffness"}};
  c.expect_refused(modes, "system.ssd", {"--reference", "missing.csv"}, 1,
                   "cannot read reference table missing\\.csv: No such file or directory");
  c.expect_refused(modes, "system.ssd", {"--reference", "folder.csv"}, 1,
                   "cannot read reference table folder\\.csv: it is a folder");
  c.expect_refused(modes, "system.ssd", {"--compare", "missing.json"}, 1,
                   "cannot read modes file missing\\.json: No such file or directory");
  c.expect_refused(calibrate, "system.ssd", {"--targets", "missing.csv"}, 1,
                   "cannot read targets table missing\\.csv: No such file or directory");
  c.expect_refused(calibrate, "system.ssd", {"--targets", "folder.csv"}, 1,
                   "cannot read targets table folder\\.csv: it is a folder");
}

TEST(BadInput, MalformedTablesAreNamedWithTheirLine) {
  Case c;
  write_text(c.dir() / "bad.csv", "mode,frequency_hz\nheave,8.5\npitch,-3\n");
  const Command calibrate{"calibrate", {"--parameters", "tire_f?.radial_stiffness"}};
  c.expect_refused(commands()[2], "system.ssd", {"--reference", "bad.csv"}, 1,
                   "bad\\.csv:3: '-3' in column 'frequency_hz' is not a non-negative number");
  c.expect_refused(calibrate, "system.ssd", {"--targets", "bad.csv"}, 1,
                   "bad\\.csv:3: '-3' in column 'frequency_hz' is not a non-negative number");
}

// --- Names that do not exist. --------------------------------------------------------------

TEST(BadInput, UnknownComponentInAJointIsNamedWithItsLine) {
  Case c;
  c.edit_ssd("a=\"body.p1\"", "a=\"bodyy.p1\"");
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "bodyy")) +
                              "unknown component 'bodyy' in joint 'hub_fl'");
}

TEST(BadInput, UnknownPortInAJointIsNamedWithItsLine) {
  Case c;
  c.edit_ssd("a=\"body.p1\"", "a=\"body.p9\"");
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "body.p9")) +
                              "joint 'hub_fl': component 'body' \\(RigidBody\\.fmu\\) has no port 'p9'");
}

TEST(BadInput, UnknownBeamNodeIsNamedWithItsLine) {
  Case c("beam_on_tires");
  c.edit_ssd("b=\"longeron.n44\"", "b=\"longeron.n444\"");
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "longeron.n444")) +
                              "joint 'front_mount': component 'longeron' \\(TimoshenkoBeamLumped\\.fmu\\) "
                              "has no port 'n444'");
}

TEST(BadInput, UnknownProbePortAndComponentAreNamedWithTheirLine) {
  Case c;
  c.edit_ssd("at=\"body.p5\"", "at=\"body.p55\"");
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "body.p55")) +
                              "probe 'P1': component 'body' \\(RigidBody\\.fmu\\) has no port 'p55'");
  c.edit_ssd("at=\"body.p55\"", "at=\"chassis.p5\"");
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "chassis.p5")) +
                              "unknown component 'chassis' in probe 'P1'");
}

TEST(BadInput, UnknownParameterIsNamedWithItsLineInTheSsv) {
  Case c;
  c.edit_ssv("name=\"body.mass\"", "name=\"body.weight\"");
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssv_path(), line_of(c.ssv_path(), "body.weight")) +
                              "unknown parameter 'body.weight': component 'body' \\(RigidBody\\.fmu\\) "
                              "has no variable 'weight'");
}

TEST(BadInput, UnknownNamesInOptionsAreNamed) {
  Case c;
  const Command& simulate = commands()[0];
  const Command frf{"frf", {}};
  const Command calibrate{"calibrate", {"--targets", "targets.csv"}};
  c.expect_refused(simulate, "system.ssd", {"--var", "chassis.z"}, 1,
                   "--var chassis\\.z: no component 'chassis' \\(components: body, tire_fl");
  c.expect_refused(simulate, "system.ssd", {"--var", "body.p9.z"}, 1,
                   "--var body\\.p9\\.z: no such state, output or port quantity");
  c.expect_refused(commands()[2], "system.ssd", {"--chassis", "chassis"}, 1,
                   "--chassis: no component 'chassis' in [^\n]*system\\.ssd");
  c.expect_refused(frf, "system.ssd", {"--input", "P9"}, 1,
                   "--input P9: [^\n]*system\\.ssd has no probe of that name \\(probes: P1, P2");
  c.expect_refused(frf, "system.ssd", {"--input", "P2", "--outputs", "P1,P7"}, 1,
                   "--outputs P7: [^\n]*has no probe of that name");
  c.expect_refused(calibrate, "system.ssd", {"--parameters", "tyre_f?.radial_stiffness"}, 1,
                   "--parameters tyre_f\\?\\.radial_stiffness: no component matches 'tyre_f\\?'");
  c.expect_refused(calibrate, "system.ssd", {"--parameters", "body.stiffness"}, 1,
                   "--parameters body\\.stiffness: component 'body' has no value for 'stiffness'");
}

// --- Joints. -------------------------------------------------------------------------------

TEST(BadInput, JointNamingOnePortTwiceIsRefusedWithItsLine) {
  Case c;
  c.edit_ssd("a=\"body.p1\" b=\"tire_fl.hub\"", "a=\"body.p1\" b=\"body.p1\"");
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "b=\"body.p1\"")) +
                              "joint 'hub_fl' joins port 'body\\.p1' to itself");
}

TEST(BadInput, TwoJointsBetweenTheSamePortsAreRefusedWithBothLines) {
  Case c;
  const std::string second = "<mech:Joint name=\"hub_fl_again\" type=\"fixed\" a=\"tire_fl.hub\" "
                             "b=\"body.p1\"/>";
  c.edit_ssd("<mech:Joint name=\"hub_fr\"", second + "\n          <mech:Joint name=\"hub_fr\"");
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "hub_fl_again")) +
                              "joint 'hub_fl_again' joins body\\.p1 and tire_fl\\.hub, as joint "
                              "'hub_fl' \\(line " +
                              std::to_string(line_of(c.ssd_path(), "name=\"hub_fl\"")) + "\\) does");
}

// --- Parameter values: the message names the file and line that set the value. -------------

// The rows' parameter values in the .ssv.
TEST(BadInput, NonFiniteParameterValuesAreNamedWithTheirLineInTheSsv) {
  for (const char* value : {"nan", "inf", "-inf", "1e999"}) {
    Case c;
    c.edit_ssv("<ssv:Real value=\"167\"", std::string("<ssv:Real value=\"") + value + "\"");
    c.expect_refused_by_all("system.ssd", 1,
                            at(c.ssv_path(), line_of(c.ssv_path(), "name=\"body.mass\"")) +
                                "value=\"" + quoted(value) + "\" is not a finite number");
  }
}

TEST(BadInput, AbsurdParameterValuesAreNamedWithTheirLineInTheSsv) {
  for (const char* value : {"1.67e17", "-1e300", "1.67e-25"}) {
    Case c;
    c.edit_ssv("<ssv:Real value=\"167\"", std::string("<ssv:Real value=\"") + value + "\"");
    c.expect_refused_by_all("system.ssd", 1,
                            at(c.ssv_path(), line_of(c.ssv_path(), "name=\"body.mass\"")) +
                                "parameter 'body\\.mass' = " + quoted(value) + " is absurd");
  }
}

// Negative and zero masses and stiffnesses pass the reader (it does not know a parameter's
// domain; a position may be negative) and are refused by the FMU at instantiation, which names
// the parameter; the CLI adds the file and line that set it. info does not instantiate.
TEST(BadInput, NegativeAndZeroParameterValuesAreNamedWithTheirLineInTheSsv) {
  struct Row {
    const char* from;
    const char* to;
    const char* marker;
    const char* message;
    bool calibrated = false;  // the parameter calibrate fits (it refuses it first: next test)
  };
  for (const Row& row : {Row{"<ssv:Real value=\"167\"", "<ssv:Real value=\"-167\"",
                             "name=\"body.mass\"", "parameter 'body\\.mass' = -167: [^\n]*mass must "
                                                   "be positive and finite, got -167"},
                         Row{"radial_stiffness\"><ssv:Real value=\"110000\"",
                             "radial_stiffness\"><ssv:Real value=\"0\"",
                             "name=\"tire_fl.radial_stiffness\"",
                             "parameter 'tire_fl\\.radial_stiffness' = 0: [^\n]*radial_stiffness "
                             "must be positive and finite, got 0 N/m", true}}) {
    Case c;
    c.edit_ssv(row.from, row.to);
    for (const Command& command : commands()) {
      if (command.name == "info" || (command.name == "calibrate" && row.calibrated)) continue;
      c.expect_refused(command, "system.ssd", {}, 1,
                       at(c.ssv_path(), line_of(c.ssv_path(), row.marker)) + row.message);
    }
  }
}

// calibrate checks its own parameters' starting values first (the fit is in log scale), and
// names where the system sets the value too.
TEST(BadInput, ZeroStartingValueOfACalibratedParameterIsNamedWithItsLine) {
  Case c;
  c.edit_ssv("radial_stiffness\"><ssv:Real value=\"110000\"", "radial_stiffness\"><ssv:Real value=\"0\"");
  c.expect_refused(commands()[3], "system.ssd", {}, 1,
                   at(c.ssv_path(), line_of(c.ssv_path(), "name=\"tire_fl.radial_stiffness\"")) +
                       "--parameters tire_f\\?\\.radial_stiffness: the starting value "
                       "tire_fl\\.radial_stiffness = 0 must be positive");
}

// The same in the .ssd: a parameter set inline in a binding of the system.
TEST(BadInput, BadParameterValuesInTheSsdAreNamedWithTheirLine) {
  struct Row {
    const char* value;
    const char* message;
    bool info_refuses;
  };
  for (const Row& row : {Row{"NaN", "value=\"NaN\" is not a finite number", true},
                         Row{"2e20", "parameter 'body\\.mass' = 2e20 is absurd", true},
                         Row{"-5", "parameter 'body\\.mass' = -5: [^\n]*mass must be positive", false}}) {
    Case c;
    c.edit_ssd("<ssd:ParameterBinding source=\"rigid_body_on_tires.ssv\"/>",
               "<ssd:ParameterBinding source=\"rigid_body_on_tires.ssv\"/>\n"
               "      <ssd:ParameterBinding><ssd:ParameterValues>\n"
               "        <ssv:ParameterSet version=\"1.0\" name=\"override\"><ssv:Parameters>\n"
               "          <ssv:Parameter name=\"body.mass\"><ssv:Real value=\"" +
                   std::string(row.value) +
                   "\"/></ssv:Parameter>\n"
                   "        </ssv:Parameters></ssv:ParameterSet>\n"
                   "      </ssd:ParameterValues></ssd:ParameterBinding>");
    for (const Command& command : commands()) {
      if (command.name == "info" && !row.info_refuses) continue;
      c.expect_refused(command, "system.ssd", {}, 1,
                       at(c.ssd_path(), line_of(c.ssd_path(), "name=\"body.mass\"")) + row.message);
    }
  }
}

// --- Systems that cannot stand. -------------------------------------------------------------

TEST(BadInput, FloatingBodyUnderGravityIsRefusedBeforeAnyWork) {
  Case c;
  // Without the four hub joints the tires stand on the ground and the body floats above them.
  for (const char* hub : {"fl\" type=\"fixed\" a=\"body.p1", "fr\" type=\"fixed\" a=\"body.p2",
                          "rl\" type=\"fixed\" a=\"body.p3", "rr\" type=\"fixed\" a=\"body.p4"}) {
    const std::string h(hub, 2);
    c.edit_ssd(std::string("<mech:Joint name=\"hub_") + hub + "\" b=\"tire_" + h + ".hub\"/>", "");
  }
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "name=\"body\"")) +
                              "component 'body' is not supported under gravity: no chain of "
                              "joints connects component 'body' to the ground or to a tire");
}

TEST(BadInput, SystemWithoutGroundContactIsRefusedBeforeAnyWork) {
  Case c;
  for (const char* hub : {"fl", "fr", "rl", "rr"}) {
    c.edit_ssd(std::string("Tire.fmu\"/>"), "RigidBody.fmu\"/>");
    c.edit_ssd(std::string("b=\"tire_") + hub + ".hub\"", std::string("b=\"tire_") + hub + ".p1\"");
  }
  // The tires' parameters name Tire variables: the .ssv binds none of them now.
  std::string ssv = read_text(c.ssv_path());
  std::string kept;
  std::istringstream lines(ssv);
  for (std::string l; std::getline(lines, l);)
    if (l.find("name=\"tire_") == std::string::npos) kept += l + "\n";
  write_text(c.ssv_path(), kept);
  c.expect_refused_by_all("system.ssd", 1,
                          at(c.ssd_path(), line_of(c.ssd_path(), "name=\"body\"")) +
                              "component 'body' is not supported under gravity: the system has "
                              "no tire and no joint to the ground");
}

// --- Options out of range: command-line errors (exit 2), checked before any file. ----------

TEST(BadInput, OutOfRangeOptionsAreCommandLineErrors) {
  Case c;
  struct Row {
    const char* command;
    std::vector<std::string> extra;
    const char* message;
  };
  const std::vector<Row> rows = {
      {"simulate", {"--step", "-0.01"}, "--step must be in \\(0, stop time 0\\.01 s\\], got -0\\.01 s"},
      {"simulate", {"--step", "0"}, "--step must be in \\(0, stop time 0\\.01 s\\], got 0 s"},
      {"simulate", {"--step", "nan"}, "--step must be in \\(0, stop time 0\\.01 s\\], got nan s"},
      {"simulate", {"--stop-time", "-1"}, "--stop-time must be positive, got -1 s"},
      {"simulate", {"--stop-time", "inf"}, "--stop-time must be positive, got inf s"},
      {"simulate", {"--rtol", "-1"}, "--rtol must be in \\(0, 1\\), got -1"},
      {"analyze", {"--step", "1"}, "--step must be in \\(0, stop time 0\\.01 s\\], got 1 s"},
      {"analyze", {"--atol", "0"}, "--atol must be positive, got 0"},
      {"modes", {"--fmax", "-1"}, "--fmax must be positive and finite, got -1 Hz"},
      {"modes", {"--fmax", "0"}, "--fmax must be positive and finite, got 0 Hz"},
      {"modes", {"--fmax", "nan"}, "--fmax must be positive and finite, got nan Hz"},
      {"modes", {"--fmax", "inf"}, "--fmax must be positive and finite, got inf Hz"},
      {"calibrate", {"--fmax", "-3"}, "--fmax must be positive and finite, got -3 Hz"},
      {"calibrate", {"--max-iterations", "0"}, "--max-iterations must be at least 1, got 0"},
      {"frf", {"--fmin", "30", "--fmax", "20"}, "--fmin and --fmax must satisfy 0 < fmin <= fmax, got 30 and 20 Hz"},
      {"frf", {"--fmin", "0"}, "--fmin and --fmax must satisfy 0 < fmin <= fmax, got 0 and 20 Hz"},
      {"frf", {"--fmax", "inf"}, "--fmin and --fmax must satisfy 0 < fmin <= fmax, got [^\n]* and inf Hz"},
      {"frf", {"--resolution", "0"}, "--resolution must be positive and finite, got 0 Hz"},
      {"frf", {"--resolution", "-0.1"}, "--resolution must be positive and finite, got -0\\.1 Hz"},
      {"frf", {"--resolution", "1e-9"}, "more than 1e6 lines: raise --resolution"},
      {"frf", {"--method", "impulse"}, "--method: impulse not in \\{analytic,sweep\\}"},
  };
  for (const Row& row : rows) {
    const auto it = std::find_if(commands().begin(), commands().end(),
                                 [&](const Command& k) { return k.name == row.command; });
    ASSERT_NE(it, commands().end());
    c.expect_refused(*it, "system.ssd", row.extra, 2, row.message);
  }
}

TEST(BadInput, InfoOfAFileThatIsNeitherASystemNorAnFmuIsACommandLineError) {
  Case c;
  c.expect_refused(commands()[5], "targets.csv", {}, 2,
                   "info targets\\.csv: give a system \\(\\.ssd\\) or an FMU \\(\\.fmu\\)");
}

}  // namespace
}  // namespace mowersim
