#include "master/analysis/modal_id.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mowersim::analysis {
namespace {

using Complex = std::complex<double>;
constexpr double kTwoPi = 2.0 * M_PI;

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("modal identification: " + what);
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The lines of the band with their weights, checked.
struct BandData {
  int outputs = 0, inputs = 0;
  std::vector<double> frequency_hz;
  std::vector<double> omega;        // rad/s
  std::vector<Eigen::MatrixXcd> h;  // per line
  Eigen::MatrixXd weight;           // outputs x lines, mean 1
};

void check_options(const ModalIdOptions& o) {
  if (o.order_min < 1) fail("order_min " + std::to_string(o.order_min) + " is below 1");
  if (o.order_max < o.order_min)
    fail("order_max " + std::to_string(o.order_max) + " is below order_min " +
         std::to_string(o.order_min));
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) fail(std::string(name) + " " + number(v) + " is not > 0");
  };
  positive(o.frequency_tolerance, "frequency_tolerance");
  positive(o.damping_tolerance, "damping_tolerance");
  positive(o.mac_min, "mac_min");
  positive(o.min_stable_fraction, "min_stable_fraction");
  positive(o.damping_max, "damping_max");
  positive(o.coherence_max, "coherence_max");
  if (o.mac_min > 1.0) fail("mac_min " + number(o.mac_min) + " is above 1");
  if (o.min_stable_fraction > 1.0)
    fail("min_stable_fraction " + number(o.min_stable_fraction) + " is above 1");
  if (o.coherence_max >= 1.0) fail("coherence_max " + number(o.coherence_max) + " is not < 1");
  if (!(o.band_min_hz >= 0.0) || !(o.band_max_hz >= 0.0) || !std::isfinite(o.band_min_hz) ||
      !std::isfinite(o.band_max_hz))
    fail("band " + number(o.band_min_hz) + " .. " + number(o.band_max_hz) + " Hz is not >= 0");
  if (o.band_max_hz > 0.0 && o.band_max_hz < o.band_min_hz)
    fail("band_max_hz " + number(o.band_max_hz) + " is below band_min_hz " + number(o.band_min_hz));
}

