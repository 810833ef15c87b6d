#include "master/coupling/modal.hpp"

#include "master/coupling/equilibration.hpp"

#include <Eigen/Dense>
#include <Eigen/KLUSupport>
#include <Eigen/SparseLU>
#include <Spectra/GenEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace mowersim::coupling {

namespace {

using Complex = std::complex<double>;

// y = (A - sigma E)^-1 E x: the shift-invert operator of the pencil, for Spectra. The LU is KLU's
// (SuiteSparse; Eigen's SparseLU took twice as long per solve) of the equilibrated matrix, with
// one step of iterative refinement per solve: without it the MTR 122's frequencies move by 1.6e-5
// and damping ratios by 3e-4 against the dense solver; with one, 3e-8 and 7e-7 (two: 1e-8 and
// 1.4e-6, the dense solver's own rounding; docs/modes.md). The deflated search, which
// only has to tell whether an eigenvalue is missing, skips the refinement.
class ShiftInvertOperator {
 public:
  using Scalar = double;
  ShiftInvertOperator(const SparseMatrix& a, const SparseMatrix& e, double sigma) : e_(e) {
    k_ = a - sigma * e;
    k_.makeCompressed();
    scaled_ = equilibrate(k_);
    lu_.kluCommon().ordering = 1;  // COLAMD (not AMD), and no block triangular form: 10 %
    lu_.kluCommon().btf = 0;       // faster on the MTR 122, as accurate
    lu_.analyzePattern(scaled_.m);
    lu_.factorize(scaled_.m);
    if (lu_.info() != Eigen::Success) {
      throw std::runtime_error("modes: the sparse LU of A - sigma E failed (KLU: singular "
                               "or out of memory); the linearized system is singular at the shift");
    }
  }
  Eigen::Index rows() const { return e_.rows(); }
  Eigen::Index cols() const { return e_.cols(); }
  // (A - sigma E)^-1 b, with the refinement step unless `refine` is false.
  Eigen::VectorXd solve(const Eigen::VectorXd& b, bool refine = true) const {
    const Eigen::VectorXd& dr = scaled_.dr;
    const Eigen::VectorXd& dc = scaled_.dc;
    Eigen::VectorXd y = dc.cwiseProduct(lu_.solve(dr.cwiseProduct(b)));
    if (!refine) return y;
    const Eigen::VectorXd r = b - k_ * y;
    return y + dc.cwiseProduct(lu_.solve(dr.cwiseProduct(r)));
  }
  void perform_op(const double* x_in, double* y_out, bool refine = true) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, e_.cols());
    Eigen::Map<Eigen::VectorXd> y(y_out, e_.rows());
    y = solve(e_ * x, refine);
  }
  const Scaled& scaling() const { return scaled_; }

 private:
  const SparseMatrix& e_;
  SparseMatrix k_;
  Scaled scaled_;
  Eigen::KLU<SparseMatrix> lu_;
};

// P T P with T the shift-invert operator and P = I - Q Q^T (Q orthonormal): T deflated of an
// invariant subspace that was found. In the basis [Q, Q_perp], T is block upper triangular, so
// the eigenvalues of Q_perp^T T Q_perp, which P T P has besides zeros, are T's others.
class DeflatedOperator {
 public:
  using Scalar = double;
  DeflatedOperator(const ShiftInvertOperator& op, const Eigen::MatrixXd& q) : op_(op), q_(q) {}
  Eigen::Index rows() const { return op_.rows(); }
  Eigen::Index cols() const { return op_.cols(); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, op_.cols());
    Eigen::Map<Eigen::VectorXd> y(y_out, op_.rows());
    Eigen::VectorXd px = x - q_ * (q_.transpose() * x);
    Eigen::VectorXd t(op_.rows());
    op_.perform_op(px.data(), t.data(), false);
    y = t - q_ * (q_.transpose() * t);
  }

 private:
  const ShiftInvertOperator& op_;
  const Eigen::MatrixXd& q_;
};

