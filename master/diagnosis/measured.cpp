#include "master/diagnosis/measured.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "master/io/uff58.hpp"

namespace mowersim::diagnosis {

namespace {
using Complex = std::complex<double>;

// The number after the first "amplitude =" in `text` (spaces around '=' allowed), if any.
// No std::regex: libstdc++'s matcher recurses per character, which a long token turns into
// a stack overflow.
std::optional<double> amplitude_in(const std::string& text) {
  for (std::size_t at = text.find("amplitude"); at != std::string::npos; at = text.find("amplitude", at + 1)) {
    std::size_t i = text.find_first_not_of(" \t\f\v\r\n", at + 9);
    if (i == std::string::npos || text[i] != '=') continue;
    i = text.find_first_not_of(" \t\f\v\r\n", i + 1);
    if (i == std::string::npos) return std::nullopt;
    const std::size_t j = text.find_first_not_of("-+0123456789.eE", i);
    const std::string number = text.substr(i, (j == std::string::npos ? text.size() : j) - i);
    if (number.empty()) continue;
    try {
      return std::stod(number);
    } catch (...) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

analysis::FrfQuantity quantity_of(int data_type, const std::string& file, int record) {
  switch (data_type) {
    case 8:
      return analysis::FrfQuantity::receptance;
    case 11:
      return analysis::FrfQuantity::mobility;
    case 12:
      return analysis::FrfQuantity::accelerance;
    default:
      throw std::runtime_error(file + ": record " + std::to_string(record + 1) +
                               ": ordinate data type " + std::to_string(data_type) +
                               " is not displacement (8), velocity (11) or acceleration (12)");
  }
}

std::string probe_of(int node, const std::map<int, std::string>& map) {
  if (const auto it = map.find(node); it != map.end()) return it->second;
  return "P" + std::to_string(node);
}
}  // namespace

Eigen::MatrixXcd MeasuredFrf::receptance() const {
  Eigen::MatrixXcd r = h;
  for (int i = 0; i < static_cast<int>(frequency_hz.size()); ++i) {
    const Complex jw(0.0, 2 * std::numbers::pi * frequency_hz[i]);
    if (quantity == analysis::FrfQuantity::mobility) r.col(i) /= jw;
    if (quantity == analysis::FrfQuantity::accelerance) r.col(i) /= jw * jw;
  }
  return r;
}

MeasuredFrf read_measured_uff(const std::filesystem::path& file, const std::map<int, std::string>& node_map) {
  const auto records = io::read_uff58(file);
  MeasuredFrf m;
  m.file = file;
  if (records.empty()) throw std::runtime_error(file.string() + ": no dataset 58 record");
  for (std::size_t k = 0; k < records.size(); ++k) {
    const auto& r = records[k];
    const std::string where = file.string() + ": record " + std::to_string(k + 1);
    if (r.function_type != 4 && r.function_type != 1) {
      throw std::runtime_error(where + ": function type " + std::to_string(r.function_type) +
                               " is not a frequency response function (4)");
    }
    if (std::abs(r.response_direction) != 3 || std::abs(r.reference_direction) != 3) {
      throw std::runtime_error(where + ": direction " + std::to_string(r.response_direction) + "/" +
                               std::to_string(r.reference_direction) +
                               ": the probes measure along Z (3); map other directions before");
    }
    const auto q = quantity_of(r.ordinate.data_type, file.string(), static_cast<int>(k));
    const std::string input = probe_of(r.reference_node, node_map);
    if (k == 0) {
      m.quantity = q;
      m.input = input;
      m.frequency_hz = r.x;
    } else {
      if (q != m.quantity) throw std::runtime_error(where + ": quantity differs from record 1");
      if (input != m.input) throw std::runtime_error(where + ": reference " + input + " differs from record 1 (" + m.input + ")");
      if (r.x.size() != m.frequency_hz.size()) throw std::runtime_error(where + ": " + std::to_string(r.x.size()) + " lines, record 1 has " + std::to_string(m.frequency_hz.size()));
      for (std::size_t i = 0; i < r.x.size(); ++i) {
        if (std::abs(r.x[i] - m.frequency_hz[i]) > 1e-9 * std::max(1.0, std::abs(r.x[i]))) {
          throw std::runtime_error(where + ": line " + std::to_string(i + 1) + " at " + std::to_string(r.x[i]) + " Hz differs from record 1");
        }
      }
    }
    for (const auto& id : r.id_lines)
      if (!m.amplitude) m.amplitude = amplitude_in(id);
    const std::string out = probe_of(r.response_node, node_map);
    if (std::find(m.outputs.begin(), m.outputs.end(), out) != m.outputs.end()) {
      throw std::runtime_error(where + ": a second record of response " + out);
    }
    const double sign = (r.response_direction < 0) != (r.reference_direction < 0) ? -1.0 : 1.0;
    m.outputs.push_back(out);
    m.h.conservativeResize(static_cast<int>(m.outputs.size()), static_cast<int>(r.y.size()));
    for (std::size_t i = 0; i < r.y.size(); ++i) m.h(m.h.rows() - 1, static_cast<int>(i)) = sign * r.y[i];
  }
  return m;
}

MeasuredFrf read_measured_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be opened");
  MeasuredFrf m;
  m.file = file;
  std::string line;
  int number = 0;
  std::vector<std::string> header;
  std::vector<std::pair<std::size_t, std::size_t>> columns;  // per output: its _re and _im cells
  std::vector<std::vector<Complex>> rows;                    // per line: one value per output
  auto at = [&](const std::string& what) {
    return std::runtime_error(file.string() + ":" + std::to_string(number) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      // "# key = value" settings, a word each (no std::regex, as in amplitude_in).
      std::size_t i = 1;
      while (i < line.size()) {
        const std::size_t k0 = line.find_first_of("abcdefghijklmnopqrstuvwxyz_", i);
        if (k0 == std::string::npos) break;
        std::size_t k1 = k0;
        while (k1 < line.size() && (std::islower(static_cast<unsigned char>(line[k1])) || line[k1] == '_')) ++k1;
        std::size_t v0 = line.find_first_not_of(" \t", k1);
        if (v0 == std::string::npos || line[v0] != '=') {
          i = k1;
          continue;
        }
        v0 = line.find_first_not_of(" \t", v0 + 1);
        if (v0 == std::string::npos) break;
        std::size_t v1 = line.find_first_of(" \t,", v0);
        if (v1 == std::string::npos) v1 = line.size();
        const std::string key = line.substr(k0, k1 - k0), value = line.substr(v0, v1 - v0);
        try {
          if (key == "quantity") m.quantity = analysis::frf_quantity(value);
        } catch (const std::invalid_argument& e) {
          throw at(e.what());
        }
        if (key == "input") m.input = value;
        if (key == "amplitude") {
          m.amplitude = amplitude_in(key + "=" + value);
          if (!m.amplitude || !std::isfinite(*m.amplitude) || *m.amplitude <= 0.0)
            throw at("amplitude '" + value + "' is not a positive number (N)");
        }
        i = v1;
      }
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      if (header.empty() || header[0] != "frequency_hz") throw at("the header must start with frequency_hz");
      for (std::size_t c = 1; c < header.size(); ++c) {
        const std::string& h = header[c];
        if (std::count(header.begin(), header.end(), h) > 1) throw at("column '" + h + "' appears twice");
        if (h.size() <= 3 || h.substr(h.size() - 3) != "_re") continue;
        const std::string probe = h.substr(0, h.size() - 3);
        const auto im = std::find(header.begin(), header.end(), probe + "_im");
        if (im == header.end()) throw at("column '" + h + "' has no '" + probe + "_im' beside it");
        m.outputs.push_back(probe);
        columns.push_back({c, static_cast<std::size_t>(im - header.begin())});
      }
      if (m.outputs.empty()) throw at("no <probe>_re column");
      continue;
    }
    if (cells.size() != header.size()) {
      throw at(std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size()));
    }
    std::vector<double> v(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      v[c] = std::strtod(cells[c].c_str(), &end);
      if (end == cells[c].c_str() || *end != '\0' || !std::isfinite(v[c])) {
        throw at("column " + header[c] + ": '" + cells[c] + "' is not a finite number");
      }
    }
    if (v[0] < 0.0 || (!m.frequency_hz.empty() && v[0] <= m.frequency_hz.back())) {
      throw at("frequency " + cells[0] + " Hz is negative or not above the line before");
    }
    m.frequency_hz.push_back(v[0]);
    std::vector<Complex> row;
    for (const auto& [re, im] : columns) row.emplace_back(v[re], v[im]);
    rows.push_back(std::move(row));
  }
  if (m.frequency_hz.size() < 2) throw std::runtime_error(file.string() + ": fewer than 2 lines of data");
  m.h.resize(static_cast<int>(m.outputs.size()), static_cast<int>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t o = 0; o < m.outputs.size(); ++o) m.h(static_cast<int>(o), static_cast<int>(i)) = rows[i][o];
  return m;
}

MeasuredFrf read_measured(const std::filesystem::path& file, const std::map<int, std::string>& node_map) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".csv") return read_measured_csv(file);
  if (ext == ".uff" || ext == ".unv" || ext == ".uf" || ext == ".58") return read_measured_uff(file, node_map);
  throw std::runtime_error(file.string() + ": unknown measured-data format (.uff, .unv or .csv)");
}