BandData prepare(const MeasuredFrf& frf, const ModalIdOptions& opt, int min_lines) {
  check_options(opt);
  const std::size_t n = frf.frequency_hz.size();
  if (n == 0) fail("no frequency lines");
  if (frf.h.size() != n)
    fail(std::to_string(frf.h.size()) + " FRF matrices for " + std::to_string(n) + " lines");
  const Eigen::Index no = frf.h[0].rows(), ni = frf.h[0].cols();
  if (no < 1 || ni < 1) fail("the FRF matrix of the first line is empty");
  const bool has_var = !frf.variance.empty(), has_coh = !frf.coherence.empty();
  if (has_var && has_coh) fail("both variance and coherence given (give one)");
  if (has_var && frf.variance.size() != n)
    fail(std::to_string(frf.variance.size()) + " variance matrices for " + std::to_string(n) +
         " lines");
  if (has_coh && frf.coherence.size() != n)
    fail(std::to_string(frf.coherence.size()) + " coherence matrices for " + std::to_string(n) +
         " lines");
  for (std::size_t k = 0; k < n; ++k) {
    const double f = frf.frequency_hz[k];
    const std::string at = "line " + std::to_string(k) + " (" + number(f) + " Hz)";
    if (!(f > 0.0) || !std::isfinite(f)) fail(at + ": frequency is not > 0");
    if (k > 0 && !(f > frf.frequency_hz[k - 1])) fail(at + ": lines are not increasing");
    if (frf.h[k].rows() != no || frf.h[k].cols() != ni)
      fail(at + ": FRF is " + std::to_string(frf.h[k].rows()) + " x " +
           std::to_string(frf.h[k].cols()) + ", the first line's " + std::to_string(no) + " x " +
           std::to_string(ni));
    if (!frf.h[k].allFinite()) fail(at + ": FRF has a non-finite entry");
    if (has_var) {
      const Eigen::MatrixXd& v = frf.variance[k];
      if (v.rows() != no || v.cols() != ni) fail(at + ": variance matrix of another size");
      if (!v.allFinite() || !(v.minCoeff() > 0.0))
        fail(at + ": variance " + number(v.minCoeff()) + " is not finite and > 0");
    }
    if (has_coh) {
      const Eigen::MatrixXd& c = frf.coherence[k];
      if (c.rows() != no || c.cols() != ni) fail(at + ": coherence matrix of another size");
      if (!c.allFinite() || c.minCoeff() < 0.0 || c.maxCoeff() > 1.0)
        fail(at + ": coherence outside [0, 1]");
    }
  }

  BandData d;
  d.outputs = static_cast<int>(no);
  d.inputs = static_cast<int>(ni);
  std::vector<std::size_t> used;
  for (std::size_t k = 0; k < n; ++k) {
    const double f = frf.frequency_hz[k];
    if (f < opt.band_min_hz || (opt.band_max_hz > 0.0 && f > opt.band_max_hz)) continue;
    used.push_back(k);
    d.frequency_hz.push_back(f);
    d.omega.push_back(kTwoPi * f);
    d.h.push_back(frf.h[k]);
  }
  if (static_cast<int>(used.size()) < min_lines)
    fail("the band " + number(opt.band_min_hz) + " .. " + number(opt.band_max_hz) + " Hz holds " +
         std::to_string(used.size()) + " lines, order " + std::to_string(opt.order_max) +
         " needs at least " + std::to_string(min_lines));

  // Weights 1 / sigma per output and line (the equation error of output o at a line is
  // weighted as a whole, so its inputs' variances are averaged).
  const int lines = static_cast<int>(used.size());
  d.weight = Eigen::MatrixXd::Ones(no, lines);
  if (has_var || has_coh) {
    Eigen::VectorXd h2max = Eigen::VectorXd::Zero(no);  // per output, over the band
    for (const auto& hk : d.h) h2max = h2max.cwiseMax(hk.cwiseAbs2().rowwise().maxCoeff());
    for (int j = 0; j < lines; ++j) {
      const std::size_t k = used[j];
      for (Eigen::Index o = 0; o < no; ++o) {
        double var = 0.0;
        for (Eigen::Index i = 0; i < ni; ++i) {
          if (has_var) {
            var += frf.variance[k](o, i);
          } else {
            const double g2 = std::min(frf.coherence[k](o, i), opt.coherence_max);
            // |H|^2 floored at 1e-24 of the output's largest: a zero H would be an infinite
            // weight.
            const double h2 = std::max(std::norm(frf.h[k](o, i)), 1e-24 * h2max[o]);
            var += g2 > 0.0 ? h2 * (1.0 - g2) / g2 : std::numeric_limits<double>::infinity();
          }
        }
        var /= static_cast<double>(ni);
        d.weight(o, j) = std::isfinite(var) ? 1.0 / std::sqrt(var) : 0.0;
      }
    }
    const double mean = d.weight.mean();
    if (!(mean > 0.0)) fail("every weight is zero (coherence 0 at every line)");
    d.weight /= mean;
  }
  return d;
}

// (jw)^q of the measured type relative to receptance.
Complex type_factor(double omega, FrfType type) {
  switch (type) {
    case FrfType::receptance:
      return 1.0;
    case FrfType::mobility:
      return Complex(0.0, omega);
    case FrfType::accelerance:
      return Complex(-omega * omega, 0.0);
  }
  return 1.0;
}

// Index of the pole of `previous` nearest to `lambda` in |lambda - lambda'| / |lambda|, -1 if
// there is none.
int nearest(const std::vector<DiagramPole>& previous, Complex lambda) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < previous.size(); ++j) {
    const double d = std::abs(previous[j].pole - lambda);
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(j);
    }
  }
  return best;
}

}  // namespace

double modal_assurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  const double na = a.squaredNorm(), nb = b.squaredNorm();
  if (na == 0.0 || nb == 0.0) return 0.0;
  return std::norm(a.dot(b)) / (na * nb);  // a.dot(b) = a^H b
}

