#include "master/analysis/frf.hpp"

#include <Eigen/SparseLU>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mowersim::analysis {

namespace {
using Complex = std::complex<double>;
using ComplexSparse = Eigen::SparseMatrix<Complex>;
}  // namespace

FrfQuantity frf_quantity(const std::string& text) {
  if (text == "receptance") return FrfQuantity::receptance;
  if (text == "mobility") return FrfQuantity::mobility;
  if (text == "accelerance") return FrfQuantity::accelerance;
  throw std::invalid_argument("FRF quantity must be receptance, mobility or accelerance, got '" +
                              text + "'");
}

std::string to_string(FrfQuantity q) {
  switch (q) {
    case FrfQuantity::receptance:
      return "receptance";
    case FrfQuantity::mobility:
      return "mobility";
    case FrfQuantity::accelerance:
      return "accelerance";
  }
  return "";
}

std::string frf_unit(FrfQuantity q) {
  switch (q) {
    case FrfQuantity::receptance:
      return "m/N";
    case FrfQuantity::mobility:
      return "m/s/N";
    case FrfQuantity::accelerance:
      return "m/s2/N";
  }
  return "";
}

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

FrfSet analytic_frf(const coupling::Descriptor& d, const std::vector<double>& frequency_hz,
                    FrfQuantity quantity) {
  const Eigen::Index n = d.a.rows();
  if (d.a.cols() != n || d.e.rows() != n || d.e.cols() != n || d.b.rows() != n || d.c.cols() != n) {
    std::ostringstream s;
    s << "analytic FRF: descriptor sizes do not fit: A " << d.a.rows() << "x" << d.a.cols()
      << ", E " << d.e.rows() << "x" << d.e.cols() << ", B " << d.b.rows() << "x" << d.b.cols()
      << ", C " << d.c.rows() << "x" << d.c.cols();
    throw std::invalid_argument(s.str());
  }
  for (double f : frequency_hz) {
    if (!std::isfinite(f) || f < 0.0) {
      throw std::invalid_argument("analytic FRF: frequency " + std::to_string(f) +
                                  " Hz is negative or not finite");
    }
  }
  FrfSet out;
  out.quantity = quantity;
  out.frequency_hz = frequency_hz;
  out.input_names = d.input_names;
  out.output_names = d.output_names;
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
