#include "master/cli/commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "master/cli/checks.hpp"
#include "master/coupling/assembly.hpp"
#include "master/coupling/cosimulation.hpp"
#include "master/coupling/fmu_subsystem.hpp"
#include "master/coupling/linearization.hpp"
#include "master/coupling/statics.hpp"
#include "master/coupling/strong_coupling.hpp"
#include "master/io/atomic_file.hpp"
#include "master/report/report.hpp"
#include "master/system/ssd_reader.hpp"

namespace mowersim::cli {

std::unique_ptr<coupling::Assembly> load_assembly(const system::SystemSpec& spec) {
  std::vector<std::unique_ptr<coupling::Subsystem>> subsystems;
  for (const auto& c : spec.components) {
    try {
      subsystems.push_back(std::make_unique<coupling::FmuSubsystem>(c, spec.gravity));
    } catch (const std::exception& e) {
      // A parameter value the FMU refuses: name the file and line that set it.
      const std::string located = locate_parameter_error(c, e.what());
      if (located == e.what()) throw;
      throw std::runtime_error(located);
    }
  }
  return std::make_unique<coupling::Assembly>(std::move(subsystems), spec.joints, spec.probes);
}

namespace {

using coupling::Assembly;

// Progress on a terminal for runs longer than about 2 s: "t = 0.52 / 2 s (26 %)".
class Progress {
 public:
  explicit Progress(double stop) : stop_(stop), start_(Clock::now()), tty_(isatty(STDERR_FILENO)) {}
  void update(double t) {
    if (!tty_) return;
    const double elapsed = seconds(Clock::now() - start_);
    if (elapsed < 2.0 || elapsed - last_ < 0.2) return;
    last_ = elapsed;
    std::fprintf(stderr, "\r  t = %.3f / %.3f s (%3.0f %%)", t, stop_, 100.0 * t / stop_);
    shown_ = true;
  }
  ~Progress() {
    if (shown_) std::fprintf(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
  double stop_;
  Clock::time_point start_;
  bool tty_;
  double last_ = 0.0;
  bool shown_ = false;
};

struct Trace {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // time first
  double max_violation = 0.0;             // m
  double wall_s = 0.0;
  std::string solver_stats;                  // what the integrator did, one line
  std::vector<coupling::StateEvent> events;  // located state events (strong coupling)
};

// An extra CSV column (--var): one Real variable of a component's FMU, read from its
// model-exchange instance at the point of the sample. The header carries the unit.
struct Column {
  std::string header;
  std::string component;
  fmi2ValueReference vr = 0;
};

// Resolves "<component>.<variable>" to a column; the variable may be a state, an output, a port
// quantity (<port>.z, <port>.fz) or any other Real variable. Throws std::runtime_error naming
// the option and what exists.
Column resolve_variable(const Assembly& a, const std::string& v) {
  const auto dot = v.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == v.size()) {
    throw std::runtime_error(
        "--var " + v + ": give <component>.<variable>, e.g. " +
        (a.state_names().empty() ? std::string("body.z") : a.state_names().front()));
  }
  const std::string component = v.substr(0, dot), variable = v.substr(dot + 1);
  const coupling::FmuSubsystem* sub = nullptr;
  std::string names;
  for (const auto& s : a.subsystems()) {
    names += (names.empty() ? "" : ", ") + s->name();
    if (s->name() == component) sub = dynamic_cast<const coupling::FmuSubsystem*>(s.get());
  }
  if (!sub)
    throw std::runtime_error("--var " + v + ": no component '" + component +
                             "' (components: " + names + ")");
  const import::ModelDescription& md = sub->description();
  const auto it = md.by_name.find(variable);
  if (it == md.by_name.end() || md.variables[it->second].type != import::VariableType::real) {
    std::string hint;
    if (!sub->state_names().empty())
      hint += "states such as " + component + "." + sub->state_names().front();
    if (!sub->ports().empty()) {
      hint += std::string(hint.empty() ? "" : ", ") + "port quantities such as " + component + "." +
              sub->ports().front().name + ".z";
    }
    for (const auto& sv : md.variables) {
      if (sv.causality == "output" && sv.name.find('.') == std::string::npos) {
        hint += ", outputs such as " + component + "." + sv.name;
        break;
      }
    }
    throw std::runtime_error(
        "--var " + v + ": no such state, output or port quantity (a Real variable) in component '" +
        component + "' (" + hint + "; mowersim info <system.ssd> lists them all)");
  }
  const import::ScalarVariable& sv = md.variables[it->second];
  const bool unitless = sv.unit.empty() || sv.unit == "1";
  return Column{v + (unitless ? "" : "_" + sv.unit), component, sv.value_reference};
}

std::vector<Column> resolve_variables(const Assembly& a,
                                      const std::vector<std::string>& variables) {
  std::vector<Column> columns;
  for (const auto& v : variables) columns.push_back(resolve_variable(a, v));
  return columns;
}

// One CSV row at (t, x). The probes are port positions and need only the states; the --var
// columns may read port forces, outputs or derivatives (which the FMU computes when asked), so
// with any of them the wrenches are applied too. `violation` gets |G Y|_inf at the point, m.
std::vector<double> sample(Assembly& a, double t, const Eigen::VectorXd& x,
                           const Eigen::VectorXd& lambda, const std::vector<Column>& columns,
                           double& violation) {
  if (!columns.empty()) a.set_inputs(t, x, lambda);
  const Eigen::VectorXd y = columns.empty() ? a.port_motions_at(t, x) : a.port_motions();
  violation = a.constraint_violation(y);
  const Eigen::VectorXd probes = a.probe_rows() * y;
  std::vector<double> row{t};
  for (int i = 0; i < probes.size(); ++i) row.push_back(probes[i]);
  for (const Column& c : columns) {
    const auto& sub = static_cast<const coupling::FmuSubsystem&>(a.subsystem(c.component));
    row.push_back(sub.get_reals({c.vr}).front());
  }
  return row;
}

// The transient of o.coupling from x0 (time 0) to o.stop_time, sampled every o.step (checked
// to be a whole number of steps by check_stop_time).
Trace run(Assembly& a, const SimulateOptions& o, const Eigen::VectorXd& x0,
          const std::vector<Column>& columns) {
  Trace tr;
  tr.columns.push_back("time_s");
  for (const auto& p : a.probe_names()) tr.columns.push_back(p + "_m");
  for (const auto& c : columns) tr.columns.push_back(c.header);
  const auto start = std::chrono::steady_clock::now();
  const long steps = std::lround(o.stop_time / o.step);
  Progress progress(o.stop_time);
  if (o.coupling == Coupling::strong) {
    coupling::StrongCoupling sc(a, {.relative_tolerance = o.rtol,
                                    .absolute_tolerance = o.atol,
                                    .horizon = o.stop_time});
    sc.initialize(0.0, x0);
    double violation = 0.0;
    tr.rows.push_back(sample(a, 0.0, sc.states(), sc.multipliers().head(a.num_multipliers()),
                             columns, violation));
    for (long k = 1; k <= steps; ++k) {
      const double t = k * o.step;
      sc.advance_to(t);
      tr.rows.push_back(sample(a, t, sc.states(), sc.multipliers().head(a.num_multipliers()),
                               columns, violation));
      tr.max_violation = std::max(tr.max_violation, violation);
      progress.update(t);
    }
    tr.events = sc.events();
    tr.solver_stats = "IDA " + std::to_string(sc.num_steps()) + " steps, " +
                      std::to_string(sc.num_residual_evaluations()) + " residuals, " +
                      std::to_string(sc.num_jacobian_evaluations()) + " Jacobians, " +
                      std::to_string(tr.events.size()) + " state events";
  } else {
    coupling::CoSimulationOptions co;
    co.step = o.step;
    co.scheme =
        o.held_interface ? coupling::InterfaceScheme::held : coupling::InterfaceScheme::ramp;
    co.max_step_multiple =
        o.max_macro_step > 0.0 ? static_cast<int>(std::lround(o.max_macro_step / o.step)) : 1;
    coupling::CoSimulation cs(a, co);
    cs.initialize(0.0, x0);
    // Without --var columns the probes come from the port outputs of the co-simulation's
    // steps: at a step's end, or interpolated inside a longer one (--max-macro-step,
    // CoSimulation::probes_at). A column may be a port force, which the co-simulation views hold
    // as the ramp's start, so with any the model-exchange instances are set to the step's end
    // (states and reactions) and read; --max-macro-step refuses columns.
    double unused = 0.0;  // the co-simulation reports its own violation after each step
    auto row = [&](double t) {
      if (!columns.empty())
        return sample(a, cs.time(), cs.states(), cs.multipliers(), columns, unused);
      const coupling::OutputSample s = cs.probes_at(t);
      std::vector<double> r{t};
      r.insert(r.end(), s.probe_motion.data(), s.probe_motion.data() + s.probe_motion.size());
      return r;
    };
    tr.rows.push_back(row(0.0));
    for (long k = 1; k <= steps; ++k) {
      const double t = k * o.step;
      while (cs.time() < t - 1e-9 * o.step) {
        cs.step();
        tr.max_violation = std::max(tr.max_violation, cs.constraint_violation());
      }
      tr.rows.push_back(row(t));
      progress.update(t);
    }
    tr.solver_stats = std::to_string(cs.num_subsystem_steps()) + " component steps";
    if (co.max_step_multiple > 1) {
      std::ostringstream w;
      w << ", macro step up to " << o.max_macro_step << " s, " << cs.macro_step() << " s at the end";
      tr.solver_stats += w.str();
    }
  }
  tr.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return tr;
}

// Prints each "mowersim: warning: ..." line on stderr.
void warn(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::fprintf(stderr, "mowersim: warning: %s\n", w.c_str());
}

// Options that do nothing in the chosen coupling are refused, not silently ignored.
void check_coupling_options(bool strong, bool cosim, bool interface_given, bool tolerances_given,
                            const char* coupling_name) {
  if (interface_given && !cosim) {
    throw UsageError(std::string("--interface picks the co-simulation's reaction scheme and does "
                                 "nothing with --coupling ") +
                     coupling_name + "; drop it or use --coupling cosim");
  }
  if (tolerances_given && !strong) {
    throw UsageError(std::string("--rtol/--atol are the strong coupling's IDA tolerances and do "
                                 "nothing with --coupling ") +
                     coupling_name +
                     " (its accuracy is set by --step); drop them or use --coupling strong");
  }
}

// --max-macro-step: co-simulation, ramp scheme, no --var columns, and 2^k times --step.
void check_max_macro_step(const SimulateOptions& o) {
  if (o.max_macro_step == 0.0) return;
  const double ratio = o.max_macro_step / o.step;
  const long k = std::lround(std::log2(std::max(ratio, 1.0)));
  const bool power_of_two =
      ratio >= 1.0 && k <= 20 && std::abs(ratio - std::ldexp(1.0, static_cast<int>(k))) <= 1e-9 * ratio;
  if (!power_of_two) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "--max-macro-step %g s must be --step %g s times a power of two (or 0: fixed)",
                  o.max_macro_step, o.step);
    throw UsageError(buf);
  }
  if (o.coupling != Coupling::cosim || o.held_interface) {
    throw UsageError("--max-macro-step is the co-simulation's macro-step control with the ramp "
                     "interface; drop it or use --coupling cosim --interface ramp");
  }
  if (!o.variables.empty()) {
    throw UsageError("--max-macro-step interpolates the probes between macro steps; --var "
                     "columns cannot be, drop one of them");
  }
}

void check_tolerances(double rtol, double atol) {
  if (!(rtol > 0.0 && rtol < 1.0)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "--rtol must be in (0, 1), got %g", rtol);
    throw UsageError(buf);
  }
  if (!(atol > 0.0)) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "--atol must be positive, got %g", atol);
    throw UsageError(buf);
  }
}