// An orthonormal basis of the real and imaginary parts of `v`'s columns (numerical rank).
Eigen::MatrixXd real_basis(const Eigen::MatrixXcd& v) {
  Eigen::MatrixXd parts(v.rows(), 2 * v.cols());
  for (int i = 0; i < v.cols(); ++i) {
    const double n = v.col(i).norm();
    parts.col(2 * i) = v.col(i).real() / n;
    parts.col(2 * i + 1) = v.col(i).imag() / n;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(parts);
  qr.setThreshold(1e-10);
  const Eigen::MatrixXd full = qr.householderQ() * Eigen::MatrixXd::Identity(v.rows(), qr.rank());
  return full;
}

// Residual of an eigenpair on the equilibrated pencil, |Dr (A - s E) z| / (|Dr A Dc|_F |Dc^-1 z|):
// scale-free, so that the low modes are judged against terms of their own size, not against the
// beam's K / m.
double scaled_residual(const Descriptor& d, const Scaled& s, std::complex<double> ev, const Eigen::VectorXcd& z,
                       double scaled_norm) {
  // A z and E z by parts: no complex copy of A and E per mode.
  const Eigen::VectorXd zr = z.real(), zi = z.imag();
  const Eigen::VectorXcd az = (d.a * zr).cast<Complex>() + Complex(0.0, 1.0) * (d.a * zi).cast<Complex>();
  const Eigen::VectorXcd ez = (d.e * zr).cast<Complex>() + Complex(0.0, 1.0) * (d.e * zi).cast<Complex>();
  const Eigen::VectorXcd r = az - ev * ez;
  const Eigen::VectorXcd rs = s.dr.cast<std::complex<double>>().cwiseProduct(r);
  const Eigen::VectorXcd zs = z.cwiseQuotient(s.dc.cast<std::complex<double>>());
  return rs.norm() / (scaled_norm * zs.norm());
}

Mode make_mode(const Descriptor& d, Complex s, const Eigen::VectorXcd& z, const Scaled& scaling, double scaled_norm,
               double zero) {
  Mode mode;
  mode.eigenvalue = s;
  const double mag = std::abs(s);
  mode.rigid = mag <= zero;
  mode.natural_frequency_hz = mode.rigid ? 0.0 : mag / (2 * std::numbers::pi);
  mode.damped_frequency_hz = mode.rigid ? 0.0 : std::abs(s.imag()) / (2 * std::numbers::pi);
  mode.damping_ratio = mode.rigid || mag == 0.0 ? 0.0 : -s.real() / mag;
  mode.residual = scaled_residual(d, scaling, s, z, scaled_norm);
  mode.shape = z / z.norm();
  return mode;
}

// The pencil's eigenvector at s from a start vector rich in it: one step of inverse iteration,
// z = (A - s' E)^-1 E u with s' = s (1 + 1e-9) (complex sparse LU, equilibrated).
Eigen::VectorXcd inverse_iteration(const Descriptor& d, Complex s, const Eigen::VectorXcd& u) {
  using ComplexSparse = Eigen::SparseMatrix<Complex>;
  const Complex shifted = s * (1.0 + 1e-9) + Complex(1e-12, 0.0);
  const Scaled scaling = equilibrate(SparseMatrix(d.a - s.real() * d.e));
  ComplexSparse k = d.a.cast<Complex>() - shifted * d.e.cast<Complex>();
  k = scaling.dr.cast<Complex>().asDiagonal() * k * scaling.dc.cast<Complex>().asDiagonal();
  k.makeCompressed();
  Eigen::SparseLU<ComplexSparse, Eigen::COLAMDOrdering<int>> lu;
  lu.analyzePattern(k);
  lu.factorize(k);
  if (lu.info() != Eigen::Success) return u;
  Eigen::VectorXcd z = u;
  for (int step = 0; step < 2; ++step) {
    const Eigen::VectorXcd rhs = scaling.dr.cast<Complex>().cwiseProduct(d.e.cast<Complex>() * z);
    z = scaling.dc.cast<Complex>().cwiseProduct(lu.solve(rhs));
    z /= z.norm();
  }
  return z;
}

}  // namespace

