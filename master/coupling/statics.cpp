#include "master/coupling/statics.hpp"

#include "master/coupling/equilibration.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mowersim::coupling {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// r(z) = [f(x, G^T lambda); G Y(x)] at z = [x; lambda]; sets the assembly's point to x.
Eigen::VectorXd residual(Assembly& a, double t, const Eigen::VectorXd& z) {
  const int n = a.num_states(), m = a.num_multipliers();
  Eigen::VectorXd r(n + m);
  r.head(n) = a.derivatives(t, z.head(n), z.tail(m));
  if (m > 0) r.tail(m) = a.g() * a.port_motions();
  return r;
}

// J = [A W; Dp 0] at the point last set, without its stored zeros.
SparseMatrix jacobian(Assembly& a) {
  const int n = a.num_states(), m = a.num_multipliers();
  const AssemblyBlocks b = a.blocks();
  Triplets t;
  t.reserve(static_cast<std::size_t>(b.a.nonZeros() + b.w.nonZeros() + b.dp.nonZeros()));
  auto put = [&t](const SparseMatrix& s, int r0, int c0) {
    for (int c = 0; c < s.outerSize(); ++c) {
      for (SparseMatrix::InnerIterator it(s, c); it; ++it) {
        if (it.value() != 0.0) t.emplace_back(r0 + it.row(), c0 + c, it.value());
      }
    }
  };
  put(b.a, 0, 0);
  if (m > 0) {
    put(b.w, 0, n);
    put(b.dp, n, 0);
  }
  SparseMatrix j(n + m, n + m);
  j.setFromTriplets(t.begin(), t.end());
  return j;
}

// Row and column scalings Dr, Dc such that Js = Dr J Dc has largest entries ~1 in every
// non-empty row and column: Ruiz's iteration (D. Ruiz, "A scaling algorithm to equilibrate both
// rows and columns norms in matrices", RAL-TR-2001-034; coupling/equilibration.hpp).
using Scaling = Scaled;

