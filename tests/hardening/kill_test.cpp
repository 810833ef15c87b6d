// Whole results or none for a whole run: `mowersim simulate` and `mowersim linearize` on the
// example system are killed with SIGKILL at seeded random moments; every file then left in the
// output folder must be byte-identical to the file of a complete run (the runs are
// deterministic: tests/cli, Cli.TheSameRunTwiceGivesIdenticalFiles) or be a hidden temporary of
// master/io/atomic_file.hpp, which is never a result. Never a truncated result.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <random>
#include <thread>

#include "master/import/temp_dir.hpp"
#include "master/io/atomic_file.hpp"
#include "tests/hardening/zip_writer.hpp"

namespace mowersim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kSystem =
    std::string(MOWERSIM_SOURCE_DIR) + "/vehicles/example/rigid_body_on_tires.ssd";

// Starts `mowersim args... --out out` with its output to /dev/null; returns the child's pid.
pid_t start(const std::vector<std::string>& args, const fs::path& out) {
  std::vector<std::string> argv = {MOWERSIM_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--out", out.string()});
  std::vector<char*> c;
  for (std::string& a : argv) c.push_back(a.data());
  c.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execv(c[0], c.data());
    ::_exit(127);
  }
  return pid;
}

// Every file below `dir`, relative, with its bytes.
std::map<fs::path, std::string> files_below(const fs::path& dir) {
  std::map<fs::path, std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir)] = test::read_bytes(e.path());
  return out;
}

struct Complete {
  std::map<fs::path, std::string> files;
  double seconds = 0;
};

Complete complete_run(const std::vector<std::string>& args, const fs::path& out) {
  const auto t0 = Clock::now();
  const pid_t pid = start(args, out);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the complete run failed";
  Complete c;
  c.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  c.files = files_below(out);
  return c;
}

void kill_at_random_moments(const std::vector<std::string>& args) {
  import::TempDir dir("hardening-kill");
  // Both runs write to a folder named run/, since the report page names its folder (its label,
  // and its path, which is set to the complete run's before comparing).
  const fs::path complete = dir.path() / "complete" / "run";
  const Complete ref = complete_run(args, complete);
  ASSERT_GE(ref.files.size(), 1u);
  // Eight kills inside runs, at seeded random moments in the second half of a run (the first
  // loads the FMUs and computes, writing nothing). A run's duration varies with the machine's
  // load: when a run ends before its kill, the estimate shrinks by 30 %, and at most 40 runs
  // are started (it was 24 runs and a fifth; the sanitizer stage once failed this test on a
  // loaded machine, its output not kept, and 22 runs of it under heavier load since all passed:
  // a slow reference run leaving too few kills is the likely cause, so more room for that). All into one folder, so that later kills also meet the whole files of earlier
  // runs and must leave them whole.
  constexpr int kKills = 8, kMaxRuns = 40;
  std::mt19937 random(20261216);
  std::uniform_real_distribution<double> fraction(0.5, 1.0);
  double duration = ref.seconds;
  const fs::path out = dir.path() / "killed" / "run";
  int killed = 0, results_seen = 0;
  for (int k = 0; k < kMaxRuns && killed < kKills; ++k) {
    const double at = fraction(random) * duration;
    const pid_t pid = start(args, out);
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) {
      ++killed;
    } else {
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "run " << k << " failed";
      duration *= 0.7;
    }
    for (const auto& [name, bytes] : files_below(out)) {
      SCOPED_TRACE("kill " + std::to_string(k) + " at " + std::to_string(at) +
                   " s: " + name.string());
      if (io::is_atomic_temporary(name)) continue;  // a killed run's temporary, not a result
      ++results_seen;
      const auto it = ref.files.find(name);
      ASSERT_NE(it, ref.files.end()) << "a file the complete run does not write";
      std::string seen = bytes;
      if (name.stem() == "report") {
        const std::string from = out.string(), to = complete.string();
        for (auto at = seen.find(from); at != std::string::npos; at = seen.find(from, at + to.size()))
          seen.replace(at, from.size(), to);
      }
      EXPECT_EQ(seen.size(), it->second.size()) << "truncated or grown";
      EXPECT_TRUE(seen == it->second) << "differs from the complete run's";
    }
  }
  // Kills must land inside runs, or the test tested nothing.
  EXPECT_EQ(killed, kKills) << "complete run " << ref.seconds << " s";
  ::testing::Test::RecordProperty("killed", killed);
  ::testing::Test::RecordProperty("results_seen", results_seen);
}

TEST(WholeResultsOrNone, SimulateKilledAtRandomMomentsLeavesNoTruncatedFile) {
  kill_at_random_moments({"simulate", kSystem, "--stop-time", "0.5", "--coupling", "strong"});
}

TEST(WholeResultsOrNone, LinearizeKilledAtRandomMomentsLeavesNoTruncatedFile) {
  kill_at_random_moments({"linearize", kSystem});
}

}  // namespace
}  // namespace mowersim