std::vector<Mode> sparse_modes(const Descriptor& d, SparseModalOptions o, SparseModalStats* stats) {
  const int size = static_cast<int>(d.a.rows());
  if (size == 0) return {};
  if (!(o.fmax_hz > 0.0)) throw std::runtime_error("modes: fmax must be positive");
  if (!(o.shift < 0.0)) throw std::runtime_error("modes: the shift must be negative (left of the imaginary axis)");
  const double band = 2 * std::numbers::pi * o.fmax_hz;
  ShiftInvertOperator op(d.a, d.e, o.shift);
  const double scaled_norm = SparseMatrix(op.scaling().dr.asDiagonal() * d.a * op.scaling().dc.asDiagonal()).norm();
  // Eigenvalues nearest the shift come first; all with |s| <= band are found once the farthest
  // converged one lies beyond band + |shift| from the shift (then no in-band one can be missing).
  const int finite = d.num_states;  // at most n finite eigenvalues
  int nev = std::min(o.initial_count, std::max(1, finite - 2));
  for (;;) {
    const int ncv = std::min(size, std::max(2 * nev + 1, nev + 20));
    Spectra::GenEigsSolver<ShiftInvertOperator> eigs(op, nev, ncv);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, 1000, o.tolerance);
    if (eigs.info() != Spectra::CompInfo::Successful) {
      throw std::runtime_error("modes: the Arnoldi iteration did not converge for " + std::to_string(nev) +
                               " eigenvalues (" + std::to_string(eigs.num_iterations()) + " restarts)");
    }
    const Eigen::VectorXcd nu = eigs.eigenvalues();
    const Eigen::MatrixXcd vec = eigs.eigenvectors();
    if (stats) *stats = {nev, static_cast<int>(eigs.num_operations()), static_cast<int>(eigs.num_iterations()), size};
    double farthest = 0.0;
    for (int i = 0; i < nu.size(); ++i) farthest = std::max(farthest, 1.0 / std::abs(nu[i]));
    const bool covered = farthest > band + std::abs(o.shift);
    if (covered || nev >= finite - 2) {
      std::vector<Mode> out;
      for (int i = 0; i < nu.size(); ++i) {
        const Complex s = o.shift + 1.0 / nu[i];
        if (std::abs(s) > band) continue;
        if (s.imag() < -o.zero_tolerance) continue;  // the conjugate is kept
        out.push_back(make_mode(d, s, vec.col(i), op.scaling(), scaled_norm, o.zero_tolerance));
      }
      // Repeated eigenvalues: a Krylov space from one starting vector holds one vector of each
      // eigenspace, and the restarts find the others only through rounding, or not at all (a
      // body on an isotropic mount: three equal translations, two found). So T is searched
      // again deflated of everything found (DeflatedOperator): an eigenvalue of it in the band
      // is one that was missed. Its vector comes from one step of inverse iteration on the
      // pencil next to it, from the deflated operator's vector (which holds the new direction);
      // repeated until no more is found (docs/modes.md, "Repeated eigenvalues").
      Eigen::MatrixXcd found = vec;
      for (int round = 0; round < 4 && size >= 4; ++round) {
        const Eigen::MatrixXd q = real_basis(found);
        if (q.cols() >= std::min(size, finite)) break;  // nothing left to miss
        DeflatedOperator deflated(op, q);
        const int nev2 = 2, ncv2 = std::min(size, 16);
        Spectra::GenEigsSolver<DeflatedOperator> more(deflated, nev2, ncv2);
        more.init();
        // Only to tell whether a missed eigenvalue lies in the band: a loose tolerance (the
        // inverse iteration refines the vector, make_mode checks its residual) and few
        // restarts. A missed eigenvalue is in the band, far larger than what is left beyond it,
        // and converges in a few restarts; when nothing is missing, the largest left are those
        // past the band, often in the -1/beta cluster, where converging two would take long.
        more.compute(Spectra::SortRule::LargestMagn, 20, 1e-6);
        if (more.info() != Spectra::CompInfo::Successful) break;
        const Eigen::VectorXcd nu2 = more.eigenvalues();
        const Eigen::MatrixXcd vec2 = more.eigenvectors();
        Eigen::MatrixXcd added(size, 0);
        for (int i = 0; i < nu2.size(); ++i) {
          if (std::abs(nu2[i]) == 0.0) continue;
          const Complex s = o.shift + 1.0 / nu2[i];
          if (std::abs(s) > band) continue;
          // Oscillating modes only: copies of a repeated real eigenvalue (the overdamped roots
          // near -1/beta of stiffness-proportional damping, a cluster of hundreds) carry no
          // mode, and finding them two at a time would cost more than the rest.
          if (std::abs(s.imag()) <= o.zero_tolerance) continue;
          const Eigen::VectorXcd z = inverse_iteration(d, s, vec2.col(i));
          added.conservativeResize(size, added.cols() + 1);
          added.col(added.cols() - 1) = z;
          if (s.imag() < -o.zero_tolerance) continue;
          out.push_back(make_mode(d, s, z, op.scaling(), scaled_norm, o.zero_tolerance));
        }
        if (added.cols() == 0) break;
        found.conservativeResize(size, found.cols() + added.cols());
        found.rightCols(added.cols()) = added;
      }
      std::sort(out.begin(), out.end(), [](const Mode& a, const Mode& b) {
        return std::abs(a.eigenvalue) < std::abs(b.eigenvalue);
      });
      return out;
    }
    // Not simply doubled: past the band there may be a cluster (stiffness-proportional damping
    // sends every high element mode's slow root to -1/beta), and asking for eigenvalues deep in
    // it makes the Arnoldi restart hundreds of times (55 s instead of 0.8 s for the MTR 122 to
    // 400 Hz). The count inside a radius grows about in proportion to it here, so ask for the
    // count the band needs by that rule, with a 20 % margin (docs/modes.md).
    const double needed = nev * (band + std::abs(o.shift)) / farthest;
    const int next = std::clamp(static_cast<int>(std::ceil(1.2 * needed)) + 4, nev + 10, 2 * nev);
    nev = std::min(next, finite - 2);
  }
}

