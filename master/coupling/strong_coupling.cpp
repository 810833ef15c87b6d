#include "master/coupling/strong_coupling.hpp"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mowersim::coupling {

namespace {

// RAII owners of the SUNDIALS objects (one deleter each, no manual frees elsewhere).
struct ContextDeleter {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct SolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct IdaDeleter {
  void operator()(void* mem) const { IDAFree(&mem); }
};
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using SolverPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverDeleter>;
using IdaPtr = std::unique_ptr<void, IdaDeleter>;

// The KLU solver's setup. SUNDIALS' own refactors with the kept pivot order, then, if KLU's
// cheap rcond (min / max |u_ii|) is below eps^(2/3), estimates the condition number and above
// 1 / eps^(2/3) factors again from scratch with pivoting. The assembly's rows span K / m ~ 1e12
// (a structure's accelerations) next to unit kinematic and constraint rows, so that happened at
// every Newton matrix: the full factorization (klu_l_kernel) was 29 % of the MTR 122's released
// run, twice the refactorization. Here the pivots are kept while rcond stays within 1e3 of its
// value after the last full factorization (a refactorization that lost stability shows as
// small pivots), and a zero pivot or a larger drop factors again. common.user_data holds that
// reference value (KLU leaves it to the user when no user ordering is set).
int refactor_setup(SUNLinearSolver ls, SUNMatrix a) {
  auto* c = static_cast<SUNLinearSolverContent_KLU>(ls->content);
  auto* reference = static_cast<double*>(c->common.user_data);
  if (c->first_factorize || c->numeric == nullptr || reference == nullptr) {
    const int r = SUNLinSolSetup_KLU(ls, a);
    if (r == SUNLS_SUCCESS && reference != nullptr && c->numeric != nullptr &&
        sun_klu_rcond(c->symbolic, c->numeric, &c->common)) {
      *reference = c->common.rcond;
    }
    return r;
  }
  sunindextype* colptr = SUNSparseMatrix_IndexPointers(a);
  sunindextype* rowind = SUNSparseMatrix_IndexValues(a);
  realtype* data = SUNSparseMatrix_Data(a);
  const bool kept = sun_klu_refactor(colptr, rowind, data, c->symbolic, c->numeric, &c->common) &&
                    sun_klu_rcond(c->symbolic, c->numeric, &c->common) &&
                    c->common.rcond >= 1e-3 * *reference;
  if (!kept) {
    sun_klu_free_numeric(&c->numeric, &c->common);
    c->numeric = sun_klu_factor(colptr, rowind, data, c->symbolic, &c->common);
    if (c->numeric == nullptr) {
      c->last_flag = SUNLS_PACKAGE_FAIL_UNREC;
      return c->last_flag;
    }
    if (sun_klu_rcond(c->symbolic, c->numeric, &c->common)) *reference = c->common.rcond;
  }
  c->last_flag = SUNLS_SUCCESS;
  return c->last_flag;
}

double* data(N_Vector v) { return N_VGetArrayPointer(v); }

}  // namespace

struct StrongCoupling::Impl {
  Assembly& assembly;
  StrongCouplingOptions options;
  int n = 0, m = 0, size = 0;
  ContextPtr context;
  VectorPtr yy, yp, id, atol, weights;
  MatrixPtr jac;
  SolverPtr solver;
  double klu_reference_rcond = 0.0;  // rcond after the last full factorization (refactor_setup)
  IdaPtr mem;
  SparseMatrix pattern;  // CSC pattern of dF/dz + cj dF/dz'
  SparseMatrix dp0t;     // Dp^T at the start point: the GGL projection direction
  std::string error;     // last message from IDA's error handler
  std::string callback_error;  // what a residual or Jacobian evaluation threw
  double t = 0.0;
  // Event indicators: (subsystem, local indicator) of each root function, and what was found.
  std::vector<std::pair<int, int>> indicator_owner;
  std::vector<StateEvent> events;
  // IDA's counters restart with IDAReInit: the totals of the finished segments.
  long steps_done = 0, residuals_done = 0, jacobians_done = 0;
  // The blocks of the last evaluated Newton matrix and the point z they belong to.
  AssemblyBlocks kept;
  Eigen::VectorXd kept_z;
  bool kept_valid = false;
  long reuses = 0;