bool is_modal_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    return line.rfind("mode,", 0) == 0;
  }
  return false;
}

void write_measured_uff(const MeasuredFrf& m, const std::map<std::string, int>& probe_nodes,
                        const std::filesystem::path& file, const std::string& description) {
  std::vector<io::Uff58Record> records;
  for (int o = 0; o < static_cast<int>(m.outputs.size()); ++o) {
    io::Uff58Record r;
    std::string amp = "NONE";
    if (m.amplitude) {
      std::ostringstream s;
      s << "amplitude=" << *m.amplitude << " N";
      amp = s.str();
    }
    r.id_lines = {(to_string(m.quantity) + " " + m.outputs[o] + " / " + m.input).substr(0, 80),
                  description.substr(0, 80), "NONE", amp, "NONE"};
    r.function_type = 4;
    r.function_id = o + 1;
    r.version = 1;
    r.response_entity = m.outputs[o].substr(0, 10);
    r.response_node = probe_nodes.at(m.outputs[o]);
    r.response_direction = 3;
    r.reference_entity = m.input.substr(0, 10);
    r.reference_node = probe_nodes.at(m.input);
    r.reference_direction = 3;
    r.ordinate_type = io::UffOrdinate::complex_double;
    r.even = true;
    r.abscissa = {18, 0, 0, 0, "Frequency", "Hz"};
    const int type = m.quantity == analysis::FrfQuantity::receptance ? 8
                     : m.quantity == analysis::FrfQuantity::mobility ? 11 : 12;
    r.ordinate = {type, 1, 0, 0, to_string(m.quantity), analysis::frf_unit(m.quantity)};
    r.denominator = {13, 0, 1, 0, "Force", "N"};
    r.z_axis = {0, 0, 0, 0, "NONE", "NONE"};
    r.x = m.frequency_hz;
    r.y.resize(m.frequency_hz.size());
    for (std::size_t i = 0; i < r.y.size(); ++i) r.y[i] = m.h(o, static_cast<int>(i));
    records.push_back(std::move(r));
  }
  io::write_uff58(file, records);
}