// One row per located state event: when, which component, which indicator, which way.
std::string events_csv(const std::vector<coupling::StateEvent>& events) {
  std::ostringstream s;
  s.precision(15);
  s << "time_s,component,indicator,direction,description\n";
  for (const auto& e : events) {
    s << e.time << "," << e.component << "," << e.indicator << ","
      << (e.rising ? "rising" : "falling") << ",\"" << e.description << "\"\n";
  }
  return s.str();
}

std::string csv(const Trace& t) {
  std::ostringstream s;
  s.precision(12);
  for (std::size_t i = 0; i < t.columns.size(); ++i) s << (i ? "," : "") << t.columns[i];
  s << "\n";
  for (const auto& r : t.rows) {
    for (std::size_t i = 0; i < r.size(); ++i) s << (i ? "," : "") << r[i];
    s << "\n";
  }
  return s.str();
}

}  // namespace

namespace {

// The system read and loaded, its joints checked (warnings printed): what every command on a
// .ssd does first, after its options and output folder are checked.
std::unique_ptr<Assembly> load_checked(const std::filesystem::path& ssd, bool accept_offsets,
                                       system::SystemSpec& spec) {
  spec = system::read_ssd(ssd);
  check_system(spec);
  auto a = load_assembly(spec);
  warn(check_joint_offsets(spec, *a, accept_offsets));
  return a;
}

}  // namespace