  Impl(Assembly& a, StrongCouplingOptions o) : assembly(a), options(o) {}

  // The subsystems' event indicators at (t, z).
  static int roots(realtype t, N_Vector y, N_Vector, realtype* gout, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      const int n = self->n, m = self->m;
      Eigen::Map<const Eigen::VectorXd> z(data(y), self->size);
      self->assembly.set_inputs(t, z.head(n), z.segment(n, m));
      const auto& subs = self->assembly.subsystems();
      int k = 0;
      for (std::size_t i = 0; i < subs.size(); ++i) {
        if (subs[i]->num_event_indicators() == 0) continue;
        const Eigen::VectorXd g = subs[i]->event_indicators();
        for (int j = 0; j < g.size(); ++j) gout[k++] = g[j];
      }
      return 0;
    } catch (const std::exception& e) {
      self->callback_error = e.what();
      return -1;
    }
  }

  // Consistent values at (t0, x): x projected onto G Y = 0 and G Y' = 0, lambda from the
  // acceleration-level condition, mu = 0, x' = f(x, lambda).
  void consistent_point(double t0, const Eigen::VectorXd& x_in) {
    const Eigen::VectorXd x0 = assembly.project(x_in);
    const Eigen::VectorXd lambda0 = assembly.consistent_multipliers(t0, x0);
    const Eigen::VectorXd xp0 = assembly.derivatives(t0, x0, m > 0 ? lambda0 : Eigen::VectorXd());
    Eigen::Map<Eigen::VectorXd> y(data(yy.get()), size), ypv(data(yp.get()), size);
    y.setZero();
    ypv.setZero();
    y.head(n) = x0;
    if (m > 0) y.segment(n, m) = lambda0;
    ypv.head(n) = xp0;
  }

  // IDA's first-step rule over the rest of the run (options.horizon) instead of the distance to
  // the first output: h = 1e-3 (horizon - t0), reduced so that h ||x'||_WRMS <= 1/2 in the
  // error weights 1 / (rtol |x| + atol) of the differential states, and within max_step.
  void set_initial_step(double t0) {
    if (!(options.horizon > t0) || n == 0) return;
    Eigen::Map<const Eigen::VectorXd> y(data(yy.get()), size), ypv(data(yp.get()), size);
    double h = 1e-3 * (options.horizon - t0);
    const Eigen::ArrayXd w =
        1.0 / (options.relative_tolerance * y.head(n).array().abs() + options.absolute_tolerance);
    const double norm = h * std::sqrt((ypv.head(n).array() * w).square().sum() / n);
    if (norm > 0.5) h *= 0.5 / norm;
    if (options.max_step > 0.0) h = std::min(h, options.max_step);
    check(IDASetInitStep(mem.get(), h), "IDASetInitStep");
  }

  // Absolute weights of lambda and mu (they are out of the error test; these serve the Newton
  // convergence test), from the multipliers now in y.
  void set_multiplier_weights() {
    if (m == 0) return;
    Eigen::Map<Eigen::VectorXd> w(data(atol.get()), size);
    Eigen::Map<const Eigen::VectorXd> y(data(yy.get()), size);
    w.segment(n, m).setConstant(1e-6 * std::max(1.0, y.segment(n, m).cwiseAbs().maxCoeff()));
    // mu is zero in the exact solution; its rounding noise must not stall the Newton test.
    // mu is a velocity correction (q' = v + Dp^T mu: m/s, rad/s) and that noise grows as
    // eps |G Y| / h: with atol 1e-12 on the states IDA's first step is ~1e-13 s, and a mu weight
    // of 1e-6 failed the corrector at t = 0 and drove h to hmin (rtol 1e-9 / atol 1e-12, with
    // and without FMUs). 1e-3 m/s passes; the states' own weights still decide convergence.
    constexpr double kMuTolerance = 1e-3;  // m/s or rad/s
    w.tail(m).setConstant(kMuTolerance);
  }