// Minimum-norm solutions of Js d = b (Js square, possibly singular) by iterated Tikhonov
// regularization: (Js^T Js + delta^2 I) d_k+1 = Js^T b + delta^2 d_k from d_0 = 0, each solve
// one pair of triangular solves with the sparse LU of the augmented matrix
//   K = [delta I, Js; Js^T, -delta I]:   K [s; d_k+1] = [b; -delta d_k]
// (eliminating s = (b - Js d_k+1) / delta gives the equation above). K is non-singular for any
// Js (its eigenvalues are +-sqrt(delta^2 + sigma^2)) and its condition number is
// ~ sigma_max / delta, not squared as the normal equations'. Each refinement multiplies the
// error along a right singular vector of Js by delta^2 / (sigma^2 + delta^2): null directions
// keep d_0's zero, directions with sigma >> delta converge in a few refinements.
//
// With `eliminate`, the rows with a single non-zero, each in a column of its own (q' = v: the
// velocity is its step's only unknown), are solved first and taken out: with rows R1 and their
// columns C1, Js(R1, C1) = D is diagonal and Js(R1, C2) = 0, so d1 = D^-1 b1 whatever d2 is,
// and the minimum-norm d2 solves Js(R2, C2) d2 = b2 - Js(R2, C1) d1. The same solution, from an
// augmented matrix of half the size on the MTR 122 (815 of its 1799 rows are such rows).
class RegularizedSolver {
 public:
  RegularizedSolver(const SparseMatrix& js, double delta, bool eliminate)
      : n_(js.rows()), delta_(delta), reduced_(eliminate) {
    std::vector<int> pivot_col(static_cast<std::size_t>(n_), -1);  // per row, -1: kept
    if (eliminate) {
      const SparseMatrix jt = js.transpose();  // rows as columns
      std::vector<char> taken(static_cast<std::size_t>(js.cols()), 0);
      for (int r = 0; r < jt.outerSize(); ++r) {
        int count = 0, col = -1;
        for (SparseMatrix::InnerIterator it(jt, r); it; ++it) {
          if (it.value() != 0.0) {
            ++count;
            col = static_cast<int>(it.row());
          }
        }
        if (count == 1 && !taken[static_cast<std::size_t>(col)]) {
          taken[static_cast<std::size_t>(col)] = 1;
          pivot_col[static_cast<std::size_t>(r)] = col;
        }
      }
    }
    // Kept rows and columns, numbered in order.
    std::vector<int> col_index(static_cast<std::size_t>(js.cols()), 0);
    std::vector<char> col_elim(static_cast<std::size_t>(js.cols()), 0);
    for (Eigen::Index r = 0; r < n_; ++r) {
      const int c = pivot_col[static_cast<std::size_t>(r)];
      if (c >= 0) {
        col_elim[static_cast<std::size_t>(c)] = 1;
        elim_rows_.push_back(static_cast<int>(r));
        elim_cols_.push_back(c);
      } else {
        kept_rows_.push_back(static_cast<int>(r));
      }
    }
    for (Eigen::Index c = 0; c < js.cols(); ++c) {
      if (!col_elim[static_cast<std::size_t>(c)]) {
        col_index[static_cast<std::size_t>(c)] = static_cast<int>(kept_cols_.size());
        kept_cols_.push_back(static_cast<int>(c));
      }
    }
    std::vector<int> row_index(static_cast<std::size_t>(n_), -1);
    for (std::size_t k = 0; k < kept_rows_.size(); ++k) row_index[static_cast<std::size_t>(kept_rows_[k])] = static_cast<int>(k);
    std::vector<int> elim_index(static_cast<std::size_t>(js.cols()), -1);
    for (std::size_t k = 0; k < elim_cols_.size(); ++k) elim_index[static_cast<std::size_t>(elim_cols_[k])] = static_cast<int>(k);
    pivots_.resize(static_cast<Eigen::Index>(elim_rows_.size()));
    const Eigen::Index n2 = static_cast<Eigen::Index>(kept_rows_.size());
    Triplets t, x;
    t.reserve(static_cast<std::size_t>(2 * js.nonZeros() + 2 * n2));
    for (int c = 0; c < js.outerSize(); ++c) {
      for (SparseMatrix::InnerIterator it(js, c); it; ++it) {
        const int r = static_cast<int>(it.row());
        const int rk = row_index[static_cast<std::size_t>(r)];
        if (rk < 0) {  // an eliminated row: its one non-zero is the pivot
          if (it.value() != 0.0) pivots_[elim_index[static_cast<std::size_t>(c)]] = it.value();
        } else if (col_elim[static_cast<std::size_t>(c)]) {
          x.emplace_back(rk, elim_index[static_cast<std::size_t>(c)], it.value());
        } else {
          const int ck = col_index[static_cast<std::size_t>(c)];
          t.emplace_back(rk, n2 + ck, it.value());  // Js(R2, C2)
          t.emplace_back(n2 + ck, rk, it.value());  // its transpose
        }
      }
    }
    for (Eigen::Index i = 0; i < n2; ++i) {
      t.emplace_back(i, i, delta);
      t.emplace_back(n2 + i, n2 + i, -delta);
    }
    coupling_ = SparseMatrix(n2, static_cast<Eigen::Index>(elim_cols_.size()));
    coupling_.setFromTriplets(x.begin(), x.end());
    SparseMatrix k(2 * n2, 2 * n2);
    k.setFromTriplets(t.begin(), t.end());
    lu_.analyzePattern(k);
    lu_.factorize(k);
    if (lu_.info() != Eigen::Success) {
      throw std::runtime_error("static equilibrium: the sparse LU of the regularized Newton " +
                               std::string("matrix failed (") + lu_.lastErrorMessage() + ")");
    }
  }

