// Timing of the analytic FRF (docs/frf.md): a system (.ssd) at its static equilibrium,
// linearized, then H(jw) = C (jw E - A)^-1 B of every probe to one probe's force at N lines
// between 0.05 and 50 Hz, repeated; wall time per call and peak resident memory from getrusage.
//   frf_bench SYSTEM.ssd [INPUT_PROBE=P2] [LINES=1000] [REPEATS=5]
//             [SOLVER=hessenberg|sparse_lu|modal|krylov] [check]
// (the hessenberg time includes its one-time reduction; modal: `mowersim frf --solver modal`'s
// model, the modes to 400 Hz both sides and the residual, then the lines; both times printed;
// krylov: the reduction's size, shifts and solves. `check`: the largest difference from the
// exact sparse LU solve at every line, relative to max(|H|, 1e-6 max |H|), and in dB).
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "master/analysis/frf.hpp"
#include "master/analysis/krylov_frf.hpp"
#include "master/coupling/fmu_subsystem.hpp"
#include "master/coupling/statics.hpp"
#include "master/diagnosis/diagnose.hpp"
#include "master/system/ssd_reader.hpp"

int main(int argc, char** argv) {
  using namespace mowersim;
  if (argc < 2) {
    std::fprintf(stderr, "usage: frf_bench SYSTEM.ssd [INPUT_PROBE] [LINES] [REPEATS]\n");
    return 2;
  }
  const std::string input = argc > 2 ? argv[2] : "P2";
  const int lines = argc > 3 ? std::stoi(argv[3]) : 1000;
  const int repeats = argc > 4 ? std::stoi(argv[4]) : 5;
  const std::string solver_name = argc > 5 ? argv[5] : "hessenberg";
  const analysis::FrfSolver solver =
      solver_name == "sparse_lu" ? analysis::FrfSolver::sparse_lu : analysis::FrfSolver::hessenberg;
  const bool check = argc > 6 && std::string(argv[6]) == "check";
  try {
    const system::SystemSpec spec = system::read_ssd(argv[1]);
    std::vector<std::unique_ptr<coupling::Subsystem>> subs;
    for (const auto& c : spec.components) {
      subs.push_back(std::make_unique<coupling::FmuSubsystem>(c, spec.gravity));
    }
    coupling::Assembly a(std::move(subs), spec.joints, spec.probes);
    const auto eq = coupling::solve_static_equilibrium(a, a.start_states());
    coupling::Descriptor d = coupling::linearize(a, 0.0, eq.x, eq.lambda);
    int column = -1;
    for (std::size_t i = 0; i < a.probe_names().size(); ++i)
      if (a.probe_names()[i] == input) column = static_cast<int>(i);
    if (column < 0) throw std::runtime_error("no probe " + input);
    d.b = coupling::SparseMatrix(d.b.col(column));
    const std::vector<double> f = analysis::frequency_lines(0.05, 50.0, lines);
    double best = 1e300, total = 0.0, best_lines = 1e300;
    std::vector<int> rows(d.output_names.size());
    analysis::KrylovReport report;
    std::vector<Eigen::MatrixXcd> last;
    for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = static_cast<int>(r);
    for (int r = 0; r < repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      std::size_t got = 0;
      if (solver_name == "modal") {
        const diagnosis::ModalModel m = diagnosis::modal_model(d, 400.0);
        const auto t1 = std::chrono::steady_clock::now();
        got = diagnosis::model_receptance(m, {}, {}, {}, 0, rows, 0, f).cols();
        best_lines = std::min(
            best_lines, std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
      } else if (solver_name == "krylov") {
        last = analysis::krylov_frf(d, f, analysis::FrfQuantity::receptance, {}, &report).h;
        got = last.size();
      } else {
        got = analysis::analytic_frf(d, f, analysis::FrfQuantity::mobility, solver).h.size();
      }
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      best = std::min(best, dt);
      total += dt;
      if (got != f.size()) return 1;
    }
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    std::printf("%s: descriptor %lld unknowns (%d states, %d multipliers), A %lld non-zeros\n",
                argv[1], static_cast<long long>(d.a.rows()), d.num_states, d.num_multipliers,
                static_cast<long long>(d.a.nonZeros()));
    std::printf(
        "analytic FRF (%s), %d lines x %zu outputs x 1 input: best %.4f s, mean %.4f s over %d\n",
        solver_name.c_str(), lines, d.output_names.size(), best, total / repeats, repeats);
    if (solver_name == "modal") std::printf("  of which the lines alone: best %.4f s\n", best_lines);
    if (solver_name == "krylov") {
      std::printf("  basis %d vectors at the shift %.1f 1/s, %d solves, %d checks, last change %.2g\n",
                  report.dimension, report.shift, report.solves, report.checks, report.last_change);
    }
    if (check && !last.empty()) {
      const auto exact = analysis::analytic_frf(d, f, analysis::FrfQuantity::receptance,
                                                analysis::FrfSolver::sparse_lu);
      Eigen::VectorXd peak = Eigen::VectorXd::Zero(exact.h[0].rows());
      for (const auto& h : exact.h) peak = peak.cwiseMax(h.col(0).cwiseAbs());
      double worst = 0.0, worst_db = 0.0, worst_f = 0.0;
      for (std::size_t i = 0; i < f.size(); ++i) {
        for (Eigen::Index o = 0; o < peak.size(); ++o) {
          const auto e = exact.h[i](o, 0), k = last[i](o, 0);
          const double rel = std::abs(k - e) / std::max(std::abs(e), 1e-6 * peak[o]);
          if (rel > worst) {
            worst = rel;
            worst_f = f[i];
          }
          worst_db = std::max(worst_db, std::abs(20.0 * std::log10(std::abs(k) / std::abs(e))));
        }
      }
      std::printf("  against the sparse LU at every line: largest relative %.2g (at %.2f Hz), "
                  "%.2g dB\n", worst, worst_f, worst_db);
    }
    std::printf("peak resident memory: %.1f MB\n", static_cast<double>(u.ru_maxrss) / 1024.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "frf_bench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
