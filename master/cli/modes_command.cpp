#include "master/cli/modes_command.hpp"

#include <fnmatch.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "master/cli/checks.hpp"
#include "master/cli/commands.hpp"
#include "master/coupling/assembly.hpp"
#include "master/coupling/fmu_subsystem.hpp"
#include "master/coupling/statics.hpp"
#include "master/io/atomic_file.hpp"
#include "master/report/report.hpp"
#include "master/system/ssd_reader.hpp"

namespace mowersim::cli {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string fmu_kind(const system::ComponentSpec& c) { return c.fmu.stem().string(); }
bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

std::vector<std::string> default_chassis(const system::SystemSpec& spec) {
  std::vector<std::string> out;
  for (const auto& c : spec.components) {
    const std::string k = fmu_kind(c);
    if (starts_with(k, "TimoshenkoBeam") || starts_with(k, "CraigBamptonPlate")) out.push_back(c.name);
  }
  if (out.empty()) {
    for (const auto& c : spec.components) {
      if (!starts_with(fmu_kind(c), "Tire") && !starts_with(fmu_kind(c), "Shaker")) out.push_back(c.name);
    }
  }
  return out;
}

ModalSolution solve_named_modes(const system::SystemSpec& spec, double fmax_hz,
                                const std::vector<std::string>& chassis) {
  ModalSolution r;
  r.chassis = chassis.empty() ? default_chassis(spec) : chassis;
  for (const auto& c : r.chassis) {
    bool found = false;
    for (const auto& s : spec.components) found = found || s.name == c;
    if (!found) throw std::runtime_error("--chassis: no component '" + c + "' in " + spec.file.string());
  }
  auto t0 = Clock::now();
  const auto owned = load_assembly(spec);
  coupling::Assembly& a = *owned;
  check_joint_offsets(spec, a, false);  // throws for ports apart in the reference pose
  r.load_s = since(t0);
  t0 = Clock::now();
  const auto eq = coupling::solve_static_equilibrium(a, a.start_states());
  r.statics_s = since(t0);
  r.statics_iterations = eq.iterations;
  // Weight carried by the wheels: the vertical reactions of the joints on the tire hubs.
  t0 = Clock::now();
  r.descriptor = coupling::linearize(a, 0.0, eq.x, eq.lambda);
  {
    a.derivatives(0.0, eq.x, eq.lambda);
    const Eigen::VectorXd w = a.g().transpose() * eq.lambda;  // port wrenches from the joints
    for (std::size_t s = 0; s < a.subsystems().size(); ++s) {
      if (!starts_with(fmu_kind(spec.components[s]), "Tire")) continue;
      // The wheel's own weight goes straight to the ground (Tire parameter wheel_mass, 6 kg
      // unless the system sets it).
      double wheel_mass = 6.0;
      for (const auto& p : spec.components[s].parameters) {
        if (p.name == "wheel_mass") wheel_mass = p.real;
      }
      r.total_weight_n += wheel_mass * 9.80665;
      for (std::size_t k = 0; k < a.subsystems()[s]->ports().size(); ++k) {
        r.total_weight_n -= w[6 * (a.port_offset(static_cast<int>(s)) + static_cast<int>(k)) + 2];
      }
    }
  }
  r.linearize_s = since(t0);
  t0 = Clock::now();
  coupling::SparseModalOptions mo;
  mo.fmax_hz = fmax_hz;
  const auto modes = coupling::sparse_modes(r.descriptor, mo);
  r.eigen_s = since(t0);
  t0 = Clock::now();
  for (const auto& m : modes) r.modes.push_back({m, coupling::name_mode(r.descriptor, m, r.chassis)});
  r.naming_s = since(t0);
  return r;
}


std::vector<int> match_by_name(const std::vector<std::string>& reference, const std::vector<NamedMode>& ours) {
  std::vector<int> out;
  std::map<std::string, int> seen;
  for (const auto& name : reference) {
    int k = seen[name]++, found = -1;
    for (int i = 0; i < static_cast<int>(ours.size()); ++i) {
      if (ours[i].name.name == name && k-- == 0) {
        found = i;
        break;
      }
    }
    out.push_back(found);
  }
  return out;
}

namespace {

nlohmann::json complex_array(const Eigen::VectorXcd& v) {
  nlohmann::json re = nlohmann::json::array(), im = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) re.push_back(v[i].real()), im.push_back(v[i].imag());
  return {{"re", re}, {"im", im}};
}

// Ports shown as nodes: every connected port, and every port of the chassis (all beam nodes).
std::vector<int> shown_ports(const ModalSolution& s) {
  std::vector<int> out;
  const auto& ports = s.descriptor.ports;
  for (int p = 0; p < static_cast<int>(ports.size()); ++p) {
    const bool chassis = std::find(s.chassis.begin(), s.chassis.end(), ports[p].component) != s.chassis.end();
    if (ports[p].connected || chassis) out.push_back(p);
  }
  return out;
}

nlohmann::json modes_json(const system::SystemSpec& spec, const ModalSolution& s, double fmax) {
  nlohmann::json j;
  j["format"] = "mowersim-modes";
  j["format_version"] = 1;
  j["system"] = spec.file.string();
  j["fmax_hz"] = fmax;
  j["chassis"] = s.chassis;
  j["shape_convention"] =
      "complex port motions [ux, uy, uz, rx, ry, rz] (m, rad) scaled so that the largest translation is 1 + 0i";
  const std::vector<int> shown = shown_ports(s);
  nlohmann::json nodes = nlohmann::json::array();
  for (int p : shown) {
    const auto& port = s.descriptor.ports[p];
    nodes.push_back({{"id", port.component + "." + port.port},
                     {"component", port.component},
                     {"port", port.port},
                     {"position_m", {port.position.x(), port.position.y(), port.position.z()}}});
  }
  j["nodes"] = nodes;
  nlohmann::json probes = nlohmann::json::array();
  for (const auto& p : spec.probes) {
    probes.push_back({{"name", p.name},
                      {"node", p.at.component + "." + p.at.port},
                      {"direction", {p.direction.x(), p.direction.y(), p.direction.z()}}});
  }
  j["probes"] = probes;
  nlohmann::json modes = nlohmann::json::array();
  int index = 0;
  for (const auto& nm : s.modes) {
    const auto& m = nm.mode;
    const Eigen::VectorXcd y = coupling::port_shape(s.descriptor, m);
    // The probe readings with the same scaling as the port shape.
    const Eigen::VectorXcd raw = s.descriptor.port_motion.cast<std::complex<double>>() * m.shape;
    std::complex<double> scale = 1.0;
    for (int i = 0; i < raw.size(); ++i) {
      if (std::abs(raw[i]) > 0.0 && std::abs(y[i]) > 0.0) {
        scale = y[i] / raw[i];
        break;
      }
    }
    const Eigen::VectorXcd probe = scale * (s.descriptor.c.cast<std::complex<double>>() * m.shape);
    Eigen::VectorXcd nodes_shape(6 * shown.size());
    for (std::size_t k = 0; k < shown.size(); ++k) nodes_shape.segment<6>(6 * k) = y.segment<6>(6 * shown[k]);
    modes.push_back({{"index", ++index},
                     {"name", nm.name.name},
                     {"clarity", nm.name.clarity},
                     {"rigid_share", nm.name.rigid_share},
                     {"evidence", nm.name.evidence},
                     {"frequency_hz", m.natural_frequency_hz},
                     {"damped_frequency_hz", m.damped_frequency_hz},
                     {"damping_ratio", m.damping_ratio},
                     {"eigenvalue", {m.eigenvalue.real(), m.eigenvalue.imag()}},
                     {"residual", m.residual},
                     {"probe_shape", complex_array(probe)},
                     {"node_shape", complex_array(nodes_shape)}});
  }
  j["modes"] = modes;
  return j;
}

std::string modes_csv(const ModalSolution& s) {
  std::ostringstream o;
  o.precision(10);
  o << "index,name,frequency_hz,damping_ratio\n";
  int i = 0;
  for (const auto& m : s.modes) o << ++i << "," << m.name.name << "," << m.mode.natural_frequency_hz << "," << m.mode.damping_ratio << "\n";
  return o.str();
}

std::string table(const ModalSolution& s) {
  std::ostringstream o;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%5s  %-22s %11s %9s %8s %9s\n", "mode", "name", "freq_Hz", "damping", "clarity", "residual");
  o << buf;
  int i = 0;
  for (const auto& m : s.modes) {
    std::snprintf(buf, sizeof buf, "%5d  %-22s %11.4f %9.4f %8.2f %9.1e\n", ++i, m.name.name.c_str(),
                  m.mode.natural_frequency_hz, m.mode.damping_ratio, m.name.clarity, m.mode.residual);
    o << buf;
  }
  return o.str();
}

std::string reference_table(const ModalTable& ref, const ModalSolution& s) {
  const std::vector<int> match = match_by_name(ref.modes, s.modes);
  std::ostringstream o;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-10s %10s", "mode", "ours_Hz");
  o << buf;
  for (const auto& c : ref.columns) {
    std::snprintf(buf, sizeof buf, " %10s %8s", c.c_str(), "diff");
    o << buf;
  }
  o << "\n";
  for (std::size_t r = 0; r < ref.modes.size(); ++r) {
    const double ours = match[r] >= 0 ? s.modes[match[r]].mode.natural_frequency_hz : NAN;
    std::snprintf(buf, sizeof buf, "%-10s %10s", ref.modes[r].c_str(), match[r] >= 0 ? fmt("%.3f", ours).c_str() : "missing");
    o << buf;
    for (std::size_t c = 0; c < ref.columns.size(); ++c) {
      const double v = ref.values[r][c];
      std::snprintf(buf, sizeof buf, " %10.3f %7.1f%%", v, match[r] >= 0 ? 100.0 * (ours - v) / v : NAN);
      o << buf;
    }
    o << "\n";
  }
  return o.str();
}

// Shapes of a modes.json at the given node ids (3 translations each), one column per mode.
Eigen::MatrixXcd shapes_at(const nlohmann::json& j, const std::vector<std::string>& ids) {
  std::map<std::string, int> where;
  for (std::size_t k = 0; k < j.at("nodes").size(); ++k) where[j["nodes"][k].at("id").get<std::string>()] = static_cast<int>(k);
  Eigen::MatrixXcd out(3 * ids.size(), j.at("modes").size());
  for (std::size_t m = 0; m < j["modes"].size(); ++m) {
    const auto& re = j["modes"][m].at("node_shape").at("re");
    const auto& im = j["modes"][m].at("node_shape").at("im");
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const int k = where.at(ids[i]);
      for (int c = 0; c < 3; ++c) out(3 * i + c, m) = {re.at(6 * k + c).get<double>(), im.at(6 * k + c).get<double>()};
    }
  }
  return out;
}

}  // namespace