Eigen::MatrixXcd ModalModel::evaluate(double frequency_hz, FrfType type) const {
  if (!(frequency_hz > 0.0) || !std::isfinite(frequency_hz))
    throw std::invalid_argument("modal model: frequency " + number(frequency_hz) +
                                " Hz is not > 0");
  const double w = kTwoPi * frequency_hz;
  const Complex jw(0.0, w);
  Eigen::MatrixXcd h = lower_residual.cast<Complex>() / (jw * jw) + upper_residual.cast<Complex>() +
                       upper_residual_quadratic.cast<Complex>() * (jw * jw);
  for (std::size_t r = 0; r < poles.size(); ++r)
    h += residues[r] / (jw - poles[r]) + residues[r].conjugate() / (jw - std::conj(poles[r]));
  return h * type_factor(w, type);
}

StabilizationDiagram stabilization_diagram(const MeasuredFrf& frf, const ModalIdOptions& opt) {
  const BandData d = prepare(frf, opt, opt.order_max + 1);
  const int no = d.outputs, ni = d.inputs, pmax = opt.order_max;
  const int lines = static_cast<int>(d.omega.size());

  StabilizationDiagram diagram;
  diagram.band_min_hz = d.frequency_hz.front();
  diagram.band_max_hz = d.frequency_hz.back();
  diagram.lines = lines;
  // Sampling-time trick: the last line at the Nyquist angle pi.
  const double f_first = d.frequency_hz.front(), f_last = d.frequency_hz.back();
  diagram.shift_hz = 0.0;
  if (opt.band_mapping == BandMapping::shifted ||
      (opt.band_mapping == BandMapping::automatic && f_first > 0.1 * f_last))
    diagram.shift_hz = f_first;
  diagram.dt = 1.0 / (2.0 * (f_last - diagram.shift_hz));
  const double dt = diagram.dt, w0 = kTwoPi * diagram.shift_hz;

  // Reduced normal equations (Guillaume et al. 2003): per output o
  //   R_o = Re(X_o^H X_o), S_o = Re(X_o^H Y_o), T_o = Re(Y_o^H Y_o),
  //   X_o(k, r) = w_ok Omega_k^r, Y_o(k, r Ni + i) = -w_ok Omega_k^r H_oi(k),
  // so that sum_o |X_o beta_o + Y_o alpha|^2 is the weighted equation error. Their entries
  // depend on s - r only (Toeplitz blocks), e.g. R_o(r, s) = Re sum_k w_ok^2 Omega_k^(s - r):
  // the sums for the lags -pmax .. pmax are one product of the lag basis with the per-line
  // weights and FRF products, O(lines pmax Ni^2) instead of O(lines pmax^2 Ni^2).
  // H is scaled by its largest modulus (alpha does not change).
  double hmax = 0.0;
  for (const auto& hk : d.h) hmax = std::max(hmax, hk.cwiseAbs().maxCoeff());
  if (!(hmax > 0.0)) fail("the FRFs are zero at every line of the band");
  const int lags = 2 * pmax + 1, qmax = (pmax + 1) * ni, terms = 1 + ni + ni * ni;
  Eigen::MatrixXcd lag_basis(lags, lines);  // Omega_k^(lag - pmax)
  for (int k = 0; k < lines; ++k)
    for (int l = 0; l < lags; ++l)
      lag_basis(l, k) = std::polar(1.0, (l - pmax) * (d.omega[k] - w0) * dt);
  // The columns of order p are the first ones of order pmax, so the matrices are built once for
  // pmax and each order takes their leading blocks. With R_o = L_o L_o^T (Cholesky; L_o of
  // order p is the leading block of L_o of pmax) and G_o = L_o^-1 S_o (forward substitution:
  // its first p + 1 rows are those of order p), S_o^T R_o^-1 S_o of order p is the sum of
  // g_or^T g_or over the rows r <= p of G_o, on the first (p + 1) Ni columns.
  Eigen::MatrixXd t_sum = Eigen::MatrixXd::Zero(qmax, qmax);
  std::vector<Eigen::MatrixXd> chol(no), g(no);
  for (int o = 0; o < no; ++o) {
    Eigen::MatrixXcd v(lines, terms);
    for (int k = 0; k < lines; ++k) {
      const double w2 = d.weight(o, k) * d.weight(o, k);
      const Eigen::VectorXcd hk = d.h[k].row(o).transpose() / hmax;
      v(k, 0) = w2;
      for (int i = 0; i < ni; ++i) v(k, 1 + i) = w2 * hk[i];
      for (int i = 0; i < ni; ++i)
        for (int i2 = 0; i2 < ni; ++i2) v(k, 1 + ni + i * ni + i2) = w2 * std::conj(hk[i]) * hk[i2];
    }
    const Eigen::MatrixXd c = (lag_basis * v).real();  // lags x terms
    Eigen::MatrixXd rr(pmax + 1, pmax + 1), ss(pmax + 1, qmax);
    for (int r = 0; r <= pmax; ++r)
      for (int s = 0; s <= pmax; ++s) {
        const int l = s - r + pmax;
        rr(r, s) = c(l, 0);
        for (int i = 0; i < ni; ++i) {
          ss(r, s * ni + i) = -c(l, 1 + i);
          for (int i2 = 0; i2 < ni; ++i2)
            t_sum(r * ni + i, s * ni + i2) += c(l, 1 + ni + i * ni + i2);
        }
      }
    // With the band on a small arc (BandMapping::from_zero and a band far from 0 Hz) the high
    // powers of Omega are nearly dependent on the lines and R_o can be singular to rounding:
    // then a ridge of 1e-10 of its diagonal keeps the factorisation defined (it only damps
    // numerator components that the lines do not see).
    Eigen::LLT<Eigen::MatrixXd> llt(rr);
    if (llt.info() != Eigen::Success) {
      rr.diagonal().array() += 1e-10 * rr(0, 0);
      llt.compute(rr);
    }
    if (llt.info() != Eigen::Success)
      fail("output " + std::to_string(o) + ": the basis of order " + std::to_string(pmax) +
           " is singular on the " + std::to_string(lines) + " lines of the band (lower order_max)");
    chol[o] = llt.matrixL();
    g[o] = llt.matrixL().solve(ss);
  }

  Eigen::MatrixXd sg = Eigen::MatrixXd::Zero(qmax, qmax);  // sum_o sum_{r <= p} g_or^T g_or
  for (int p = 0; p <= pmax; ++p) {
    for (int o = 0; o < no; ++o) sg += g[o].row(p).transpose() * g[o].row(p);
    if (p < opt.order_min) continue;
    const int q = (p + 1) * ni, qa = p * ni;
    const Eigen::MatrixXd m = t_sum.topLeftCorner(q, q) - sg.topLeftCorner(q, q);
    // alpha_p = I (PolyMAX's constraint): M_aa alpha_a = -M_ab.
    Eigen::MatrixXd alpha(q, ni);
    alpha.bottomRows(ni).setIdentity();
    alpha.topRows(qa) = -m.topLeftCorner(qa, qa).ldlt().solve(m.topRightCorner(qa, ni));
    if (!alpha.allFinite()) continue;  // a singular order is left out of the diagram
    // Numerators beta_o = -R_o^-1 S_o alpha = -L_o^-T G_o alpha, (p + 1) x Ni, rows beta_or.
    std::vector<Eigen::MatrixXd> beta(no);
    for (int o = 0; o < no; ++o)
      beta[o] = -chol[o]
                     .topLeftCorner(p + 1, p + 1)
                     .transpose()
                     .triangularView<Eigen::Upper>()
                     .solve(g[o].topLeftCorner(p + 1, q) * alpha);

    // Poles: eigenvalues of the companion matrix of A^T(z) = sum_r z^r alpha_r^T.
    Eigen::MatrixXd comp = Eigen::MatrixXd::Zero(qa, qa);
    if (p > 1) comp.topRightCorner(qa - ni, qa - ni).setIdentity();
    for (int r = 0; r < p; ++r)
      comp.block(qa - ni, r * ni, ni, ni) = -alpha.block(r * ni, 0, ni, ni).transpose();
    Eigen::EigenSolver<Eigen::MatrixXd> es(comp, false);
    if (es.info() != Eigen::Success) continue;

    DiagramOrder order;
    order.order = p;
    for (int j = 0; j < qa; ++j) {
      const Complex z = es.eigenvalues()[j];
      // One pole of each conjugate pair (0 < arg z < pi); real z carry no oscillation.
      if (!(z.imag() > 1e-12 * std::abs(z))) continue;
      DiagramPole pole;
      pole.pole = std::log(z) / dt + Complex(0.0, w0);
      pole.frequency_hz = std::abs(pole.pole) / kTwoPi;
      pole.damping_ratio = -pole.pole.real() / std::abs(pole.pole);
      // Residue direction of H = B A^-1 at the pole: B(z) v u^T with v and u the right and
      // left null vectors of A(z) (u^T A(z) = 0: u is the participation factor).
      Eigen::VectorXcd zp(p + 1);
      zp[0] = 1.0;
      for (int r = 1; r <= p; ++r) zp[r] = zp[r - 1] * z;
      Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(ni, ni);
      for (int r = 0; r <= p; ++r) a += zp[r] * alpha.block(r * ni, 0, ni, ni);
      Eigen::VectorXcd v = Eigen::VectorXcd::Ones(1);
      pole.participation = Eigen::VectorXcd::Ones(1);
      if (ni > 1) {
        Eigen::JacobiSVD<Eigen::MatrixXcd> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
        v = svd.matrixV().col(ni - 1);
        pole.participation = svd.matrixU().col(ni - 1).conjugate();
      }
      pole.vector.resize(static_cast<Eigen::Index>(no) * ni);
      for (int o = 0; o < no; ++o) {
        const Complex psi = (zp.transpose() * beta[o].cast<Complex>() * v)(0, 0);
        for (int i = 0; i < ni; ++i) pole.vector[o * ni + i] = psi * pole.participation[i];
      }
      const double nv = pole.vector.norm();
      if (nv > 0.0) pole.vector /= nv;
      order.poles.push_back(std::move(pole));
    }
    std::sort(
        order.poles.begin(), order.poles.end(),
        [](const DiagramPole& a, const DiagramPole& b) { return a.frequency_hz < b.frequency_hz; });
    if (!diagram.orders.empty()) {
      const std::vector<DiagramPole>& prev = diagram.orders.back().poles;
      for (DiagramPole& pole : order.poles) {
        const int j = nearest(prev, pole.pole);
        if (j < 0) continue;
        const DiagramPole& b = prev[j];
        pole.stable_frequency = std::abs(pole.frequency_hz - b.frequency_hz) <=
                                opt.frequency_tolerance * b.frequency_hz;
        pole.stable_damping = std::abs(pole.damping_ratio - b.damping_ratio) <=
                              opt.damping_tolerance * std::abs(b.damping_ratio);
        pole.stable_vector = modal_assurance(pole.vector, b.vector) >= opt.mac_min;
      }
    }
    diagram.orders.push_back(std::move(order));
  }
  return diagram;
}