std::vector<Mode> dense_modes(const Descriptor& d, SparseModalOptions o) {
  const int size = static_cast<int>(d.a.rows());
  if (size == 0) return {};
  if (!(o.fmax_hz > 0.0)) throw std::runtime_error("modes: fmax must be positive");
  if (!(o.shift < 0.0)) throw std::runtime_error("modes: the shift must be negative (left of the imaginary axis)");
  const double band = 2 * std::numbers::pi * o.fmax_hz;
  // The same pencil and shift as sparse_modes, by other algorithms: a dense LU with partial
  // pivoting of the equilibrated A - sigma E, the operator (A - sigma E)^-1 E formed densely,
  // balanced, and all its eigenvalues by Eigen's real Schur form (docs/modes.md).
  const SparseMatrix k = d.a - o.shift * d.e;
  const Scaled scaled = equilibrate(k);
  const double scaled_norm = SparseMatrix(scaled.dr.asDiagonal() * d.a * scaled.dc.asDiagonal()).norm();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Eigen::MatrixXd(scaled.m));
  // (A - sigma E)^-1 E = Dc (Dr K Dc)^-1 Dr E
  Eigen::MatrixXd op = scaled.dc.asDiagonal() * lu.solve(Eigen::MatrixXd(scaled.dr.asDiagonal() * d.e));
  if (!op.allFinite()) throw std::runtime_error("modes: the dense LU of A - sigma E failed (singular at the shift)");
  Eigen::VectorXd dscale;
  balance(op, dscale);
  Eigen::EigenSolver<Eigen::MatrixXd> es(op);
  if (es.info() != Eigen::Success) throw std::runtime_error("modes: the dense eigen-solution did not converge");
  const Eigen::VectorXcd nu = es.eigenvalues();
  std::vector<Mode> out;
  for (int i = 0; i < nu.size(); ++i) {
    if (std::abs(nu[i]) * (band + std::abs(o.shift)) < 1.0) continue;  // beyond the band (or infinite)
    const Complex s = o.shift + 1.0 / nu[i];
    if (std::abs(s) > band) continue;
    if (s.imag() < -o.zero_tolerance) continue;  // the conjugate is kept
    const Eigen::VectorXcd z = dscale.cast<Complex>().asDiagonal() * es.eigenvectors().col(i);
    out.push_back(make_mode(d, s, z, scaled, scaled_norm, o.zero_tolerance));
  }
  std::sort(out.begin(), out.end(), [](const Mode& a, const Mode& b) {
    return std::abs(a.eigenvalue) < std::abs(b.eigenvalue);
  });
  return out;
}