int simulate(const SimulateOptions& o) {
  check_stop_time(o.stop_time, o.step);
  const bool strong = o.coupling == Coupling::strong;
  const std::string name = strong ? "strong" : "cosim";
  check_coupling_options(strong, !strong, o.interface_given, o.tolerances_given, name.c_str());
  check_tolerances(o.rtol, o.atol);
  check_max_macro_step(o);
  check_input_file(o.ssd, "system file");
  check_output_folder(o.out);
  system::SystemSpec spec;
  auto a = load_checked(o.ssd, o.accept_offsets, spec);
  const std::vector<Column> columns = resolve_variables(*a, o.variables);
  Eigen::VectorXd x0 = a->start_states();
  if (o.from_equilibrium) x0 = coupling::solve_static_equilibrium(*a, x0).x;
  const Trace t = run(*a, o, x0, columns);
  io::write_file_atomically(o.out / (name + ".csv"), csv(t));
  if (strong) io::write_file_atomically(o.out / "strong_events.csv", events_csv(t.events));
  // The page of the folder's time histories (docs/report.md): a strong and a co-simulation run
  // written to one folder are overlaid.
  report::write_report({o.out}, o.out / "report.html");
  std::printf("%s: %zu samples to %s, max constraint violation %.3g m, %.2f s wall (%s)\n",
              name.c_str(), t.rows.size(), (o.out / (name + ".csv")).c_str(), t.max_violation,
              t.wall_s, t.solver_stats.c_str());
  return 0;
}