std::vector<SelectedPole> select_physical_poles(const StabilizationDiagram& diagram,
                                                const ModalIdOptions& opt) {
  check_options(opt);
  struct Member {
    int order;
    const DiagramPole* pole;
  };
  std::vector<std::vector<Member>> clusters;
  for (const DiagramOrder& order : diagram.orders) {
    for (const DiagramPole& pole : order.poles) {
      if (!pole.stable()) continue;
      if (!(pole.damping_ratio > 0.0) || pole.damping_ratio > opt.damping_max) continue;
      if (pole.frequency_hz < diagram.band_min_hz || pole.frequency_hz > diagram.band_max_hz)
        continue;
      // The cluster whose last member is nearest (relative frequency + 1 - MAC), within the
      // tolerances and without a member of this order yet.
      int best = -1;
      double best_d = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < clusters.size(); ++c) {
        const Member& last = clusters[c].back();
        if (last.order == order.order) continue;
        const double df =
            std::abs(pole.frequency_hz - last.pole->frequency_hz) / last.pole->frequency_hz;
        const double mac = modal_assurance(pole.vector, last.pole->vector);
        if (df > opt.frequency_tolerance || mac < opt.mac_min) continue;
        const double dist = df + (1.0 - mac);
        if (dist < best_d) {
          best_d = dist;
          best = static_cast<int>(c);
        }
      }
      if (best < 0) {
        clusters.push_back({{order.order, &pole}});
      } else {
        clusters[best].push_back({order.order, &pole});
      }
    }
  }

  const int needed = static_cast<int>(
      std::ceil(opt.min_stable_fraction * static_cast<double>(diagram.orders.size()) - 1e-9));
  std::vector<SelectedPole> selected;
  std::vector<const DiagramPole*> representative;
  for (const auto& cluster : clusters) {
    if (static_cast<int>(cluster.size()) < needed) continue;
    std::vector<double> f, z;
    for (const Member& m : cluster) {
      f.push_back(m.pole->frequency_hz);
      z.push_back(m.pole->damping_ratio);
    }
    const auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      const std::size_t n = v.size();
      return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    };
    const double fm = median(f), zm = median(z);
    const Member* rep = &cluster.front();
    double best = std::numeric_limits<double>::infinity();
    for (const Member& m : cluster) {
      const double dist =
          std::abs(m.pole->frequency_hz - fm) / fm + std::abs(m.pole->damping_ratio - zm) / zm;
      if (dist < best) {
        best = dist;
        rep = &m;
      }
    }
    SelectedPole s;
    s.pole = rep->pole->pole;
    s.frequency_hz = rep->pole->frequency_hz;
    s.damping_ratio = rep->pole->damping_ratio;
    s.stability_count = static_cast<int>(cluster.size());
    s.order = rep->order;
    s.participation = rep->pole->participation;
    // One physical pole split into two clusters: keep the one with the larger count.
    bool merged = false;
    for (std::size_t j = 0; j < selected.size(); ++j) {
      const double df =
          std::abs(s.frequency_hz - selected[j].frequency_hz) / selected[j].frequency_hz;
      if (df <= opt.frequency_tolerance &&
          modal_assurance(rep->pole->vector, representative[j]->vector) >= opt.mac_min) {
        if (s.stability_count > selected[j].stability_count) {
          selected[j] = s;
          representative[j] = rep->pole;
        }
        merged = true;
        break;
      }
    }
    if (!merged) {
      selected.push_back(s);
      representative.push_back(rep->pole);
    }
  }
  std::sort(selected.begin(), selected.end(), [](const SelectedPole& a, const SelectedPole& b) {
    return a.frequency_hz < b.frequency_hz;
  });
  return selected;
}