  // IDA stopped at a root at time tr: record the crossings, tell their components, restart.
  void on_roots(double tr) {
    std::vector<int> found(indicator_owner.size(), 0);
    check(IDAGetRootInfo(mem.get(), found.data()), "IDAGetRootInfo");
    const auto& subs = assembly.subsystems();
    std::vector<bool> told(subs.size(), false);
    kept_valid = false;  // the equations change: so do the Jacobians
    for (std::size_t k = 0; k < found.size(); ++k) {
      if (found[k] == 0) continue;
      const auto [i, j] = indicator_owner[k];
      events.push_back({tr, subs[i]->name(), j, found[k] > 0, subs[i]->event_description(j, found[k] > 0)});
      if (!told[i]) subs[i]->handle_event();
      told[i] = true;
    }
    long v = 0;
    IDAGetNumSteps(mem.get(), &v), steps_done += v;
    IDAGetNumResEvals(mem.get(), &v), residuals_done += v;
    IDAGetNumJacEvals(mem.get(), &v), jacobians_done += v;
    // The equations changed (contact force and its Jacobian jump): start again at order 1 from
    // a consistent point instead of carrying the BDF history across the change.
    Eigen::Map<const Eigen::VectorXd> y(data(yy.get()), size);
    consistent_point(tr, y.head(n));
    check(IDAReInit(mem.get(), tr, yy.get(), yp.get()), "IDAReInit at a state event");
    // The multipliers' scale changes with contact (zero in free fall, the weight on landing):
    // their Newton weights follow it.
    set_multiplier_weights();
    check(IDASVtolerances(mem.get(), options.relative_tolerance, atol.get()), "IDASVtolerances");
    set_initial_step(tr);
  }

  void check(int flag, const char* what) const {
    if (flag < 0) {
      throw std::runtime_error(std::string("strong coupling: ") + what + " failed (flag " +
                               std::to_string(flag) + ")" + (error.empty() ? "" : ": " + error) +
                               (callback_error.empty() ? "" : " (" + callback_error + ")"));
    }
  }

  static void on_error(int code, const char* module, const char* function, char* msg, void* user) {
    auto* self = static_cast<Impl*>(user);
    if (code < 0) {
      self->error = std::string(module ? module : "") + "." + (function ? function : "") + ": " +
                    (msg ? msg : "");
    }
  }

