#include "master/cli/checks.hpp"
#include "master/cli/frf_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "master/analysis/frf.hpp"
#include "master/cli/commands.hpp"
#include "master/coupling/fmu_subsystem.hpp"
#include "master/coupling/statics.hpp"
#include "master/io/atomic_file.hpp"
#include "master/io/uff58.hpp"
#include "master/system/ssd_reader.hpp"

namespace mowersim::cli {

namespace {

using Complex = std::complex<double>;

int index_of(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

// UFF direction code of a probe direction: +-1, +-2, +-3 along an axis, 0 (scalar) otherwise.
int uff_direction(const Eigen::Vector3d& d) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(std::abs(d[i]) - 1.0) < 1e-12) return d[i] > 0 ? i + 1 : -(i + 1);
  }
  return 0;
}

io::UffAxis ordinate_axis(analysis::FrfQuantity q) {
  switch (q) {
    case analysis::FrfQuantity::receptance:
      return {8, 1, 0, 0, "Displacement", "m"};
    case analysis::FrfQuantity::mobility:
      return {11, 1, 0, 0, "Velocity", "m/s"};
    case analysis::FrfQuantity::accelerance:
      return {12, 1, 0, 0, "Acceleration", "m/s2"};
  }
  return {};
}

double db(Complex h) { return 20.0 * std::log10(std::abs(h)); }
double degrees(Complex h) { return std::arg(h) * 180.0 / M_PI; }