int modes(const ModesOptions& o) {
  check_positive_option("--fmax", o.fmax_hz, "Hz");
  check_input_file(o.ssd, "system file");
  if (!o.reference.empty()) check_input_file(o.reference, "reference table");
  if (!o.compare.empty()) check_input_file(o.compare, "modes file");
  check_output_folder(o.out);
  const auto start = Clock::now();
  const system::SystemSpec spec = system::read_ssd(o.ssd);
  check_system(spec);
  const ModalSolution s = solve_named_modes(spec, o.fmax_hz, o.chassis);
  const double wall = since(start);
  std::ostringstream report;
  report << "mowersim modes " << o.ssd.string() << " --fmax " << o.fmax_hz << "\n";
  report << spec.components.size() << " components, " << s.descriptor.num_states << " states, "
         << s.descriptor.num_multipliers << " joint rows; static equilibrium in " << s.statics_iterations
         << " Newton iterations; tires carry " << fmt("%.2f", s.total_weight_n) << " N ("
         << fmt("%.3f", s.total_weight_n / 9.80665) << " kg)\n\n";
  report << table(s);
  double worst = 0.0;
  for (const auto& m : s.modes) worst = std::max(worst, m.mode.residual);
  report << "largest eigen-residual |(A - s E) z| / (|A|_F |z|): " << fmt("%.2e", worst) << "\n";
  if (!o.reference.empty()) {
    report << "\nAgainst " << o.reference.string() << " (modes matched by name, in order):\n"
           << reference_table(read_modal_table(o.reference), s);
  }
  nlohmann::json j = modes_json(spec, s, o.fmax_hz);
  if (o.dense) {
    const auto t = Clock::now();
    coupling::SparseModalOptions dense_options;
    dense_options.fmax_hz = o.fmax_hz;
    const auto dense = coupling::dense_modes(s.descriptor, dense_options);
    const double dense_s = since(t);
    double worst_rel = 0.0, worst_damping = 0.0;
    int compared = 0;
    for (const auto& m : s.modes) {
      if (m.mode.rigid) continue;
      double best = 1e300, damping = 0.0;
      for (const auto& dm : dense) {
        const double d = std::abs(dm.natural_frequency_hz - m.mode.natural_frequency_hz);
        if (!dm.rigid && d < best) best = d, damping = std::abs(dm.damping_ratio - m.mode.damping_ratio);
      }
      worst_rel = std::max(worst_rel, best / m.mode.natural_frequency_hz);
      worst_damping = std::max(worst_damping, damping);
      ++compared;
    }
    int dense_in_band = 0;
    for (const auto& dm : dense) dense_in_band += !dm.rigid && dm.natural_frequency_hz <= o.fmax_hz;
    int sparse_in_band = 0;
    for (const auto& m : s.modes) sparse_in_band += !m.mode.rigid;
    report << "\nDense modes in the band (Hz, damping):";
    for (const auto& dm : dense) {
      if (!dm.rigid && dm.natural_frequency_hz <= o.fmax_hz) report << " " << fmt("%.4f", dm.natural_frequency_hz) << " (" << fmt("%.4f", dm.damping_ratio) << ")";
    }
    report << "\nDense check (" << fmt("%.2f", dense_s) << " s): " << dense_in_band << " elastic modes in the band "
           << "(sparse: " << sparse_in_band << "), largest relative frequency difference "
           << fmt("%.2e", worst_rel) << " over " << compared << " modes, largest damping-ratio difference "
           << fmt("%.2e", worst_damping) << "\n";
    j["dense_check"] = {{"seconds", dense_s}, {"max_relative_difference", worst_rel},
                        {"max_damping_ratio_difference", worst_damping},
                        {"dense_modes_in_band", dense_in_band}, {"sparse_modes_in_band", sparse_in_band}};
  }
  if (!o.compare.empty()) {
    std::ifstream in(o.compare);
    if (!in) throw std::runtime_error("--compare: cannot read " + o.compare.string());
    nlohmann::json other;
    try {
      other = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      throw std::runtime_error("--compare: " + o.compare.string() + ": " + e.what());
    }
    std::vector<std::string> common;
    std::map<std::string, bool> theirs;
    for (const auto& n : other.at("nodes")) theirs[n.at("id").get<std::string>()] = true;
    for (const auto& n : j["nodes"]) {
      if (theirs.count(n["id"].get<std::string>())) common.push_back(n["id"].get<std::string>());
    }
    if (common.empty()) throw std::runtime_error("--compare: no node in common with " + o.compare.string());
    const Eigen::MatrixXd m = coupling::mac(shapes_at(j, common), shapes_at(other, common));
    std::ostringstream csv;
    csv << "ours\\theirs";
    for (const auto& om : other["modes"]) csv << "," << om["index"].get<int>() << ":" << om["name"].get<std::string>();
    csv << "\n";
    for (int r = 0; r < m.rows(); ++r) {
      csv << j["modes"][r]["index"].get<int>() << ":" << j["modes"][r]["name"].get<std::string>();
      for (int c = 0; c < m.cols(); ++c) csv << "," << fmt("%.4f", m(r, c));
      csv << "\n";
    }
    io::write_file_atomically(o.out / "mac.csv", csv.str());
    report << "\nMAC against " << o.compare.string() << " on " << common.size() << " common nodes: " << (o.out / "mac.csv").string() << "\n";
  }
  if (o.export_matrices) coupling::write_descriptor(s.descriptor, o.out / "matrices");
  report << "\ntime: " << fmt("%.3f", wall) << " s (loading " << fmt("%.3f", s.load_s) << ", statics " << fmt("%.3f", s.statics_s)
         << ", linearization " << fmt("%.3f", s.linearize_s) << ", eigen-solution " << fmt("%.3f", s.eigen_s) << ", names "
         << fmt("%.3f", s.naming_s) << ")\n";
  io::write_file_atomically(o.out / "modes.csv", modes_csv(s));
  io::write_file_atomically(o.out / "modes.json", j.dump(1) + "\n");
  io::write_file_atomically(o.out / "summary.txt", report.str());
  // The page of these results (docs/report.md), from the files just written (modes.json from
  // memory: the same content, without parsing its megabyte again).
  report::ReportOptions page;
  page.reference = o.reference;
  page.first_modes_json = &j;
  report::write_report({o.out}, o.out / "report.html", page);
  std::fputs(report.str().c_str(), stdout);
  std::printf("results written to %s (report.html: the page)\n", o.out.c_str());
  return 0;
}