  // F(t, z, z') with z = [x; lambda; mu].
  static int residual(realtype t, N_Vector y, N_Vector ydot, N_Vector res, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      const int n = self->n, m = self->m;
      Eigen::Map<const Eigen::VectorXd> z(data(y), self->size), zp(data(ydot), self->size);
      Eigen::Map<Eigen::VectorXd> r(data(res), self->size);
      const Eigen::VectorXd f = self->assembly.derivatives(t, z.head(n), z.segment(n, m));
      r.head(n) = zp.head(n) - f;
      if (m > 0) {
        r.head(n) -= self->dp0t * z.tail(m);
        r.segment(n, m) = self->assembly.g() * self->assembly.port_velocities();
        r.tail(m) = self->assembly.g() * self->assembly.port_motions();
      }
      return 0;
    } catch (const std::exception& e) {
      self->callback_error = e.what();
      return -1;
    }
  }

  // Whether the kept blocks serve the Newton matrix at z: reuse on, blocks kept, and z within
  // one unit of IDA's error weights of their point (WRMS), i.e. within the local tolerance.
  bool keep_blocks(const Eigen::Ref<const Eigen::VectorXd>& z) {
    if (!options.reuse_jacobian || !kept_valid) return false;
    if (IDAGetErrWeights(mem.get(), weights.get()) < 0) return false;
    Eigen::Map<const Eigen::VectorXd> w(data(weights.get()), size);
    const double wrms = std::sqrt((z - kept_z).cwiseProduct(w).squaredNorm() / size);
    if (!(wrms <= 1.0)) return false;
    ++reuses;
    return true;
  }

  // J = dF/dz + cj dF/dz' = [cj I - A, -W, -Dp0^T; Dv, 0, 0; Dp, 0, 0], scattered into the
  // fixed pattern.
  static int jacobian(realtype t, realtype cj, N_Vector y, N_Vector, N_Vector, SUNMatrix j,
                      void* user, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(user);
    try {
      const int n = self->n, m = self->m;
      Eigen::Map<const Eigen::VectorXd> z(data(y), self->size);
      if (!self->keep_blocks(z)) {
        self->assembly.derivatives(t, z.head(n), z.segment(n, m));
        self->kept = self->assembly.blocks();
        self->kept_z = z;
        self->kept_valid = true;
      }
      const AssemblyBlocks& b = self->kept;
      sunindextype* colptr = SUNSparseMatrix_IndexPointers(j);
      sunindextype* rowind = SUNSparseMatrix_IndexValues(j);
      realtype* v = SUNSparseMatrix_Data(j);
      const SparseMatrix& p = self->pattern;
      // IDA zeroes the matrix (index arrays included) before each call: write the pattern.
      for (int c = 0; c <= self->size; ++c) colptr[c] = p.outerIndexPtr()[c];
      for (int k = 0; k < p.nonZeros(); ++k) rowind[k] = p.innerIndexPtr()[k];
      std::fill(v, v + p.nonZeros(), 0.0);
      // Adds scale * entry (r, c) at (r0 + r, c0 + c), found in the fixed pattern's column.
      auto add = [&](sunindextype row, sunindextype col, double value) {
        const sunindextype begin = colptr[col], end = colptr[col + 1];
        const sunindextype* pos = std::lower_bound(rowind + begin, rowind + end, row);
        if (pos == rowind + end || *pos != row) {
          if (value == 0.0) return;
          throw std::runtime_error("Jacobian entry (" + std::to_string(row) + ", " +
                                   std::to_string(col) + ") outside the declared pattern");
        }
        v[pos - rowind] += value;
      };
      auto put = [&](const SparseMatrix& s, int r0, int c0, double scale) {
        for (int c = 0; c < s.outerSize(); ++c) {
          for (SparseMatrix::InnerIterator it(s, c); it; ++it) add(r0 + it.row(), c0 + c, scale * it.value());
        }
      };
      for (int i = 0; i < n; ++i) add(i, i, cj);
      put(b.a, 0, 0, -1.0);
      if (m > 0) {
        put(b.w, 0, n, -1.0);
        put(self->dp0t, 0, n + m, -1.0);
        put(b.dv, n, 0, 1.0);
        put(b.dp, n + m, 0, 1.0);
      }
      return 0;
    } catch (const std::exception& e) {
      self->callback_error = e.what();
      return -1;
    }
  }
};

StrongCoupling::StrongCoupling(Assembly& assembly, StrongCouplingOptions options)
    : impl_(std::make_unique<Impl>(assembly, options)) {}

StrongCoupling::~StrongCoupling() = default;