// Magnitude (dB re 1 unit/N) over phase (degrees) against frequency, one colour per response.
std::string svg(const std::vector<double>& f, const std::vector<std::vector<Complex>>& h,
                const std::vector<std::string>& names, const std::string& title,
                const std::string& unit) {
  const double w = 900, panel = 260, left = 80, right = 150, top = 40, gap = 40, bottom = 50;
  const double height = top + 2 * panel + gap + bottom;
  double lo = 1e300, hi = -1e300;
  for (const auto& c : h)
    for (Complex v : c)
      if (std::abs(v) > 0) lo = std::min(lo, db(v)), hi = std::max(hi, db(v));
  if (!(hi > lo)) hi = lo + 1.0;
  const double f0 = f.front(), f1 = f.back() > f0 ? f.back() : f0 + 1.0;
  auto X = [&](double v) { return left + (w - left - right) * (v - f0) / (f1 - f0); };
  auto Ym = [&](double v) { return top + panel * (hi - v) / (hi - lo); };
  auto Yp = [&](double v) { return top + panel + gap + panel * (180.0 - v) / 360.0; };
  static const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf"};
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << height
    << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
       "fill='white'/>\n<text x='"
    << left << "' y='22' font-size='14'>" << title << "</text>\n";
  for (double y0 : {top, top + panel + gap}) {
    s << "<rect x='" << left << "' y='" << y0 << "' width='" << w - left - right << "' height='"
      << panel << "' fill='none' stroke='black'/>\n";
  }
  char label[48];
  for (int i = 0; i <= 4; ++i) {
    const double m = lo + (hi - lo) * i / 4.0, p = -180.0 + 90.0 * i, fv = f0 + (f1 - f0) * i / 4;
    std::snprintf(label, sizeof label, "%.1f", m);
    s << "<text x='" << left - 6 << "' y='" << Ym(m) + 4 << "' text-anchor='end'>" << label
      << "</text>\n<text x='" << left - 6 << "' y='" << Yp(p) + 4 << "' text-anchor='end'>" << p
      << "</text>\n";
    std::snprintf(label, sizeof label, "%.4g", fv);
    s << "<text x='" << X(fv) << "' y='" << height - bottom + 18 << "' text-anchor='middle'>"
      << label << "</text>\n";
  }
  s << "<text x='" << (left + w - right) / 2 << "' y='" << height - 10
    << "' text-anchor='middle'>frequency (Hz)</text>\n";
  s << "<text x='18' y='" << top + panel / 2 << "' transform='rotate(-90 18 " << top + panel / 2
    << ")' text-anchor='middle'>|H| (dB re 1 " << unit << ")</text>\n";
  const double yp = top + 1.5 * panel + gap;
  s << "<text x='18' y='" << yp << "' transform='rotate(-90 18 " << yp
    << ")' text-anchor='middle'>phase (deg)</text>\n";
  for (std::size_t c = 0; c < h.size(); ++c) {
    const char* color = colors[c % 6];
    s << "<polyline fill='none' stroke-width='1.2' stroke='" << color << "' points='";
    for (std::size_t i = 0; i < f.size(); ++i) s << X(f[i]) << "," << Ym(db(h[c][i])) << " ";
    s << "'/>\n";
    for (std::size_t i = 0; i < f.size(); ++i) {
      s << "<circle r='1' fill='" << color << "' cx='" << X(f[i]) << "' cy='"
        << Yp(degrees(h[c][i])) << "'/>";
    }
    s << "\n<text x='" << w - right + 10 << "' y='" << top + 16 * (c + 1) << "' fill='" << color
      << "'>" << names[c] << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace

int run_frf(const FrfOptions& o) {
  // The options first (command-line errors, exit 2), then the files: nothing is created for a
  // refused command line.
  if (o.method != "analytic") {
    throw UsageError("--method " + o.method +
                     ": only 'analytic' is available (the sweep method is not built yet)");
  }
  const analysis::FrfQuantity quantity = analysis::frf_quantity(o.quantity);
  check_positive_option("--resolution", o.resolution_hz, "Hz");
  if (!(o.fmin_hz > 0.0) || !(o.fmax_hz >= o.fmin_hz) || !std::isfinite(o.fmax_hz)) {
    std::ostringstream s;
    s << "--fmin and --fmax must satisfy 0 < fmin <= fmax, got " << o.fmin_hz << " and "
      << o.fmax_hz << " Hz";
    throw UsageError(s.str());
  }
  const double span = (o.fmax_hz - o.fmin_hz) / o.resolution_hz;
  if (span >= 1e6) throw UsageError("more than 1e6 lines: raise --resolution");
  const int count = static_cast<int>(std::floor(span + 1e-9)) + 1;
  check_input_file(o.ssd, "system file");
  check_output_folder(o.out);
  std::vector<double> lines(count);
  for (int i = 0; i < count; ++i) lines[i] = o.fmin_hz + i * o.resolution_hz;

  const system::SystemSpec spec = system::read_ssd(o.ssd);
  check_system(spec);
  const std::unique_ptr<coupling::Assembly> assembly = load_assembly(spec);
  coupling::Assembly& a = *assembly;
  const std::vector<std::string>& probes = a.probe_names();
  auto probe_index = [&](const std::string& name, const char* option) {
    const int i = index_of(probes, name);
    if (i < 0) {
      std::string known;
      for (const auto& p : probes) known += (known.empty() ? "" : ", ") + p;
      throw std::runtime_error(std::string(option) + " " + name + ": " + o.ssd.string() +
                               " has no probe of that name (probes: " + known + ")");
    }
    return i;
  };
  const int input = probe_index(o.input, "--input");
  std::vector<int> outputs;
  for (const auto& name : o.outputs) outputs.push_back(probe_index(name, "--outputs"));
  if (outputs.empty())
    for (int i = 0; i < static_cast<int>(probes.size()); ++i) outputs.push_back(i);

  const auto eq = coupling::solve_static_equilibrium(a, a.start_states());
  coupling::Descriptor d = coupling::linearize(a, 0.0, eq.x, eq.lambda);
  // Only the input column is needed.
  d.b = coupling::SparseMatrix(d.b.col(input));
  d.input_names = {d.input_names[input]};
  const auto start = std::chrono::steady_clock::now();
  const analysis::FrfSolver solver =
      o.solver == "sparse_lu" ? analysis::FrfSolver::sparse_lu : analysis::FrfSolver::hessenberg;
  const analysis::FrfSet frf = analytic_frf(d, lines, quantity, solver);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<io::Uff58Record> records;
  std::vector<std::vector<Complex>> curves;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const int p = outputs[k];
    io::Uff58Record r;
    r.id_lines = {to_string(quantity) + " " + probes[p] + " / " + probes[input],
                  "mowersim frf --method analytic " + spec.name, "NONE", "NONE", "NONE"};
    r.function_type = 4;
    r.function_id = static_cast<int>(k) + 1;
    r.version = 1;
    r.response_entity = probes[p].substr(0, 10);
    r.response_node = p + 1;
    r.response_direction = uff_direction(spec.probes[p].direction);
    r.reference_entity = probes[input].substr(0, 10);
    r.reference_node = input + 1;
    r.reference_direction = uff_direction(spec.probes[input].direction);
    r.ordinate_type = io::UffOrdinate::complex_double;
    r.even = true;
    r.abscissa = {18, 0, 0, 0, "Frequency", "Hz"};
    r.ordinate = ordinate_axis(quantity);
    r.denominator = {13, 0, 1, 0, "Force", "N"};
    r.z_axis = {0, 0, 0, 0, "NONE", "NONE"};
    r.x = lines;
    r.y = frf.curve(p, 0);
    curves.push_back(r.y);
    names.push_back(probes[p]);
    records.push_back(std::move(r));
  }
  std::ostringstream csv;
  csv.precision(12);
  csv << "frequency_hz";
  for (const auto& n : names) {
    csv << "," << n << "_re," << n << "_im," << n << "_mag_db," << n << "_phase_deg";
  }
  csv << "\n";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    csv << lines[i];
    for (const auto& c : curves) {
      csv << "," << c[i].real() << "," << c[i].imag() << "," << db(c[i]) << "," << degrees(c[i]);
    }
    csv << "\n";
  }
  const std::string unit = analysis::frf_unit(quantity);
  const std::string title = "analytic " + to_string(quantity) + " (" + unit + "), input " +
                            probes[input] + ", " + spec.name;
  const std::string uff = io::format_uff58(records);
  const std::string plot = svg(lines, curves, names, title, unit);
  io::write_file_atomically(o.out / "frf.uff", uff);
  io::write_file_atomically(o.out / "frf.csv", csv.str());
  io::write_file_atomically(o.out / "frf.svg", plot);
  std::printf(
      "analytic %s of %zu responses to %s, %d lines %.4g .. %.4g Hz: %.3f s "
      "(descriptor %d states, %d multipliers)\nwritten to %s (frf.uff, frf.csv, frf.svg)\n",
      to_string(quantity).c_str(), outputs.size(), probes[input].c_str(), count, lines.front(),
      lines.back(), seconds, d.num_states, d.num_multipliers, o.out.c_str());
  return 0;
}