void add_modes_command(CLI::App& app, ModesOptions& o, CLI::App*& cmd) {
  cmd = app.add_subcommand("modes", "Modes of a system up to --fmax at its static equilibrium (sparse shift-invert), named from their shapes");
  cmd->add_option("system", o.ssd, "System structure file (.ssd)")->required();
  cmd->add_option("--fmax", o.fmax_hz, "Upper end of the band, Hz")->capture_default_str();
  cmd->add_option("--out", o.out, "Output folder (modes.csv, modes.json, summary.txt)")->capture_default_str();
  cmd->add_flag("--dense", o.dense, "Also solve with the dense eigen-solver and compare");
  cmd->add_flag("--export-matrices", o.export_matrices, "Write E, A, B, C (Matrix Market) and index.json to OUT/matrices");
  cmd->add_option("--reference", o.reference, "Modal table CSV (mode,<column>_hz,...) to compare with, e.g. vehicles/mtr122/table2.csv");
  cmd->add_option("--compare", o.compare, "Another modes.json: MAC between its shapes and ours (OUT/mac.csv)");
  cmd->add_option("--chassis", o.chassis, "Components of the chassis for the names (default: beams and plates)")->delimiter(',');
}

// ---------------------------------------------------------------------------------------------
// calibrate

namespace {

struct ParameterGroup {
  std::string text;      // as given
  std::string pattern;   // component glob
  std::string parameter;
  double first_guess = NAN;
  std::vector<std::size_t> components;
};

std::vector<ParameterGroup> parse_groups(const system::SystemSpec& spec, const std::vector<std::string>& items) {
  std::vector<ParameterGroup> out;
  for (const auto& item : items) {
    ParameterGroup g;
    g.text = item;
    std::string name = item;
    if (const auto eq = item.find('='); eq != std::string::npos) {
      name = item.substr(0, eq);
      try {
        std::size_t used = 0;
        g.first_guess = std::stod(item.substr(eq + 1), &used);
        if (used != item.size() - eq - 1) throw std::invalid_argument("trailing");
      } catch (const std::exception&) {
        throw std::runtime_error("--parameters " + item + ": the first guess is not a number");
      }
      if (!(g.first_guess > 0.0)) throw std::runtime_error("--parameters " + item + ": the first guess must be positive");
    }
    const auto dot = name.find('.');
    if (dot == std::string::npos) throw std::runtime_error("--parameters " + item + ": expected COMPONENT.PARAMETER");
    g.pattern = name.substr(0, dot);
    g.parameter = name.substr(dot + 1);
    for (std::size_t c = 0; c < spec.components.size(); ++c) {
      if (fnmatch(g.pattern.c_str(), spec.components[c].name.c_str(), 0) == 0) g.components.push_back(c);
    }
    if (g.components.empty()) throw std::runtime_error("--parameters " + item + ": no component matches '" + g.pattern + "'");
    for (std::size_t c : g.components) {
      const auto& ps = spec.components[c].parameters;
      const auto it = std::find_if(ps.begin(), ps.end(), [&](const auto& p) { return p.name == g.parameter; });
      if (it == ps.end() && std::isnan(g.first_guess)) {
        throw std::runtime_error("--parameters " + item + ": component '" + spec.components[c].name +
                                 "' has no value for '" + g.parameter + "' in the system; give a first guess (NAME=VALUE)");
      }
      if (it != ps.end() && it->kind != system::ParameterValue::Kind::real) {
        throw std::runtime_error("--parameters " + item + ": '" + g.parameter + "' is not a Real parameter");
      }
      if (std::isnan(g.first_guess)) {
        g.first_guess = it->real;
        if (!(g.first_guess > 0.0))  // name where the system sets it
          throw std::runtime_error(it->file.string() + ":" + std::to_string(it->line) + ": --parameters " + item +
                                   ": the starting value " + spec.components[c].name + "." + g.parameter + " = " +
                                   fmt("%g", it->real) + " must be positive");
      }
    }
    if (!(g.first_guess > 0.0)) throw std::runtime_error("--parameters " + item + ": the starting value must be positive");
    out.push_back(std::move(g));
  }
  return out;
}

void set_parameter(system::SystemSpec& spec, const ParameterGroup& g, double value) {
  for (std::size_t c : g.components) {
    auto& ps = spec.components[c].parameters;
    auto it = std::find_if(ps.begin(), ps.end(), [&](const auto& p) { return p.name == g.parameter; });
    if (it == ps.end()) {
      system::ParameterValue v;
      v.name = g.parameter;
      ps.push_back(v);
      it = ps.end() - 1;
    }
    it->kind = system::ParameterValue::Kind::real;
    it->real = value;
  }
}

std::string parameter_unit(const std::string& parameter) {
  if (parameter.find("stiffness") != std::string::npos) return "N/m";
  if (parameter.find("mass") != std::string::npos) return "kg";
  return "";
}

}  // namespace