void StrongCoupling::initialize(double t0, const Eigen::VectorXd& x0_in) {
  Impl& s = *impl_;
  Assembly& a = s.assembly;
  s.n = a.num_states();
  s.m = a.num_multipliers();
  s.size = s.n + 2 * s.m;
  const int n = s.n, m = s.m;

  s.mem.reset();
  s.solver.reset();
  s.jac.reset();
  s.yy.reset();
  s.yp.reset();
  s.id.reset();
  s.atol.reset();
  s.weights.reset();
  s.context.reset();
  SUNContext ctx = nullptr;
  s.check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  s.context.reset(ctx);
  auto vec = [&](const char* what) {
    N_Vector v = N_VNew_Serial(s.size, ctx);
    if (!v) throw std::runtime_error(std::string("strong coupling: N_VNew_Serial failed for ") + what);
    return VectorPtr(v);
  };
  s.yy = vec("y");
  s.yp = vec("y'");
  s.id = vec("id");
  s.atol = vec("atol");
  s.weights = vec("error weights");
  s.reuses = 0;
  s.consistent_point(t0, x0_in);
  // consistent_point left the assembly at (x0, lambda0): the GGL direction Dp^T there.
  s.kept = a.blocks();
  s.dp0t = SparseMatrix(s.kept.dp.transpose());
  // They are the blocks of IDA's first Newton matrix too (the point is y below).
  s.kept_z = Eigen::Map<const Eigen::VectorXd>(data(s.yy.get()), s.size);
  s.kept_valid = true;

  // Pattern: identity + structural blocks (all entries 1, no cancellation).
  const AssemblyBlocks& pb = a.pattern();
  std::vector<Eigen::Triplet<double>> tr;
  auto put = [&](const SparseMatrix& sm, int r0, int c0) {
    for (int c = 0; c < sm.outerSize(); ++c) {
      for (SparseMatrix::InnerIterator it(sm, c); it; ++it) tr.emplace_back(r0 + it.row(), c0 + it.col(), 1.0);
    }
  };
  for (int i = 0; i < n; ++i) tr.emplace_back(i, i, 1.0);
  put(pb.a, 0, 0);
  if (m > 0) {
    put(pb.w, 0, n);
    put(s.dp0t, 0, n + m);
    put(pb.dv, n, 0);
    put(pb.dp, n + m, 0);
  }
  s.pattern.resize(s.size, s.size);
  s.pattern.setFromTriplets(tr.begin(), tr.end());
  s.pattern.makeCompressed();
  Eigen::Map<Eigen::VectorXd> id(data(s.id.get()), s.size), atol(data(s.atol.get()), s.size);
  id.setZero();
  id.head(n).setOnes();
  atol.head(n).setConstant(s.options.absolute_tolerance);
  s.set_multiplier_weights();
  void* mem = IDACreate(ctx);
  if (!mem) throw std::runtime_error("strong coupling: IDACreate failed");
  s.mem.reset(mem);
  s.check(IDASetErrHandlerFn(mem, &Impl::on_error, &s), "IDASetErrHandlerFn");
  s.check(IDAInit(mem, &Impl::residual, t0, s.yy.get(), s.yp.get()), "IDAInit");
  s.check(IDASetUserData(mem, &s), "IDASetUserData");
  s.check(IDASVtolerances(mem, s.options.relative_tolerance, s.atol.get()), "IDASVtolerances");
  s.check(IDASetId(mem, s.id.get()), "IDASetId");
  s.check(IDASetSuppressAlg(mem, SUNTRUE), "IDASetSuppressAlg");
  s.check(IDASetMaxOrd(mem, s.options.max_order), "IDASetMaxOrd");
  s.check(IDASetDeltaCjLSetup(mem, s.options.newton_matrix_cj_change), "IDASetDeltaCjLSetup");
  s.check(IDASetMaxNumSteps(mem, s.options.max_steps), "IDASetMaxNumSteps");
  if (s.options.max_step > 0.0) s.check(IDASetMaxStep(mem, s.options.max_step), "IDASetMaxStep");
  s.set_initial_step(t0);
  SUNMatrix jm = SUNSparseMatrix(s.size, s.size, s.pattern.nonZeros(), CSC_MAT, ctx);
  if (!jm) throw std::runtime_error("strong coupling: SUNSparseMatrix failed");
  s.jac.reset(jm);
  sunindextype* colptr = SUNSparseMatrix_IndexPointers(jm);
  sunindextype* rowind = SUNSparseMatrix_IndexValues(jm);
  for (int c = 0; c <= s.size; ++c) colptr[c] = s.pattern.outerIndexPtr()[c];
  for (int k = 0; k < s.pattern.nonZeros(); ++k) rowind[k] = s.pattern.innerIndexPtr()[k];
  SUNLinearSolver ls = SUNLinSol_KLU(s.yy.get(), jm, ctx);
  if (!ls) throw std::runtime_error("strong coupling: SUNLinSol_KLU failed");
  s.solver.reset(ls);
  SUNLinSol_KLUGetCommon(ls)->user_data = &s.klu_reference_rcond;
  ls->ops->setup = &refactor_setup;
  s.check(IDASetLinearSolver(mem, ls, jm), "IDASetLinearSolver");
  s.check(IDASetJacFn(mem, &Impl::jacobian), "IDASetJacFn");
  s.indicator_owner.clear();
  s.events.clear();
  s.steps_done = s.residuals_done = s.jacobians_done = 0;
  if (s.options.locate_events) {
    const auto& subs = a.subsystems();
    for (std::size_t i = 0; i < subs.size(); ++i) {
      for (int j = 0; j < subs[i]->num_event_indicators(); ++j) {
        s.indicator_owner.emplace_back(static_cast<int>(i), j);
      }
    }
    if (!s.indicator_owner.empty()) {
      s.check(IDARootInit(mem, static_cast<int>(s.indicator_owner.size()), &Impl::roots), "IDARootInit");
    }
  }
  s.t = t0;
}