Eigen::MatrixXd log_noise(const Eigen::MatrixXcd& h, int window, double floor) {
  const int no = static_cast<int>(h.rows()), nl = static_cast<int>(h.cols());
  Eigen::MatrixXd sigma = Eigen::MatrixXd::Constant(no, nl, floor);
  if (nl < 8) return sigma;
  for (int o = 0; o < no; ++o) {
    std::vector<double> d3(nl - 3);
    for (int i = 0; i + 3 < nl; ++i) {
      auto lg = [&](int j) { return std::log(h(o, j) == Complex(0.0) ? Complex(1e-300) : h(o, j)); };
      Complex d = lg(i + 3) - 3.0 * lg(i + 2) + 3.0 * lg(i + 1) - lg(i);
      d.imag(std::remainder(d.imag(), 2 * std::numbers::pi));  // the phase part, unwrapped
      d3[i] = std::abs(d);
    }
    // Mean square over the window, after dropping its largest tenth (where a sharp peak's own
    // curvature shows in the differences): chi^2 needs the variance, and the noise of a log
    // near an anti-resonance has heavier tails than a median sees.
    for (int i = 0; i < nl; ++i) {
      const int c = std::clamp(i - 1, 0, nl - 4);
      const int lo = std::max(0, c - window / 2), hi = std::min(nl - 4, c + window / 2);
      std::vector<double> w(d3.begin() + lo, d3.begin() + hi + 1);
      std::sort(w.begin(), w.end());
      const std::size_t keep = std::max<std::size_t>(1, w.size() - w.size() / 10);
      double sum = 0.0;
      for (std::size_t k = 0; k < keep; ++k) sum += w[k] * w[k];
      // Pure noise: |d|^2 / (20 sigma^2) is chi^2 with 2 degrees of freedom (mean 2); below
      // its 90 % quantile it holds 0.670 of that mean, so the kept mean is 29.78 sigma^2.
      sigma(o, i) = std::max(floor, std::sqrt(sum / keep / (40.0 * 0.670 / 0.9)));
    }
  }
  return sigma;
}

}  // namespace mowersim::diagnosis