struct ShiftedPencilSolver::Impl {
  SparseMatrix e;
  ShiftInvertOperator op;
  Impl(const Descriptor& d, double sigma) : e(d.e), op(d.a, e, sigma) {}
};

ShiftedPencilSolver::ShiftedPencilSolver(const Descriptor& d, double sigma)
    : impl_(std::make_unique<Impl>(d, sigma)) {}
ShiftedPencilSolver::~ShiftedPencilSolver() = default;

Eigen::MatrixXd ShiftedPencilSolver::solve(const Eigen::MatrixXd& b) const {
  Eigen::MatrixXd x(b.rows(), b.cols());
  for (int c = 0; c < b.cols(); ++c) x.col(c) = impl_->op.solve(b.col(c));
  return x;
}

Eigen::MatrixXcd ShiftedPencilSolver::solve(const Eigen::MatrixXcd& b) const {
  const Eigen::MatrixXd re = solve(Eigen::MatrixXd(b.real())), im = solve(Eigen::MatrixXd(b.imag()));
  return re.cast<Complex>() + Complex(0.0, 1.0) * im.cast<Complex>();
}

double pencil_residual(const Descriptor& d, std::complex<double> s, const Eigen::VectorXcd& z, double shift) {
  const Scaled scaling = equilibrate(SparseMatrix(d.a - shift * d.e));
  const double norm = SparseMatrix(scaling.dr.asDiagonal() * d.a * scaling.dc.asDiagonal()).norm();
  return scaled_residual(d, scaling, s, z, norm);
}

Eigen::VectorXcd port_shape(const Descriptor& d, const Mode& mode) {
  Eigen::VectorXcd y = d.port_motion.cast<Complex>() * mode.shape;
  // Phase and scale: the largest translation becomes real and 1.
  int best = -1;
  double big = 0.0;
  for (int p = 0; p < static_cast<int>(d.ports.size()); ++p) {
    for (int k = 0; k < 3; ++k) {
      const double v = std::abs(y[6 * p + k]);
      if (v > big) big = v, best = 6 * p + k;
    }
  }
  if (best >= 0) y /= y[best];
  return y;
}

Eigen::MatrixXd mac(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  if (a.rows() != b.rows()) {
    throw std::invalid_argument("mac: shapes of " + std::to_string(a.rows()) + " and " +
                                std::to_string(b.rows()) + " values");
  }
  Eigen::MatrixXd m(a.cols(), b.cols());
  for (int i = 0; i < a.cols(); ++i) {
    for (int j = 0; j < b.cols(); ++j) {
      const double num = std::norm(a.col(i).dot(b.col(j)));
      const double den = a.col(i).squaredNorm() * b.col(j).squaredNorm();
      m(i, j) = den > 0.0 ? num / den : 0.0;
    }
  }
  return m;
}