  // d with Js d = b in the least-squares sense, of minimum norm; `count` += solves done.
  Eigen::VectorXd solve(const Eigen::VectorXd& b, int max_refinements, int& count) {
    const Eigen::Index n1 = static_cast<Eigen::Index>(elim_rows_.size());
    const Eigen::Index n2 = static_cast<Eigen::Index>(kept_rows_.size());
    Eigen::VectorXd d1(n1), b2(n2);
    for (Eigen::Index k = 0; k < n1; ++k) d1[k] = b[elim_rows_[static_cast<std::size_t>(k)]] / pivots_[k];
    for (Eigen::Index k = 0; k < n2; ++k) b2[k] = b[kept_rows_[static_cast<std::size_t>(k)]];
    if (n1 > 0) b2 -= coupling_ * d1;
    Eigen::VectorXd d2 = Eigen::VectorXd::Zero(n2), rhs(2 * n2);
    rhs.head(n2) = b2;
    double previous = std::numeric_limits<double>::infinity();
    for (int k = 0; k < max_refinements; ++k) {
      rhs.tail(n2) = -delta_ * d2;
      const Eigen::VectorXd next = lu_.solve(rhs).tail(n2);
      const double change = (next - d2).cwiseAbs().maxCoeff();
      d2 = next;
      ++count;
      // Done at a few eps of the solution, or when the change no longer halves: the rounding
      // floor of the solves (~1e-8 of d at condition 1e12 on the MTR 122), or directions
      // with sigma below ~delta (error factor delta^2 / (sigma^2 + delta^2) > 1/2), which are
      // then left as floating.
      if (change <= 1e-14 * d2.cwiseAbs().maxCoeff() || change > 0.5 * previous) break;
      previous = change;
    }
    Eigen::VectorXd d(n_);
    for (Eigen::Index k = 0; k < n1; ++k) d[elim_cols_[static_cast<std::size_t>(k)]] = d1[k];
    for (Eigen::Index k = 0; k < n2; ++k) d[kept_cols_[static_cast<std::size_t>(k)]] = d2[k];
    return d;
  }

  // (Js^T Js + delta^2 I)^-1 c, normalized: one step of inverse iteration towards the null
  // space of Js. Only without elimination (the error path builds such a solver).
  Eigen::VectorXd inverse_iteration(const Eigen::VectorXd& c) {
    if (reduced_) throw std::logic_error("RegularizedSolver::inverse_iteration after elimination");
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * n_);
    rhs.tail(n_) = c;  // [delta s + Js d = 0; Js^T s - delta d = c] => d ~ (Js^T Js + delta^2)^-1 c
    Eigen::VectorXd d = lu_.solve(rhs).tail(n_);
    const double norm = d.norm();
    return norm > 0.0 ? Eigen::VectorXd(d / norm) : d;
  }

 private:
  Eigen::Index n_;
  double delta_;
  bool reduced_;
  std::vector<int> elim_rows_, elim_cols_, kept_rows_, kept_cols_;
  Eigen::VectorXd pivots_;
  SparseMatrix coupling_;  // Js(R2, C1)
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu_;
};

// The convergence test: per row, T = Dr (|J| |z| + |r - J z|) (the terms that cancel in the
// row, scaled), ratio |Dr r| / (T + floor max T). Returns the worst ratio and its row.
struct RowTest {
  double worst = 0.0;
  int row = 0;
};

RowTest test_rows(const SparseMatrix& j, const Scaling& s, const Eigen::VectorXd& z,
                  const Eigen::VectorXd& r, double floor_fraction) {
  const SparseMatrix ja = j.cwiseAbs();
  const Eigen::VectorXd terms = s.dr.cwiseProduct(ja * z.cwiseAbs() + (r - j * z).cwiseAbs());
  const double floor = floor_fraction * terms.maxCoeff();
  RowTest t;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    const double scaled = std::abs(s.dr[i] * r[i]);
    if (scaled == 0.0) continue;
    const double denominator = terms[i] + floor;
    const double ratio =
        denominator > 0.0 ? scaled / denominator : std::numeric_limits<double>::infinity();
    if (ratio > t.worst) t.worst = ratio, t.row = static_cast<int>(i);
  }
  return t;
}