void add_frf_command(CLI::App& app, FrfOptions& options, CLI::App*& cmd) {
  FrfOptions* o = &options;
  cmd = app.add_subcommand(
      "frf", "Frequency response functions at the static equilibrium (UFF 58, CSV, plot)");
  cmd->add_option("system", o->ssd, "System structure file (.ssd)")->required();
  cmd->add_option("--input", o->input, "Probe where the force acts (along its direction)")
      ->capture_default_str();
  cmd->add_option("--outputs", o->outputs, "Response probes, comma separated (default: all)")
      ->delimiter(',');
  cmd->add_option("--fmin", o->fmin_hz, "Lowest line, Hz")->capture_default_str();
  cmd->add_option("--fmax", o->fmax_hz, "Highest line, Hz")->capture_default_str();
  cmd->add_option("--resolution", o->resolution_hz, "Line spacing, Hz")->capture_default_str();
  cmd->add_option("--method", o->method, "analytic: C (jw E - A)^-1 B of the linearized system")
      ->check(CLI::IsMember({"analytic"}))
      ->capture_default_str();
  cmd->add_option(
         "--solver", o->solver,
         "hessenberg (one reduction, O(n^2) per line) or sparse_lu (one sparse LU per line)")
      ->check(CLI::IsMember({"hessenberg", "sparse_lu"}))
      ->capture_default_str();
  cmd->add_option("--quantity", o->quantity, "receptance, mobility or accelerance")
      ->check(CLI::IsMember({"receptance", "mobility", "accelerance"}))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
}

}  // namespace mowersim::cli
