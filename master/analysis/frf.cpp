#include "master/analysis/frf.hpp"

#include "master/analysis/frf_detail.hpp"
#include "master/analysis/krylov_frf.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mowersim::analysis {

namespace {
using Complex = std::complex<double>;
using ComplexSparse = Eigen::SparseMatrix<Complex>;
}  // namespace

std::vector<std::complex<double>> FrfSet::curve(int output, int input) const {
  std::vector<std::complex<double>> c;
  c.reserve(h.size());
  for (const Eigen::MatrixXcd& m : h) c.push_back(m(output, input));
  return c;
}

std::vector<double> frequency_lines(double f_min_hz, double f_max_hz, int count) {
  if (!std::isfinite(f_min_hz) || !std::isfinite(f_max_hz) || f_min_hz < 0.0 ||
      f_max_hz < f_min_hz || count < 1) {
    std::ostringstream s;
    s << "frequency lines need 0 <= f_min <= f_max (finite) and count >= 1, got f_min " << f_min_hz
      << " Hz, f_max " << f_max_hz << " Hz, count " << count;
    throw std::invalid_argument(s.str());
  }
  std::vector<double> f(count, f_min_hz);
  for (int i = 1; i < count; ++i) f[i] = f_min_hz + (f_max_hz - f_min_hz) * i / (count - 1);
  return f;
}

namespace {

void scale(Eigen::MatrixXcd& h, FrfQuantity quantity, double w) {
  h *= from_receptance(quantity, w);
}

[[noreturn]] void singular_at(double f, const std::string& why) {
  std::ostringstream s;
  s << "analytic FRF: jw E - A is singular at " << f << " Hz (" << why
    << "): an undamped mode or, at 0 Hz, a rigid-body mode";
  throw std::runtime_error(s.str());
}

}  // namespace

namespace detail {

ConstraintProjector::ConstraintProjector(const coupling::Descriptor& d, const std::string& who) {
  const int n = d.num_states, m = d.num_multipliers;
  ax_ = d.a.topLeftCorner(n, n);
  w_ = d.a.topRightCorner(n, m);
  dp_ = d.a.bottomLeftCorner(m, n);
  dv_ = dp_ * ax_;
  if (m == 0) return;
  const coupling::SparseMatrix dpw = dp_ * w_;
  if (dpw.nonZeros() > 0 && Eigen::MatrixXd(dpw).cwiseAbs().maxCoeff() > 1e-9 * d.a.norm()) {
    throw std::runtime_error(who + ": the multipliers act on the position constraints directly "
                             "(Dp W != 0); use the sparse_lu solver");
  }
  lu_.compute(Eigen::MatrixXd(coupling::SparseMatrix(dv_ * w_)));
  if (!lu_.isInvertible()) throw std::runtime_error(who + ": the constraint forces are singular (Dv W)");
}

FrfSet checked_frf_set(const coupling::Descriptor& d, const std::vector<double>& frequency_hz,
                       FrfQuantity quantity, const std::string& who) {
  const Eigen::Index n = d.a.rows();
  if (d.a.cols() != n || d.e.rows() != n || d.e.cols() != n || d.b.rows() != n || d.c.cols() != n) {
    std::ostringstream s;
    s << who << ": descriptor sizes do not fit: A " << d.a.rows() << "x" << d.a.cols() << ", E "
      << d.e.rows() << "x" << d.e.cols() << ", B " << d.b.rows() << "x" << d.b.cols() << ", C "
      << d.c.rows() << "x" << d.c.cols();
    throw std::invalid_argument(s.str());
  }
  for (double f : frequency_hz) {
    if (!std::isfinite(f) || f < 0.0) {
      throw std::invalid_argument(who + ": frequency " + std::to_string(f) +
                                  " Hz is negative or not finite");
    }
  }
  FrfSet out;
  out.quantity = quantity;
  out.frequency_hz = frequency_hz;
  out.input_names = d.input_names;
  out.output_names = d.output_names;
  return out;
}

// Gaussian elimination with partial pivoting between the two rows that can hold column k's
// entries (row k and k+1), which keeps the Hessenberg form.
void hessenberg_solve(const RowMajorComplex& minus_h, double tiny, Complex s, double f,
                      RowMajorComplex& m, RowMajorComplex& r) {
  const Eigen::Index n = minus_h.rows();
  m = minus_h;  // contiguous copy of -H
  m.diagonal().array() += s;
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (std::abs(m(k + 1, k)) > std::abs(m(k, k))) {
      m.row(k).tail(n - k).swap(m.row(k + 1).tail(n - k));
      r.row(k).swap(r.row(k + 1));
    }
    if (std::abs(m(k, k)) <= tiny) singular_at(f, "zero pivot in the Hessenberg elimination");
    const Complex l = m(k + 1, k) / m(k, k);
    if (l != Complex(0.0)) {
      m.row(k + 1).tail(n - k - 1) -= l * m.row(k).tail(n - k - 1);
      r.row(k + 1) -= l * r.row(k);
    }
    m(k + 1, k) = 0.0;
  }
  if (n > 0 && std::abs(m(n - 1, n - 1)) <= tiny) {
    singular_at(f, "zero pivot in the Hessenberg elimination");
  }
  m.triangularView<Eigen::Upper>().solveInPlace(r);
}

}  // namespace detail