// "body.q.cog.uz" -> "body.cog.uz" (structures' position states name component, point, axis);
// other states (the tire's "t.z") as they are.
std::string direction_name(const std::string& state) {
  const auto p = state.find(".q.");
  return p == std::string::npos ? state : state.substr(0, p) + state.substr(p + 2);
}

std::string row_name(const Assembly& a, int row) {
  const int n = a.num_states();
  return row < n ? "der(" + a.state_names()[row] + ")"
                 : "joint row " + a.multiplier_names()[row - n];
}

// The position state q whose row is q' = v for the velocity state v (the single entry 1 of a
// kinematic row), or -1.
int position_of(const SparseMatrix& j, int velocity, int n) {
  for (SparseMatrix::InnerIterator it(j, velocity); it; ++it) {  // column `velocity` of J
    if (it.row() < n && it.value() == 1.0) return static_cast<int>(it.row());
  }
  return -1;
}

// The error for a residual that the Newton steps no longer reduce: the loaded direction, named
// from the null vector of J that the unbalanced rows excite (inverse iteration seeded with the
// residual's rows mapped to their position states).
[[noreturn]] void throw_not_carried(Assembly& a, const SparseMatrix& j, const Scaling& s,
                                    double delta, const Eigen::VectorXd& r,
                                    const RowTest& worst, int iterations) {
  const int n = a.num_states();
  std::ostringstream msg;
  msg.precision(6);
  msg << "static equilibrium: ";
  if (worst.row >= n) {
    msg << row_name(a, worst.row) << " cannot be closed (residual " << r[worst.row]
        << " m or rad after " << iterations
        << " Newton iterations): the joints are singular along it (rows that contradict each "
           "other, or a joint on a direction that nothing can move), or the system is nearly "
           "singular there (a direction softer than the regularization resolves); check the "
           "joint";
    throw std::runtime_error(msg.str());
  }
  // Seed: the unbalanced acceleration rows, moved to the columns of their position states.
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(j.cols());
  const Eigen::VectorXd scaled = s.dr.cwiseProduct(r);
  for (int i = 0; i < n; ++i) {
    if (scaled[i] == 0.0) continue;
    const int q = position_of(j, i, n);
    seed[q >= 0 ? q : i] += scaled[i];
  }
  Eigen::VectorXd v = seed;
  RegularizedSolver solver(s.m, delta, false);
  for (int k = 0; k < 3; ++k) v = solver.inverse_iteration(v);
  // In physical units (m, rad), the largest position entries name the direction.
  const Eigen::VectorXd motion = s.dc.head(n).cwiseProduct(v.head(n)).cwiseAbs();
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](int p, int q) { return motion[p] > motion[q]; });
  std::vector<std::string> names;
  for (int i : order) {
    if (names.size() == 3 || !(motion[i] >= 0.3 * motion[order[0]]) || motion[i] == 0.0) break;
    names.push_back(direction_name(a.state_names()[static_cast<std::size_t>(i)]));
  }
  if (names.empty()) names.push_back(a.state_names()[static_cast<std::size_t>(worst.row)]);
  std::string along;
  for (std::size_t k = 0; k < names.size(); ++k) {
    along += (k == 0 ? "" : k + 1 == names.size() ? " and " : ", ") + names[k];
  }
  msg << "the load on " << along << " is not carried: the system has no stiffness along "
      << (names.size() == 1 ? "it" : "that direction") << " (row " << row_name(a, worst.row)
      << " keeps a residual of " << r[worst.row] << " after " << iterations
      << " Newton iterations); add a joint or a support there (a joint or bushing to the ground "
         "or to a supported component, or a tire under it); a component clear of its support "
         "(a tire above the ground) has no stiffness either: start from the reference pose";
  throw std::runtime_error(msg.str());
}

}  // namespace