namespace {

// Least-squares rigid motion u_i = t + theta x (r_i - c) of a point set; returns [t; theta] and
// the share of |u|^2 it explains.
struct RigidFit {
  Eigen::Vector3d t, theta, centre;
  double share = 0.0;
  double length_x = 0.0, length_y = 0.0, length_z = 0.0;  // RMS arms about the centre
};

RigidFit rigid_fit(const std::vector<Eigen::Vector3d>& r, const std::vector<Eigen::Vector3d>& u) {
  RigidFit f;
  const int n = static_cast<int>(r.size());
  f.centre.setZero();
  for (const auto& p : r) f.centre += p / n;
  Eigen::MatrixXd a(3 * n, 6);
  Eigen::VectorXd b(3 * n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d q = r[i] - f.centre;
    Eigen::Matrix3d skew;
    skew << 0, q.z(), -q.y(), -q.z(), 0, q.x(), q.y(), -q.x(), 0;  // theta x q = skew * theta
    a.block<3, 3>(3 * i, 0).setIdentity();
    a.block<3, 3>(3 * i, 3) = skew;
    b.segment<3>(3 * i) = u[i];
    f.length_x += q.x() * q.x() / n;
    f.length_y += q.y() * q.y() / n;
    f.length_z += q.z() * q.z() / n;
  }
  f.length_x = std::sqrt(f.length_x), f.length_y = std::sqrt(f.length_y), f.length_z = std::sqrt(f.length_z);
  const Eigen::VectorXd sol = a.completeOrthogonalDecomposition().solve(b);
  f.t = sol.head<3>();
  f.theta = sol.tail<3>();
  const double total = b.squaredNorm();
  f.share = total > 0.0 ? 1.0 - (a * sol - b).squaredNorm() / total : 1.0;
  return f;
}

// Winner among named measures: name, share of the winner in the sum of squares.
std::pair<std::string, double> winner(const std::vector<std::pair<std::string, double>>& m) {
  double sum = 0.0, best = -1.0;
  std::string name;
  for (const auto& [k, v] : m) {
    sum += v * v;
    if (v > best) best = v, name = k;
  }
  return {name, sum > 0.0 ? best * best / sum : 0.0};
}

std::pair<std::string, double> rigid_kind(const RigidFit& f) {
  const double lx = std::max(f.length_x, 1e-3), ly = std::max(f.length_y, 1e-3);
  const double lxy = std::max(std::hypot(f.length_x, f.length_y), 1e-3);
  return winner({{"surge", std::abs(f.t.x())},
                 {"sway", std::abs(f.t.y())},
                 {"heave", std::abs(f.t.z())},
                 {"roll", std::abs(f.theta.x()) * ly},
                 {"pitch", std::abs(f.theta.y()) * lx},
                 {"yaw", std::abs(f.theta.z()) * lxy}});
}

// Real shape: the complex one turned so that its largest entry is real (lightly damped modes
// are nearly real after that).
std::vector<Eigen::Vector3d> translations(const Eigen::VectorXcd& y, const std::vector<int>& ports) {
  std::vector<Eigen::Vector3d> u;
  for (int p : ports) u.emplace_back(y.segment<3>(6 * p).real());
  return u;
}

}  // namespace

