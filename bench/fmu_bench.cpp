// Times the built TimoshenkoBeam.fmu (48 elements) and CraigBamptonPlate.fmu through the
// master's importer, as a master sees them:
//   - one 1 ms fmi2DoStep (Co-Simulation, exact modal step, inputs held), mean over many calls
//     after a warm-up step (the first step of a step size builds the per-mode exponentials);
//   - one fmi2GetDerivatives (Model Exchange), mean over many calls;
//   - the lowest 20 elastic modes of the beam: (a) from the FMU, its state Jacobian by one
//     fmi2GetDirectionalDerivative per state and a dense eigen-solve of d der(v)/d q, and
//     (b) from the component, build_beam + Spectra shift-invert Lanczos on sparse K, M (as
//     bench/beam_bench.cpp).
// Peak resident memory from getrusage after each part. Plain std::chrono, no benchmark library.
// Usage: fmu_bench [calls] (default 20000 calls per timed FMI function).
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <sys/resource.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/beam/builder.hpp"
#include "components/beam/section.hpp"
#include "master/import/fmu.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using mowersim::import::Fmu;
using mowersim::import::FmuInstance;
constexpr double kPi = 3.14159265358979323846;
constexpr int kRigid = 6;
constexpr int kElastic = 20;
constexpr double kStep = 1e-3;  // s

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Peak resident set size of this process so far, MB (Linux: ru_maxrss in kB).
double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

void row(const char* what, int calls, double seconds_per_call, const char* unit, double scale) {
  std::printf("| %-66s | %7d | %10.2f %-2s | %7.1f |\n", what, calls, seconds_per_call * scale, unit,
              peak_rss_mb());
}

// States and inputs in description order (as tests/fmus/fmu_test_support roles_of).
struct Refs {
  std::vector<fmi2ValueReference> states, derivatives, inputs;
};
Refs refs_of(const Fmu& fmu) {
  const auto& md = fmu.description();
  Refs r;
  for (const auto& d : md.derivatives) {
    const auto& dv = md.variables[d.index - 1];
    r.derivatives.push_back(dv.value_reference);
    r.states.push_back(md.variables[dv.derivative_of - 1].value_reference);
  }
  for (const auto& v : md.variables)
    if (v.causality == "input") r.inputs.push_back(v.value_reference);
  return r;
}