namespace {
std::string modes_table(const std::vector<coupling::Mode>& modes) {
  std::ostringstream s;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%5s %14s %12s %12s\n", "mode", "frequency_Hz", "damping",
                "residual");
  s << buf;
  int k = 0;
  for (const auto& m : modes) {
    if (m.rigid) {
      std::snprintf(buf, sizeof buf, "%5d %14s %12s %12.2e\n", ++k, "rigid (0)", "-", m.residual);
    } else {
      std::snprintf(buf, sizeof buf, "%5d %14.4f %12.5f %12.2e\n", ++k, m.natural_frequency_hz,
                    m.damping_ratio, m.residual);
    }
    s << buf;
  }
  return s.str();
}
}  // namespace

int linearize(const LinearizeOptions& o) {
  check_input_file(o.ssd, "system file");
  check_output_folder(o.out);
  system::SystemSpec spec;
  auto a = load_checked(o.ssd, o.accept_offsets, spec);
  const auto eq = coupling::solve_static_equilibrium(*a, a->start_states());
  const coupling::Descriptor d = coupling::linearize(*a, 0.0, eq.x, eq.lambda);
  coupling::write_descriptor(d, o.out);
  const auto modes = coupling::compute_modes(d);
  coupling::write_modes(modes, o.out / "modes.json");
  std::fputs(modes_table(modes).c_str(), stdout);
  std::printf("descriptor (%d states, %d multipliers) and modes written to %s\n", d.num_states,
              d.num_multipliers, o.out.c_str());
  return 0;
}