ModeName name_mode(const Descriptor& d, const Mode& mode, const std::vector<std::string>& chassis) {
  ModeName out;
  if (mode.rigid) {
    out.name = "rigid";
    out.clarity = 1.0;
    out.rigid_share = 1.0;
    out.evidence = "zero eigenvalue";
    return out;
  }
  const Eigen::VectorXcd y = port_shape(d, mode);
  std::vector<int> frame;
  std::map<std::string, std::vector<int>> others;
  for (int p = 0; p < static_cast<int>(d.ports.size()); ++p) {
    if (!d.ports[p].connected) continue;
    if (std::find(chassis.begin(), chassis.end(), d.ports[p].component) != chassis.end()) {
      frame.push_back(p);
    } else {
      others[d.ports[p].component].push_back(p);
    }
  }
  if (frame.empty()) throw std::runtime_error("modes: no connected port on the chassis components");
  std::vector<Eigen::Vector3d> r;
  for (int p : frame) r.push_back(d.ports[p].position);
  const std::vector<Eigen::Vector3d> u = translations(y, frame);
  const RigidFit fit = rigid_fit(r, u);
  out.rigid_share = fit.share;
  double frame_rms = 0.0;
  for (const auto& v : u) frame_rms += v.squaredNorm() / u.size();
  frame_rms = std::sqrt(frame_rms);

  // Local mode: another component moves far more than the chassis. Of the components that move
  // nearly as much as the one that moves most (90 %), the one with the most connected ports
  // gives the name (the front axle rather than the wheel on its hub).
  std::map<std::string, double> motion;
  double local_max = 0.0;
  for (const auto& [name, ports] : others) {
    for (int p : ports) {
      const double v = y.segment<3>(6 * p).real().norm();
      motion[name] = std::max(motion[name], v);
      local_max = std::max(local_max, v);
    }
  }
  std::string local;
  std::size_t local_ports = 0;
  for (const auto& [name, v] : motion) {
    if (v >= 0.9 * local_max && others[name].size() > local_ports) local = name, local_ports = others[name].size();
  }
  std::ostringstream ev;
  ev.precision(3);
  if (local_max > 3.0 * frame_rms) {
    std::vector<Eigen::Vector3d> rl;
    for (int p : others[local]) rl.push_back(d.ports[p].position);
    const RigidFit lf = rigid_fit(rl, translations(y, others[local]));
    const auto [kind, clarity] = rigid_kind(lf);
    out.name = local + "_" + kind;
    out.clarity = clarity * (1.0 - frame_rms / local_max);
    ev << local << " moves " << local_max / std::max(frame_rms, 1e-300) << " times the chassis RMS; its motion is "
       << kind << " (" << clarity << " of its rigid-body measures)";
    out.evidence = ev.str();
    return out;
  }

  if (fit.share >= 0.6) {
    const auto [kind, clarity] = rigid_kind(fit);
    out.name = kind;
    out.clarity = clarity * fit.share;
    ev << "chassis motion " << fit.share << " rigid; " << kind << " is " << clarity
       << " of the rigid-body measures (sum of squares)";
    out.evidence = ev.str();
    return out;
  }

  // Elastic: the deflection left after the rigid-body part, split into the parts symmetric and
  // antisymmetric about the vehicle's centre plane y = 0 (mirror point: nearest chassis port at
  // (x, -y, z)).
  std::vector<Eigen::Vector3d> e(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    e[i] = u[i] - (fit.t + fit.theta.cross(r[i] - fit.centre));
  }
  double sym = 0.0, anti = 0.0, lateral = 0.0, vertical = 0.0, longitudinal = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Eigen::Vector3d mirror(r[i].x(), -r[i].y(), r[i].z());
    std::size_t j = 0;
    double best = 1e300;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const double dist = (r[k] - mirror).norm();
      if (dist < best) best = dist, j = k;
    }
    sym += std::pow(e[i].z() + e[j].z(), 2);
    anti += std::pow(e[i].z() - e[j].z(), 2);
    vertical += e[i].z() * e[i].z();
    lateral += e[i].y() * e[i].y();
    longitudinal += e[i].x() * e[i].x();
  }
  if (lateral > vertical && lateral > longitudinal) {
    out.name = "lateral_bending";
    out.clarity = lateral / (lateral + vertical + longitudinal);
    ev << "elastic chassis motion mostly lateral (" << out.clarity << " of it)";
  } else if (longitudinal > vertical) {
    out.name = "longitudinal";
    out.clarity = longitudinal / (lateral + vertical + longitudinal);
    ev << "elastic chassis motion mostly along x (" << out.clarity << " of it)";
  } else {
    const bool symmetric = sym >= anti;
    out.name = symmetric ? "bending" : "torsion";
    out.clarity = std::max(sym, anti) / (sym + anti);
    ev << "chassis motion " << fit.share << " rigid; vertical elastic deflection "
       << (symmetric ? "symmetric" : "antisymmetric") << " left/right (" << out.clarity << " of it)";
  }
  out.evidence = ev.str();
  return out;
}

}  // namespace mowersim::coupling
