// Timing of the modal identification (docs/modal_id.md): six FRFs of a 3-DOF chain (the
// closed form of tests/frf/modal_id_test.cpp's main chain, six probes, 2 % noise) at `lines`
// lines from 0.05 Hz to 50 Hz, orders 2..order_max; the time of each step, best of `repeats`.
//   modal_id_bench [lines=1000] [order_max=60] [repeats=3]
// Or the modes identified from the frf.csv that `mowersim frf` writes (mobility by default; the
// columns <P>_re, <P>_im of every response), with their time:
//   modal_id_bench FILE.csv [receptance|mobility|accelerance] [noise=0]
// (noise: relative complex Gaussian noise added to every value, seed 1, as in the tests).
#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "master/analysis/modal_id.hpp"

namespace {

using Complex = std::complex<double>;
using mowersim::analysis::MeasuredFrf;

MeasuredFrf six_probe_frf(int lines) {
  Eigen::Matrix3d m = Eigen::Vector3d(2.0, 1.5, 1.0).asDiagonal(), k, c;
  k << 5.0e4, -3.0e4, 0, -3.0e4, 5.5e4, -2.5e4, 0, -2.5e4, 2.5e4;
  c << 8.0, 0, 0, 0, 12.0, -12.0, 0, -12.0, 12.0;
  Eigen::MatrixXd obs(6, 3);
  obs << 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.5, 0.5, 0, 0, 0.5, 0.5, 0.7, -0.4, 0.2;
  std::mt19937 gen(1);
  std::normal_distribution<double> e(0.0, 1.0);
  MeasuredFrf frf;
  for (int j = 0; j < lines; ++j) {
    const double f = 0.05 + j * (50.0 - 0.05) / (lines - 1), w = 2 * M_PI * f;
    const Eigen::Matrix3cd z =
        k.cast<Complex>() - w * w * m.cast<Complex>() + Complex(0.0, w) * c.cast<Complex>();
    Eigen::MatrixXcd h = obs.cast<Complex>() * z.inverse().col(1);
    for (Eigen::Index o = 0; o < h.rows(); ++o) {
      const double a = e(gen), b = e(gen);
      h(o, 0) *= 1.0 + 0.02 * Complex(a, b) / std::sqrt(2.0);
    }
    frf.frequency_hz.push_back(f);
    frf.h.push_back(h);
  }
  return frf;
}

// frf.csv of `mowersim frf` (docs/frf.md): frequency_hz, then 4 columns per response.
MeasuredFrf read_frf_csv(const std::string& path, mowersim::analysis::FrfType type) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be opened");
  std::string line;
  std::getline(in, line);
  MeasuredFrf frf;
  frf.type = type;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    std::stringstream s(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(s, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() < 5 || (v.size() - 1) % 4 != 0)
      throw std::runtime_error(path + ":" + std::to_string(row) + ": not 1 + 4 n columns");
    const int n = static_cast<int>(v.size() - 1) / 4;
    Eigen::MatrixXcd h(n, 1);
    for (int o = 0; o < n; ++o) h(o, 0) = Complex(v[1 + 4 * o], v[2 + 4 * o]);
    frf.frequency_hz.push_back(v[0]);
    frf.h.push_back(h);
  }
  return frf;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mowersim::analysis;
  if (argc > 1 && std::string(argv[1]).find(".csv") != std::string::npos) {
    const std::string t = argc > 2 ? argv[2] : "mobility";
    const FrfType type = t == "receptance"    ? FrfType::receptance
                         : t == "accelerance" ? FrfType::accelerance
                                              : FrfType::mobility;
    MeasuredFrf frf = read_frf_csv(argv[1], type);
    const double noise = argc > 3 ? std::atof(argv[3]) : 0.0;
    std::mt19937 gen(1);
    std::normal_distribution<double> e(0.0, 1.0);
    for (auto& h : frf.h)
      for (Eigen::Index o = 0; o < h.rows(); ++o) {
        const double a = e(gen), b = e(gen);
        h(o, 0) *= 1.0 + noise * Complex(a, b) / std::sqrt(2.0);
      }
    const auto t0 = std::chrono::steady_clock::now();
    const ModalIdResult r = identify_modes(frf);
    const double s = seconds_since(t0);
    std::printf("%zu FRFs x %zu lines (%g .. %g Hz), orders 2..60: %.3f s, %zu modes\n",
                static_cast<std::size_t>(frf.h[0].rows()), frf.h.size(), frf.frequency_hz.front(),
                frf.frequency_hz.back(), s, r.modes.size());
    std::printf("frequency_hz,damping_ratio,stability_count\n");
    for (const IdentifiedMode& m : r.modes)
      std::printf("%.4f,%.5f,%d\n", m.frequency_hz, m.damping_ratio, m.stability_count);
    return 0;
  }
  const int lines = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int order_max = argc > 2 ? std::atoi(argv[2]) : 60;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
  const MeasuredFrf frf = six_probe_frf(lines);
  ModalIdOptions opt;
  opt.order_max = order_max;
  double best_diagram = 1e9, best_select = 1e9, best_fit = 1e9, best_all = 1e9;
  std::size_t modes = 0;
  for (int r = 0; r < repeats; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    const StabilizationDiagram d = stabilization_diagram(frf, opt);
    best_diagram = std::min(best_diagram, seconds_since(t0));
    t0 = std::chrono::steady_clock::now();
    const std::vector<SelectedPole> s = select_physical_poles(d, opt);
    best_select = std::min(best_select, seconds_since(t0));
    std::vector<Complex> poles;
    for (const SelectedPole& p : s) poles.push_back(p.pole);
    t0 = std::chrono::steady_clock::now();
    (void)fit_residues(frf, poles, opt);
    best_fit = std::min(best_fit, seconds_since(t0));
    t0 = std::chrono::steady_clock::now();
    modes = identify_modes(frf, opt).modes.size();
    best_all = std::min(best_all, seconds_since(t0));
  }
  std::printf(
      "6 FRFs x %d lines, orders 2..%d, best of %d: diagram %.4f s, selection %.4f s, LSFD %.4f "
      "s, identify_modes %.4f s (%zu modes)\n",
      lines, order_max, repeats, best_diagram, best_select, best_fit, best_all, modes);
  return 0;
}