void StrongCoupling::advance_to(double t_out) {
  Impl& s = *impl_;
  if (!s.mem) throw std::runtime_error("strong coupling: advance_to before initialize");
  if (t_out <= s.t) return;
  // Events at one instant, again and again, would mean the equations chatter there.
  constexpr int kMaxEventsAtOneTime = 20;
  int same_time = 0;
  while (true) {
    if (s.options.stop_at_outputs) s.check(IDASetStopTime(s.mem.get(), t_out), "IDASetStopTime");
    double t_ret = s.t;
    s.error.clear();
    s.callback_error.clear();
    const int flag = IDASolve(s.mem.get(), t_out, &t_ret, s.yy.get(), s.yp.get(), IDA_NORMAL);
    s.check(flag, ("IDASolve to t = " + std::to_string(t_out) + " s").c_str());
    same_time = t_ret == s.t ? same_time + 1 : 0;
    s.t = t_ret;
    if (flag != IDA_ROOT_RETURN) break;
    s.on_roots(t_ret);
    if (same_time >= kMaxEventsAtOneTime) {
      const StateEvent& e = s.events.back();
      throw std::runtime_error("strong coupling: " + std::to_string(kMaxEventsAtOneTime) +
                               " state events at t = " + std::to_string(t_ret) + " s, last '" +
                               e.component + "': " + e.description + " (chattering contact?)");
    }
    if (t_ret >= t_out) break;
  }
}

const std::vector<StateEvent>& StrongCoupling::events() const { return impl_->events; }

double StrongCoupling::time() const { return impl_->t; }

Eigen::VectorXd StrongCoupling::states() const {
  return Eigen::Map<const Eigen::VectorXd>(data(impl_->yy.get()), impl_->n);
}

Eigen::VectorXd StrongCoupling::multipliers() const {
  return Eigen::Map<const Eigen::VectorXd>(data(impl_->yy.get()) + impl_->n, impl_->m);
}

long StrongCoupling::num_steps() const {
  long v = 0;
  IDAGetNumSteps(impl_->mem.get(), &v);
  return impl_->steps_done + v;
}

long StrongCoupling::num_residual_evaluations() const {
  long v = 0;
  IDAGetNumResEvals(impl_->mem.get(), &v);
  return impl_->residuals_done + v;
}

long StrongCoupling::num_jacobian_reuses() const { return impl_->reuses; }

long StrongCoupling::num_jacobian_evaluations() const {
  long v = 0;
  IDAGetNumJacEvals(impl_->mem.get(), &v);
  return impl_->jacobians_done + v;
}

OutputSample StrongCoupling::sample(const std::vector<NamedOutput>& outputs) {
  Assembly& a = impl_->assembly;
  OutputSample o;
  o.time = time();
  a.set_inputs(o.time, states(), multipliers().head(a.num_multipliers()));
  o.probe_motion = a.probe_rows() * a.port_motions();
  o.probe_velocity = a.probe_rows() * a.port_velocities();
  o.named.resize(static_cast<Eigen::Index>(outputs.size()));
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    o.named[static_cast<Eigen::Index>(k)] =
        a.subsystems().at(outputs[k].subsystem)->real_variable(outputs[k].variable);
  }
  return o;
}

}  // namespace mowersim::coupling