ModalModel fit_residues(const MeasuredFrf& frf, const std::vector<Complex>& poles,
                        const ModalIdOptions& opt) {
  const BandData d = prepare(frf, opt, 1);
  const int no = d.outputs, ni = d.inputs;
  const int lines = static_cast<int>(d.omega.size());
  for (std::size_t r = 0; r < poles.size(); ++r)
    if (!(poles[r].imag() > 0.0) || !std::isfinite(poles[r].real()))
      fail("pole " + std::to_string(r) + " (" + number(poles[r].real()) + " + " +
           number(poles[r].imag()) + " j rad/s) does not have Im > 0");
  const int nm = static_cast<int>(poles.size());
  const int cols = 2 * nm + (opt.lower_residual ? 1 : 0) + (opt.upper_residual ? 1 : 0) +
                   (opt.upper_residual_quadratic ? 1 : 0);
  if (cols == 0) fail("no pole and no residual term to fit");
  if (2 * lines < cols)
    fail(std::to_string(cols) + " unknowns per FRF and " + std::to_string(2 * lines) +
         " equations (2 per line)");

  // Basis per line, measured type: (jw)^q [1/(jw - l) + 1/(jw - conj l)] for Re R,
  // (jw)^q j [1/(jw - l) - 1/(jw - conj l)] for Im R, (jw)^q / (jw)^2, (jw)^q and
  // (jw)^q (jw)^2 for the residuals.
  Eigen::MatrixXcd g(lines, cols);
  for (int k = 0; k < lines; ++k) {
    const double w = d.omega[k];
    const Complex jw(0.0, w), t = type_factor(w, frf.type);
    for (int r = 0; r < nm; ++r) {
      const Complex a = 1.0 / (jw - poles[r]), b = 1.0 / (jw - std::conj(poles[r]));
      g(k, 2 * r) = t * (a + b);
      g(k, 2 * r + 1) = t * Complex(0.0, 1.0) * (a - b);
    }
    int c = 2 * nm;
    if (opt.lower_residual) g(k, c++) = t / (jw * jw);
    if (opt.upper_residual) g(k, c++) = t;
    if (opt.upper_residual_quadratic) g(k, c++) = t * jw * jw;
  }

  ModalModel model;
  model.poles = poles;
  model.residues.assign(nm, Eigen::MatrixXcd::Zero(no, ni));
  model.lower_residual = Eigen::MatrixXd::Zero(no, ni);
  model.upper_residual = Eigen::MatrixXd::Zero(no, ni);
  model.upper_residual_quadratic = Eigen::MatrixXd::Zero(no, ni);
  for (int o = 0; o < no; ++o) {
    // Real least squares: rows Re and Im of the weighted equations; columns scaled to unit norm.
    Eigen::MatrixXd a(2 * lines, cols);
    Eigen::MatrixXd b(2 * lines, ni);
    for (int k = 0; k < lines; ++k) {
      const double w = d.weight(o, k);
      for (int c = 0; c < cols; ++c) {
        a(k, c) = w * g(k, c).real();
        a(lines + k, c) = w * g(k, c).imag();
      }
      for (int i = 0; i < ni; ++i) {
        b(k, i) = w * d.h[k](o, i).real();
        b(lines + k, i) = w * d.h[k](o, i).imag();
      }
    }
    Eigen::VectorXd scale = a.colwise().norm().transpose();
    for (int c = 0; c < cols; ++c) scale[c] = scale[c] > 0.0 ? 1.0 / scale[c] : 1.0;
    const Eigen::MatrixXd x =
        scale.asDiagonal() * (a * scale.asDiagonal()).colPivHouseholderQr().solve(b);
    for (int i = 0; i < ni; ++i) {
      for (int r = 0; r < nm; ++r) model.residues[r](o, i) = Complex(x(2 * r, i), x(2 * r + 1, i));
      int c = 2 * nm;
      if (opt.lower_residual) model.lower_residual(o, i) = x(c++, i);
      if (opt.upper_residual) model.upper_residual(o, i) = x(c++, i);
      if (opt.upper_residual_quadratic) model.upper_residual_quadratic(o, i) = x(c++, i);
    }
  }
  return model;
}