int linearize(const std::filesystem::path& ssd, const std::filesystem::path& out) {
  return linearize(LinearizeOptions{.ssd = ssd, .out = out});
}

namespace {

// summary.txt and stdout as the analysis goes: each part printed (and flushed) when it is known,
// and summary.txt rewritten with everything so far plus a line saying what is still running, so
// that a run stopped during the transient leaves the statics and modes, marked incomplete.
class Report {
 public:
  explicit Report(std::filesystem::path file) : file_(std::move(file)) {}
  std::ostringstream& text() { return text_; }
  // Prints what was added since the last call and rewrites the file with `pending` appended.
  void publish(const std::string& pending = {}, bool print = true) {
    const std::string all = text_.str();
    if (print) {
      std::fputs(all.c_str() + printed_, stdout);
      std::fflush(stdout);
      printed_ = all.size();
    }
    io::write_file_atomically(file_, pending.empty() ? all : all + "\n" + pending + "\n");
  }

 private:
  std::filesystem::path file_;
  std::ostringstream text_;
  std::size_t printed_ = 0;
};

void print_transient(std::ostringstream& s, const char* what, const Trace& t) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "  %s: %.2f s wall, max constraint violation %.2e m (%s)\n", what,
                t.wall_s, t.max_violation, t.solver_stats.c_str());
  s << buf;
}

int analyze_steps(const AnalyzeOptions& o, const system::SystemSpec& spec, Assembly& assembly,
                  Report& report);

}  // namespace

int analyze(const AnalyzeOptions& o) {
  const char* coupling_name = o.strong && o.cosim ? "both" : o.strong ? "strong" : "cosim";
  if (o.transient) {
    check_stop_time(o.stop_time, o.step);
    check_coupling_options(o.strong, o.cosim, o.interface_given, o.tolerances_given, coupling_name);
    check_tolerances(o.rtol, o.atol);
  }
  check_input_file(o.ssd, "system file");
  check_output_folder(o.out);
  system::SystemSpec spec;
  auto a = load_checked(o.ssd, o.accept_offsets, spec);
  Report report(o.out / "summary.txt");
  try {
    return analyze_steps(o, spec, *a, report);
  } catch (const std::exception& e) {
    // The parts known so far stay in summary.txt, followed by the failure (printed on stderr by
    // main, once).
    report.text() << "\nfailed: " << e.what() << "\n";
    report.publish({}, false);
    throw;
  }
}

int analyze(const std::filesystem::path& ssd, const std::filesystem::path& out, double stop_time) {
  return analyze(AnalyzeOptions{.ssd = ssd, .out = out, .stop_time = stop_time});
}