// Small non-zero inputs, so the step and the derivatives do real work.
void set_inputs(FmuInstance& f, const Refs& r) {
  std::vector<double> u(r.inputs.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = 10.0 * std::sin(0.7 * static_cast<double>(i) + 0.3);
  f.set_reals(r.inputs, u);
}

void time_fmu(const std::string& name, int calls) {
  const Fmu fmu(std::string(MOWERSIM_FMU_DIR) + "/" + name + ".fmu");
  const Refs r = refs_of(fmu);
  {
    FmuInstance cs(fmu, "bench_cs", fmi2CoSimulation);
    cs.initialize();
    set_inputs(cs, r);
    auto start = Clock::now();
    cs.do_step(0.0, kStep);
    const double first = seconds_since(start);
    start = Clock::now();
    for (int i = 1; i <= calls; ++i) cs.do_step(i * kStep, kStep);
    const double mean = seconds_since(start) / calls;
    row((name + ": first fmi2DoStep 1 ms (builds the step cache)").c_str(), 1, first, "us", 1e6);
    row((name + ": fmi2DoStep 1 ms").c_str(), calls, mean, "us", 1e6);
  }
  {
    FmuInstance me(fmu, "bench_me", fmi2ModelExchange);
    me.initialize();
    me.enter_continuous_time_mode();
    set_inputs(me, r);
    std::vector<double> x(r.states.size());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = 1e-4 * std::cos(1.3 * static_cast<double>(i));
    me.set_states(x);
    std::vector<double> dx(x.size());
    const auto get = me.raw().GetDerivatives;
    double sink = 0.0;
    const auto start = Clock::now();
    for (int i = 0; i < calls; ++i) {
      me.check(get(me.component(), dx.data(), dx.size()), "fmi2GetDerivatives");
      sink += dx[i % dx.size()];
    }
    const double cached = seconds_since(start) / calls;
    // As an integrator calls it: new states (fmi2SetContinuousStates) before every evaluation.
    const auto set = me.raw().SetContinuousStates;
    const auto start_new = Clock::now();
    for (int i = 0; i < calls; ++i) {
      x[i % x.size()] += 1e-9;
      me.check(set(me.component(), x.data(), x.size()), "fmi2SetContinuousStates");
      me.check(get(me.component(), dx.data(), dx.size()), "fmi2GetDerivatives");
      sink += dx[i % dx.size()];
    }
    const double fresh = seconds_since(start_new) / calls;
    const std::string states = std::to_string(x.size()) + " states";
    row((name + ": fmi2GetDerivatives, same states (" + states + ")").c_str(), calls, cached, "us", 1e6);
    row((name + ": fmi2SetContinuousStates + fmi2GetDerivatives").c_str(), calls, fresh, "us", 1e6);
    if (!std::isfinite(sink)) std::printf("non-finite derivatives\n");
  }
}

// The FMU's default beam, for the component side: 40 x 80 x 3 mm steel tube, 1.584 m along x.
mowersim::beam::BeamProperties fmu_default_beam() {
  mowersim::beam::BeamProperties p;
  p.length = 1.584;
  p.material = {2.1e11, 0.29, 7850.0};
  p.section = mowersim::beam::RectangularTube(0.040, 0.080, 0.003).properties(0.29);
  return p;
}

void time_beam_modes(int repetitions) {
  const Fmu fmu(std::string(MOWERSIM_FMU_DIR) + "/TimoshenkoBeam.fmu");
  const Refs r = refs_of(fmu);
  FmuInstance me(fmu, "bench_modes", fmi2ModelExchange);
  me.initialize();
  me.enter_continuous_time_mode();
  const int n_states = static_cast<int>(r.states.size());
  const int n = n_states / 2;  // DOF; states are q.<dof> then v.<dof> in description order
  const auto& md = fmu.description();
  for (int i = 0; i < n_states; ++i) {
    const std::string& s = md.variables[md.derivatives[i].index - 1].name;
    if (s.rfind(i < n ? "der(q." : "der(v.", 0) != 0) throw std::runtime_error("unexpected state order: " + s);
  }
  Eigen::MatrixXd a(n, n);
  double jacobian = 0.0, dense = 0.0;
  Eigen::VectorXd fmu_omega2;
  for (int rep = 0; rep < repetitions; ++rep) {
    auto start = Clock::now();
    // d der(v) / d q: one directional derivative per displacement state.
    const std::vector<fmi2ValueReference> dv(r.derivatives.begin() + n, r.derivatives.end());
    for (int c = 0; c < n; ++c) {
      const std::vector<double> col = me.directional_derivative(dv, {r.states[c]}, {1.0});
      for (int i = 0; i < n; ++i) a(i, c) = col[i];
    }
    jacobian += seconds_since(start);
    start = Clock::now();
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
    fmu_omega2.resize(n);
    for (int i = 0; i < n; ++i) fmu_omega2(i) = -ev(i).real();
    std::sort(fmu_omega2.data(), fmu_omega2.data() + n);
    dense += seconds_since(start);
  }
  row("TimoshenkoBeam: d der(v)/d q by 294 directional derivatives", repetitions,
      jacobian / repetitions, "ms", 1e3);
  row("TimoshenkoBeam: its eigenvalues, dense (Eigen::EigenSolver 294)", repetitions,
      dense / repetitions, "ms", 1e3);

  double build = 0.0, sparse = 0.0;
  Eigen::VectorXd spectra_omega2;
  int converged = 0;
  for (int rep = 0; rep < repetitions; ++rep) {
    auto start = Clock::now();
    const mowersim::core::StructuralModel model = mowersim::beam::build_beam(fmu_default_beam(), 48);
    build += seconds_since(start);
    start = Clock::now();
    using Op = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
    using BOp = Spectra::SparseSymMatProd<double>;
    Op op(model.stiffness, model.mass);
    BOp b_op(model.mass);
    const int nev = kRigid + kElastic;
    const double sigma = -1e2;  // (rad/s)^2: K - sigma M is positive definite (free-free K)
    Spectra::SymGEigsShiftSolver<Op, BOp, Spectra::GEigsMode::ShiftInvert> eigs(op, b_op, nev,
                                                                                2 * nev + 1, sigma);
    eigs.init();
    converged = eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12, Spectra::SortRule::SmallestAlge);
    spectra_omega2 = eigs.eigenvalues();
    sparse += seconds_since(start);
  }
  row("TimoshenkoBeam component: build_beam (sparse K, M)", repetitions, build / repetitions, "ms",
      1e3);
  row("TimoshenkoBeam component: lowest 26 modes, Spectra shift-invert", repetitions,
      sparse / repetitions, "ms", 1e3);
  if (spectra_omega2.size() == kRigid + kElastic) {
    double max_difference = 0.0;
    for (int i = kRigid; i < kRigid + kElastic; ++i) {
      max_difference = std::max(max_difference, std::abs(fmu_omega2(i) / spectra_omega2(i) - 1.0));
    }
    auto hz = [](double omega2) { return std::sqrt(std::max(omega2, 0.0)) / (2 * kPi); };
    std::printf(
        "\nbeam elastic modes 1 and 20: %.4f Hz, %.4f Hz; FMU dense vs component Spectra max rel. "
        "difference in omega^2 over modes 1..20: %.1e (Spectra converged %d)\n",
        hz(spectra_omega2(kRigid)), hz(spectra_omega2(kRigid + kElastic - 1)), max_difference,
        converged);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int calls = argc > 1 ? std::atoi(argv[1]) : 20000;
  if (calls < 1) {
    std::fprintf(stderr, "fmu_bench: calls must be >= 1\n");
    return 2;
  }
  try {
    std::printf("fmu_bench: %d calls per FMI function, mean wall time per call; peak RSS so far\n\n",
                calls);
    std::printf("| %-66s | %7s | %13s | %7s |\n", "what", "calls", "time", "RSS MB");
    std::printf("| %s | %s | %s | %s |\n", std::string(66, '-').c_str(), std::string(7, '-').c_str(),
                std::string(13, '-').c_str(), std::string(7, '-').c_str());
    time_fmu("TimoshenkoBeam", calls);
    time_fmu("CraigBamptonPlate", calls);
    time_beam_modes(std::max(1, calls / 2000));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fmu_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