StaticEquilibrium solve_static_equilibrium(Assembly& assembly, const Eigen::VectorXd& x_guess,
                                           double t, StaticOptions options) {
  const int n = assembly.num_states(), m = assembly.num_multipliers();
  if (x_guess.size() != n) {
    throw std::runtime_error("static equilibrium: the guess has " + std::to_string(x_guess.size()) +
                             " states, the assembly " + std::to_string(n));
  }
  Eigen::VectorXd z(n + m);
  z << x_guess, Eigen::VectorXd::Zero(m);
  StaticEquilibrium result;
  Eigen::VectorXd r = residual(assembly, t, z);
  SparseMatrix j;
  Scaling scaling;
  std::unique_ptr<RegularizedSolver> solver;
  double previous = std::numeric_limits<double>::infinity();
  int stalls = 0;
  for (int it = 0;; ++it) {
    if (solver) {
      // Tested with the last Jacobian: a linear system stops after one step and one residual.
      const RowTest test = test_rows(j, scaling, z, r, options.floor_fraction);
      if (test.worst <= options.residual_tolerance) {
        // Polish: corrections with the last factorization while the worst row keeps falling.
        // The converged point of the 48-element beam on its tires sits 7e-12 of the cancelling
        // terms off equilibrium, ~1e-12 m in modes near 1e5 rad/s: velocities of 1e-7 m/s that a
        // strong coupling at atol 1e-11 then follows at 1 us steps. One correction takes it to
        // 1.5e-16 (rounding), without a new Jacobian.
        double worst = test.worst;
        for (int k = 0; k < options.polish_steps && worst > 0.0; ++k) {
          const Eigen::VectorXd ds = solver->solve(-scaling.dr.cwiseProduct(r),
                                                   options.max_refinements, result.refinements);
          const Eigen::VectorXd z_try = z + scaling.dc.cwiseProduct(ds);
          const Eigen::VectorXd r_try = residual(assembly, t, z_try);
          const double w = test_rows(j, scaling, z_try, r_try, options.floor_fraction).worst;
          if (!(w < 0.5 * worst)) break;
          z = z_try;
          r = r_try;
          worst = w;
        }
        residual(assembly, t, z);  // leave the assembly at the returned point
        result.x = z.head(n);
        result.lambda = z.tail(m);
        result.iterations = it;
        result.residual = r.cwiseAbs().maxCoeff();
        result.scaled_residual = worst;
        return result;
      }
      // A step that does not halve the worst row twice in a row: the residual left is what
      // the Newton matrix cannot reach (its left null space), a load nothing carries.
      stalls = test.worst > 0.5 * previous ? stalls + 1 : 0;
      previous = test.worst;
      if (stalls >= 2) throw_not_carried(assembly, j, scaling, options.regularization, r, test, it);
      if (it == options.max_iterations) {
        std::ostringstream s;
        s.precision(6);
        s << "static equilibrium: Newton did not converge in " << options.max_iterations
          << " iterations: row " << row_name(assembly, test.row) << " keeps a residual of "
          << r[test.row] << " (" << test.worst << " of the terms that cancel in it, tolerance "
          << options.residual_tolerance << "); a component may switch between pieces (a tire "
          << "touching down and lifting off): start closer to the equilibrium";
        throw std::runtime_error(s.str());
      }
    }
    j = jacobian(assembly);  // at z: residual() set the point
    scaling = equilibrate(j, options.equilibration_passes);
    solver = std::make_unique<RegularizedSolver>(scaling.m, options.regularization, true);
    const Eigen::VectorXd ds =
        solver->solve(-scaling.dr.cwiseProduct(r), options.max_refinements, result.refinements);
    z += scaling.dc.cwiseProduct(ds);
    r = residual(assembly, t, z);
  }
}

}  // namespace mowersim::coupling