int calibrate(const CalibrateOptions& o) {
  if (o.parameters.empty()) throw std::runtime_error("--parameters: at least one parameter is needed");
  check_positive_option("--fmax", o.fmax_hz, "Hz");
  if (o.max_iterations < 1)
    throw UsageError("--max-iterations must be at least 1, got " + std::to_string(o.max_iterations));
  check_input_file(o.ssd, "system file");
  check_input_file(o.targets, "targets table");
  check_output_folder(o.out);
  const auto start = Clock::now();
  system::SystemSpec spec = system::read_ssd(o.ssd);
  check_system(spec);
  const ModalTable targets = read_modal_table(o.targets);
  int column = -1;
  for (std::size_t c = 0; c < targets.columns.size(); ++c) {
    if (targets.columns[c] == "frequency_hz" || targets.columns[c] == "fe_hz") {
      column = static_cast<int>(c);
      break;
    }
  }
  if (column < 0) throw std::runtime_error(o.targets.string() + ": no column 'frequency_hz' (or 'fe_hz') to fit");
  const std::vector<ParameterGroup> groups = parse_groups(spec, o.parameters);
  const int np = static_cast<int>(groups.size()), nt = static_cast<int>(targets.modes.size());
  if (np > nt) throw std::runtime_error("calibrate: " + std::to_string(np) + " parameters for " + std::to_string(nt) + " targets");
  Eigen::VectorXd target(nt);
  for (int i = 0; i < nt; ++i) target[i] = targets.values[i][column];

  // Residuals: log(f / target) of each target mode matched by name; parameters in log scale.
  int evaluations = 0;
  auto evaluate = [&](const Eigen::VectorXd& logp, Eigen::VectorXd* freq) {
    system::SystemSpec s = spec;
    for (int j = 0; j < np; ++j) set_parameter(s, groups[j], std::exp(logp[j]));
    const ModalSolution sol = solve_named_modes(s, o.fmax_hz);
    ++evaluations;
    const std::vector<int> match = match_by_name(targets.modes, sol.modes);
    Eigen::VectorXd r(nt);
    if (freq) freq->resize(nt);
    for (int i = 0; i < nt; ++i) {
      if (match[i] < 0) {
        std::string found;
        for (const auto& m : sol.modes) found += (found.empty() ? "" : ", ") + m.name.name + " " + fmt("%.2f", m.mode.natural_frequency_hz);
        throw std::runtime_error("calibrate: no mode named '" + targets.modes[i] + "' (occurrence in order) below " +
                                 fmt("%g", o.fmax_hz) + " Hz at the parameters tried; found: " + found);
      }
      const double f = sol.modes[match[i]].mode.natural_frequency_hz;
      r[i] = std::log(f / target[i]);
      if (freq) (*freq)[i] = f;
    }
    return r;
  };

  Eigen::VectorXd logp(np);
  for (int j = 0; j < np; ++j) logp[j] = std::log(groups[j].first_guess);
  Eigen::VectorXd f0;
  Eigen::VectorXd r = evaluate(logp, &f0);
  const Eigen::VectorXd first_freq = f0;
  double cost = r.squaredNorm();
  double mu = 1e-2;  // Levenberg-Marquardt damping, relative to the diagonal of J^T J
  Eigen::MatrixXd jac(nt, np);
  int iterations = 0;
  const double h = 1e-3;  // forward-difference step in log p (0.1 %)
  std::ostringstream history;
  history << "iteration,cost";
  for (const auto& g : groups) history << "," << g.pattern << "." << g.parameter;
  history << "\n0," << cost;
  for (int j = 0; j < np; ++j) history << "," << std::exp(logp[j]);
  history << "\n";
  for (; iterations < o.max_iterations; ++iterations) {
    for (int j = 0; j < np; ++j) {
      Eigen::VectorXd lp = logp;
      lp[j] += h;
      jac.col(j) = (evaluate(lp, nullptr) - r) / h;
    }
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::VectorXd g = jac.transpose() * r;
    bool improved = false;
    const double cost_before = cost;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::MatrixXd lhs = jtj;
      lhs.diagonal() += mu * jtj.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd step = -lhs.ldlt().solve(g);
      const Eigen::VectorXd trial = logp + step.cwiseMax(-0.7).cwiseMin(0.7);  // at most x2 per step
      Eigen::VectorXd rt;
      try {
        rt = evaluate(trial, nullptr);
      } catch (const std::runtime_error&) {
        mu *= 10;
        continue;
      }
      if (rt.squaredNorm() < cost) {
        logp = trial, r = rt, cost = rt.squaredNorm();
        mu = std::max(mu / 10, 1e-9);
        improved = true;
      } else {
        mu *= 10;
      }
    }
    std::fprintf(stderr, "  iteration %d: rms log error %.3e (%d modal solutions)\n", iterations + 1,
                 std::sqrt(cost / nt), evaluations);
    history << iterations + 1 << "," << cost;
    for (int j = 0; j < np; ++j) history << "," << std::exp(logp[j]);
    history << "\n";
    // Stop when no step helps, when the fit is exact, or when a step gains less than 0.1 % of
    // the cost (a least-squares minimum with a residual left: the targets are not all reachable).
    if (!improved || std::sqrt(cost / nt) < 1e-6 || cost > 0.999 * cost_before) break;
  }
  Eigen::VectorXd f1;
  r = evaluate(logp, &f1);
  for (int j = 0; j < np; ++j) {  // sensitivities at the solution
    Eigen::VectorXd lp = logp;
    lp[j] += h;
    jac.col(j) = (evaluate(lp, nullptr) - r) / h;
  }

  // Outputs: the calibrated SSV (every matching component parameter), the fit and the
  // sensitivities d log f / d log p.
  std::ostringstream ssv;
  ssv.precision(10);
  ssv << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- Written by mowersim calibrate from " << o.ssd.filename().string() << " to " << o.targets.filename().string()
      << " (column " << targets.columns[column] << "); report: calibration.md. -->\n"
      << "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"calibrated\">\n"
      << "  <ssv:Parameters>\n";
  for (int j = 0; j < np; ++j) {
    for (std::size_t c : groups[j].components) {
      const std::string unit = parameter_unit(groups[j].parameter);
      ssv << "    <ssv:Parameter name=\"" << spec.components[c].name << "." << groups[j].parameter << "\"><ssv:Real value=\""
          << std::exp(logp[j]) << "\"" << (unit.empty() ? "" : " unit=\"" + unit + "\"") << "/></ssv:Parameter>\n";
    }
  }
  ssv << "  </ssv:Parameters>\n</ssv:ParameterSet>\n";

  std::ostringstream md;
  md << "# Calibration of " << o.ssd.string() << "\n\n"
     << "Targets: " << o.targets.string() << ", column `" << targets.columns[column] << "`; residuals log(f / target); "
     << "Levenberg-Marquardt in log p, forward differences of " << h << " in log p; " << iterations << " iterations, "
     << evaluations << " modal solutions, " << fmt("%.1f", since(start)) << " s.\n\n"
     << "| parameter | first guess | calibrated | ratio |\n| --- | --- | --- | --- |\n";
  for (int j = 0; j < np; ++j) {
    md << "| " << groups[j].pattern << "." << groups[j].parameter << " | " << fmt("%.6g", groups[j].first_guess) << " | "
       << fmt("%.6g", std::exp(logp[j])) << " | " << fmt("%.3f", std::exp(logp[j]) / groups[j].first_guess) << " |\n";
  }
  md << "\n| mode | target Hz | first guess Hz | calibrated Hz | error |\n| --- | --- | --- | --- | --- |\n";
  for (int i = 0; i < nt; ++i) {
    md << "| " << targets.modes[i] << " | " << fmt("%.3f", target[i]) << " | " << fmt("%.3f", first_freq[i]) << " | "
       << fmt("%.3f", f1[i]) << " | " << fmt("%+.2f", 100.0 * (f1[i] / target[i] - 1.0)) << " % |\n";
  }
  md << "\nSensitivities d log f / d log p at the calibrated point (0.5: f grows as the square root of p):\n\n| mode |";
  for (const auto& g : groups) md << " " << g.pattern << "." << g.parameter << " |";
  md << "\n| --- |";
  for (int j = 0; j < np; ++j) md << " --- |";
  md << "\n";
  for (int i = 0; i < nt; ++i) {
    md << "| " << targets.modes[i] << " |";
    for (int j = 0; j < np; ++j) md << " " << fmt("%.3f", jac(i, j)) << " |";
    md << "\n";
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jac);
  md << "\nSingular values of the sensitivity matrix: ";
  for (int j = 0; j < svd.singularValues().size(); ++j) md << (j ? ", " : "") << fmt("%.3g", svd.singularValues()[j]);
  md << " (a small one means a combination of parameters the targets cannot determine).\n";

  nlohmann::json js;
  js["system"] = o.ssd.string();
  js["targets"] = o.targets.string();
  js["iterations"] = iterations;
  js["evaluations"] = evaluations;
  js["rms_log_error"] = std::sqrt(r.squaredNorm() / nt);
  for (int j = 0; j < np; ++j) {
    js["parameters"].push_back({{"name", groups[j].pattern + "." + groups[j].parameter},
                                {"first_guess", groups[j].first_guess},
                                {"value", std::exp(logp[j])}});
  }
  for (int i = 0; i < nt; ++i) {
    nlohmann::json row = {{"mode", targets.modes[i]}, {"target_hz", target[i]}, {"first_guess_hz", first_freq[i]}, {"calibrated_hz", f1[i]}};
    for (int j = 0; j < np; ++j) row["sensitivity"].push_back(jac(i, j));
    js["fit"].push_back(row);
  }
  io::write_file_atomically(o.out / "calibrated.ssv", ssv.str());
  io::write_file_atomically(o.out / "calibration.md", md.str());
  io::write_file_atomically(o.out / "calibration.json", js.dump(2) + "\n");
  io::write_file_atomically(o.out / "history.csv", history.str());
  std::fputs(md.str().c_str(), stdout);
  std::printf("calibrated parameters written to %s\n", (o.out / "calibrated.ssv").c_str());
  return 0;
}

void add_calibrate_command(CLI::App& app, CalibrateOptions& o, CLI::App*& cmd) {
  cmd = app.add_subcommand("calibrate", "Fit parameters of a system to target modal frequencies (writes a calibrated .ssv and a report)");
  cmd->add_option("system", o.ssd, "System structure file (.ssd)")->required();
  cmd->add_option("--targets", o.targets, "Modal table CSV: mode,frequency_hz (or fe_hz)")->required();
  cmd->add_option("--parameters", o.parameters,
                  "COMPONENT.PARAMETER[=FIRST_GUESS],... (component globs: tire_f? sets both front tires to one value)")
      ->required()
      ->delimiter(',');
  cmd->add_option("--fmax", o.fmax_hz, "Band searched for the modes, Hz")->capture_default_str();
  cmd->add_option("--max-iterations", o.max_iterations, "Levenberg-Marquardt iterations")->capture_default_str();
  cmd->add_option("--out", o.out, "Output folder (calibrated.ssv, calibration.md, calibration.json)")->capture_default_str();
}

}  // namespace mowersim::cli
