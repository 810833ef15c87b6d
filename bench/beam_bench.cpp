// Times the 48-element longeron beam: assembly of the sparse M, K, C (build_beam) and its
// lowest modes, free-free: 6 rigid + 20 flexible. Two eigen-solvers: Eigen's dense generalized
// solver on the full 294 x 294 problem (what the tests use) and Spectra's sparse shift-invert
// Lanczos for the 26 eigenvalues nearest a small negative shift.
// Usage: beam_bench [repetitions] (default 200). Prints the median wall time of each step.
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "components/beam/builder.hpp"
#include "components/beam/section.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;
constexpr int kRigid = 6;
constexpr int kFlexible = 20;

// MTR 122 longeron as assumed for the benchmark: 48 x 33 mm, 40 x 60 x 3 mm steel tube.
mowersim::beam::BeamProperties longeron() {
  mowersim::beam::BeamProperties p;
  p.length = 48 * 0.033;
  p.material = {210e9, 0.29, 7850.0};
  p.section = mowersim::beam::RectangularTube(0.040, 0.060, 0.003).properties(0.29);
  p.rayleigh_beta = 1e-5;
  return p;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <typename Function>
double median_seconds(int repetitions, Function function) {
  std::vector<double> times;
  for (int i = 0; i < repetitions; ++i) {
    const auto start = Clock::now();
    function();
    times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  return median(times);
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::atoi(argv[1]) : 200;
  if (repetitions < 1) {
    std::fprintf(stderr, "beam_bench: repetitions must be >= 1\n");
    return 2;
  }
  const mowersim::beam::BeamProperties p = longeron();
  mowersim::core::StructuralModel model;
  const double assembly =
      median_seconds(repetitions, [&] { model = mowersim::beam::build_beam(p, 48); });

  // Shift below zero: K - sigma M is positive definite although K is singular (free-free).
  const double sigma = -1e2;  // (rad/s)^2
  const Eigen::MatrixXd k(model.stiffness), m(model.mass);
  Eigen::VectorXd dense_omega2;
  const double dense = median_seconds(std::max(1, repetitions / 10), [&] {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(k, m, Eigen::EigenvaluesOnly);
    dense_omega2 = solver.eigenvalues().head(kRigid + kFlexible);
  });

  Eigen::VectorXd sparse_omega2;
  int converged = 0;
  const double sparse = median_seconds(std::max(1, repetitions / 10), [&] {
    using Op = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
    using BOp = Spectra::SparseSymMatProd<double>;
    Op op(model.stiffness, model.mass);
    BOp b_op(model.mass);
    const int nev = kRigid + kFlexible;
    Spectra::SymGEigsShiftSolver<Op, BOp, Spectra::GEigsMode::ShiftInvert> eigs(op, b_op, nev,
                                                                                2 * nev + 1, sigma);
    eigs.init();
    converged =
        eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12, Spectra::SortRule::SmallestAlge);
    sparse_omega2 = eigs.eigenvalues();
  });

  auto hz = [](double omega2) { return std::sqrt(std::max(omega2, 0.0)) / (2 * kPi); };
  std::printf("beam_bench: 48 elements, %d DOF, %d repetitions (median wall time)\n",
              model.num_dofs(), repetitions);
  std::printf("  assembly (build_beam: M, K, C sparse)      %10.1f us\n", assembly * 1e6);
  std::printf("  lowest %d modes, dense generalized solver  %10.1f ms\n", kRigid + kFlexible,
              dense * 1e3);
  std::printf("  lowest %d modes, Spectra shift-invert      %10.1f ms (converged %d)\n",
              kRigid + kFlexible, sparse * 1e3, converged);
  if (sparse_omega2.size() == kRigid + kFlexible) {
    double max_difference = 0.0;
    for (int i = kRigid; i < kRigid + kFlexible; ++i) {
      max_difference = std::max(max_difference, std::abs(sparse_omega2(i) / dense_omega2(i) - 1));
    }
    std::printf(
        "  first flexible %.3f Hz, 20th flexible %.3f Hz, dense vs Spectra max rel. "
        "difference in omega^2 %.1e\n",
        hz(dense_omega2(kRigid)), hz(dense_omega2(kRigid + kFlexible - 1)), max_difference);
  }
  return 0;
}