ModalIdResult identify_modes(const MeasuredFrf& frf, const ModalIdOptions& opt) {
  ModalIdResult result;
  result.diagram = stabilization_diagram(frf, opt);
  const std::vector<SelectedPole> selected = select_physical_poles(result.diagram, opt);
  std::vector<Complex> poles;
  for (const SelectedPole& s : selected) poles.push_back(s.pole);
  // With no physical pole the model is the residual terms alone (zero without them).
  if (!poles.empty() || opt.lower_residual || opt.upper_residual || opt.upper_residual_quadratic) {
    result.model = fit_residues(frf, poles, opt);
  } else {
    result.model.lower_residual = Eigen::MatrixXd::Zero(frf.h[0].rows(), frf.h[0].cols());
    result.model.upper_residual = result.model.lower_residual;
    result.model.upper_residual_quadratic = result.model.lower_residual;
  }
  for (std::size_t r = 0; r < selected.size(); ++r) {
    IdentifiedMode m;
    m.pole = selected[r].pole;
    m.frequency_hz = selected[r].frequency_hz;
    m.damped_frequency_hz = m.pole.imag() / kTwoPi;
    m.damping_ratio = selected[r].damping_ratio;
    m.stability_count = selected[r].stability_count;
    const Eigen::MatrixXcd& res = result.model.residues[r];
    if (res.cols() == 1) {
      m.shape = res.col(0);
      m.participation = Eigen::VectorXcd::Ones(1);
    } else {
      Eigen::JacobiSVD<Eigen::MatrixXcd> svd(res, Eigen::ComputeThinU | Eigen::ComputeThinV);
      m.shape = svd.singularValues()[0] * svd.matrixU().col(0);
      m.participation = svd.matrixV().col(0).conjugate();
    }
    result.modes.push_back(std::move(m));
  }
  for (std::size_t k = 0; k < frf.frequency_hz.size(); ++k) {
    const double f = frf.frequency_hz[k];
    if (f < result.diagram.band_min_hz || f > result.diagram.band_max_hz) continue;
    result.frequency_hz.push_back(f);
    result.synthesized.push_back(result.model.evaluate(f, frf.type));
  }
  return result;
}

}  // namespace mowersim::analysis