namespace {

FrfSet hessenberg_frf(const coupling::Descriptor& d, FrfSet out) {
  const int n = d.num_states, m = d.num_multipliers;
  const detail::ConstraintProjector projector(d, "analytic FRF (hessenberg)");
  const Eigen::MatrixXd ax = Eigen::MatrixXd(projector.ax());
  const Eigen::MatrixXd bx = Eigen::MatrixXd(d.b).topRows(n);
  const Eigen::MatrixXd cx = Eigen::MatrixXd(d.c).leftCols(n);
  Eigen::MatrixXd basis = Eigen::MatrixXd::Identity(n, n);
  // P A_x and P B_x (Dv x' = 0 with x' = A_x x + W lambda + B_x u gives lambda), then their
  // projection on the null space N of [Dp; Dv].
  const Eigen::MatrixXd a_red = projector.constrain(ax), b_red = projector.constrain(bx);
  if (m > 0) {
    Eigen::MatrixXd dd(2 * m, n);
    dd << Eigen::MatrixXd(projector.dp()), Eigen::MatrixXd(projector.dv());
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(dd, Eigen::ComputeFullV);
    const auto& sv = svd.singularValues();
    int rank = 0;
    for (int i = 0; i < sv.size(); ++i)
      if (sv[i] > 1e-10 * sv[0]) ++rank;
    basis = svd.matrixV().rightCols(n - rank);
  }
  const Eigen::MatrixXd ar = basis.transpose() * a_red * basis;
  Eigen::HessenbergDecomposition<Eigen::MatrixXd> hd(ar);
  const detail::RowMajorComplex minus_h = (-Eigen::MatrixXd(hd.matrixH())).cast<Complex>();
  const Eigen::MatrixXd q = hd.matrixQ();
  const Eigen::MatrixXcd b_h = (q.transpose() * basis.transpose() * b_red).cast<Complex>();
  const Eigen::MatrixXcd c_h = (cx * basis * q).cast<Complex>();
  // A pivot below 1e-14 of the largest entry of H (or of 1) counts as zero: singular line.
  const double tiny = 1e-14 * std::max(1.0, minus_h.cwiseAbs().maxCoeff());
  detail::RowMajorComplex work, z;
  for (double f : out.frequency_hz) {
    const double om = 2.0 * M_PI * f;
    z = b_h;
    detail::hessenberg_solve(minus_h, tiny, Complex(0.0, om), f, work, z);
    Eigen::MatrixXcd h = c_h * z;
    scale(h, out.quantity, om);
    out.h.push_back(std::move(h));
  }
  return out;
}

}  // namespace

FrfSet analytic_frf(const coupling::Descriptor& d, const std::vector<double>& frequency_hz,
                    FrfQuantity quantity, FrfSolver solver) {
  FrfSet out = detail::checked_frf_set(d, frequency_hz, quantity, "analytic FRF");
  if (solver == FrfSolver::hessenberg) return hessenberg_frf(d, std::move(out));
  if (solver == FrfSolver::krylov) return krylov_frf(d, frequency_hz, quantity);
  // E and A on the union pattern of both (explicit zeros kept), so that the values of
  // jw E - A can be written straight into one matrix whose pattern never changes.
  const ComplexSparse e = d.e.cast<Complex>(), a = d.a.cast<Complex>();
  ComplexSparse e_on = e + Complex(0.0) * a;
  ComplexSparse a_on = Complex(0.0) * e + a;
  e_on.makeCompressed();
  a_on.makeCompressed();
  ComplexSparse k = a_on;
  const Eigen::MatrixXcd b = Eigen::MatrixXd(d.b).cast<Complex>();
  const ComplexSparse c = d.c.cast<Complex>();
  Eigen::SparseLU<ComplexSparse, Eigen::COLAMDOrdering<int>> lu;
  lu.analyzePattern(k);
  const Eigen::Index nnz = k.nonZeros();
  for (double f : frequency_hz) {
    const double w = 2.0 * M_PI * f;
    const Complex jw(0.0, w);
    for (Eigen::Index i = 0; i < nnz; ++i) {
      k.valuePtr()[i] = jw * e_on.valuePtr()[i] - a_on.valuePtr()[i];
    }
    lu.factorize(k);
    if (lu.info() != Eigen::Success) {
      std::ostringstream s;
      s << "analytic FRF: jw E - A is singular at " << f << " Hz (" << lu.lastErrorMessage()
        << "): an undamped mode or, at 0 Hz, a rigid-body mode";
      throw std::runtime_error(s.str());
    }
    Eigen::MatrixXcd h = c * lu.solve(b);
    switch (quantity) {
      case FrfQuantity::receptance:
        break;
      case FrfQuantity::mobility:
        h *= jw;
        break;
      case FrfQuantity::accelerance:
        h *= -w * w;
        break;
    }
    out.h.push_back(std::move(h));
  }
  return out;
}

}  // namespace mowersim::analysis