namespace {

// analyze's work once the options, files and joints are checked; each part published on `report`
// as soon as it is known.
int analyze_steps(const AnalyzeOptions& o, const system::SystemSpec& spec, Assembly& assembly,
                  Report& report) {
  Assembly* a = &assembly;
  auto& r = report.text();
  r << "mowersim analyze " << o.ssd.string() << "\n\n";
  r << a->subsystems().size() << " components, " << a->num_states() << " states, "
    << a->num_multipliers() << " independent joint rows";
  if (!a->dropped_rows().empty())
    r << " (" << a->dropped_rows().size() << " redundant rows dropped)";
  r << ", " << a->num_probes() << " probes\n\n";
  report.publish("Static equilibrium: running");

  // 1. Static equilibrium under gravity.
  const auto eq = coupling::solve_static_equilibrium(*a, a->start_states());
  a->derivatives(0.0, eq.x, eq.lambda);
  const Eigen::VectorXd sag = a->probe_rows() * a->port_motions();
  r << "Static equilibrium (" << eq.iterations << " Newton iterations, residual " << eq.residual
    << "):\n";
  for (int i = 0; i < sag.size(); ++i) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "  %-4s %10.4f mm\n", a->probe_names()[i].c_str(), sag[i] * 1e3);
    r << buf;
  }
  report.publish("Modes: running");

  // 2. Linearized modes at the equilibrium.
  const coupling::Descriptor d = coupling::linearize(*a, 0.0, eq.x, eq.lambda);
  coupling::write_descriptor(d, o.out / "linearized");
  const auto modes = coupling::compute_modes(d);
  coupling::write_modes(modes, o.out / "linearized" / "modes.json");
  r << "\nModes at the static equilibrium:\n" << modes_table(modes);
  std::string files = "linearized/{E,A,B,C}.mtx, linearized/index.json, linearized/modes.json";
  if (!o.transient) {
    r << "\nTransient: not run (--no-transient)\n\nFiles: " << files << "\n";
    report.publish();
    std::printf("results written to %s\n", o.out.c_str());
    return 0;
  }

  // 3. A transient under gravity with the chosen couplings, from the reference (undeformed)
  // pose or the equilibrium.
  char buf[1024];
  const char* from = o.from_equilibrium ? "from the static equilibrium (stays at rest)"
                                        : "released under gravity from the reference pose";
  std::snprintf(buf, sizeof buf, "\nTransient, %g s %s, every %g s:\n", o.stop_time, from, o.step);
  r << buf;
  const std::string pending = "Transient: running (this file is rewritten when it ends)";
  report.publish(pending);
  SimulateOptions so;
  so.ssd = o.ssd;
  so.stop_time = o.stop_time;
  so.step = o.step;
  so.held_interface = o.held_interface;
  so.rtol = o.rtol;
  so.atol = o.atol;
  Trace strong, cosim;
  {
    if (o.strong) {
      so.coupling = Coupling::strong;
      strong = run(*a, so, o.from_equilibrium ? eq.x : a->start_states(), {});
      io::write_file_atomically(o.out / "transient_strong.csv", csv(strong));
      print_transient(r, "strong coupling (IDA + KLU)", strong);
      files += ", transient_strong.csv";
      report.publish(o.cosim ? pending : std::string());
    }
    if (o.cosim) {
      auto b = load_assembly(spec);  // a fresh assembly: co-simulation instances from the start values
      so.coupling = Coupling::cosim;
      cosim = run(*b, so, o.from_equilibrium ? eq.x : b->start_states(), {});
      io::write_file_atomically(o.out / "transient_cosim.csv", csv(cosim));
      std::snprintf(buf, sizeof buf, "co-simulation (%g ms, implicit, %s interface)", o.step * 1e3,
                    o.held_interface ? "held" : "ramp");
      print_transient(r, buf, cosim);
      files += ", transient_cosim.csv";
    }
  }
  if (o.strong && o.cosim) {
    double peak = 0.0, diff = 0.0;
    for (std::size_t i = 0; i < strong.rows.size() && i < cosim.rows.size(); ++i) {
      for (std::size_t c = 1; c < strong.columns.size(); ++c) {
        peak = std::max(peak, std::abs(strong.rows[i][c]));
        diff = std::max(diff, std::abs(strong.rows[i][c] - cosim.rows[i][c]));
      }
    }
    std::snprintf(buf, sizeof buf,
                  "  largest probe difference %.3e m = %.3f %% of the peak %.3e m\n", diff,
                  peak > 0.0 ? 100.0 * diff / peak : 0.0, peak);
    r << buf;
  }
  // The page (docs/report.md): the probes' time histories, the runs overlaid; summary.txt is
  // published first, so that the page carries the finished summary.
  r << "\nFiles: " << files << ", report.html, report.json\n";
  report.publish();
  report::write_report({o.out}, o.out / "report.html");
  std::printf("results written to %s\n", o.out.c_str());
  return 0;
}

}  // namespace

}  // namespace mowersim::cli
