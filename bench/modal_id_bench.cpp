// Timing of the modal identification (docs/modal_id.md): six FRFs of a 3-DOF chain (the
// closed form of tests/frf/modal_id_test.cpp's main chain, six probes, 2 % noise) at `lines`
// lines from 0.05 Hz to 50 Hz, orders 2..order_max; the time of each step, best of `repeats`.
//   modal_id_bench [lines=1000] [order_max=60] [repeats=3]
#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <random>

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

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mowersim::analysis;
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
