#include "master/coupling/linearization.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "master/io/atomic_file.hpp"

namespace mowersim::coupling {

namespace {
using Triplets = std::vector<Eigen::Triplet<double>>;

void add(Triplets& t, const SparseMatrix& m, int r0, int c0) {
  for (int c = 0; c < m.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(m, c); it; ++it) {
      t.emplace_back(r0 + it.row(), c0 + it.col(), it.value());
    }
  }
}

std::string matrix_market(const SparseMatrix& m) {
  std::ostringstream s;
  s << "%%MatrixMarket matrix coordinate real general\n";
  s << m.rows() << " " << m.cols() << " " << m.nonZeros() << "\n";
  char buf[64];
  for (int c = 0; c < m.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(m, c); it; ++it) {
      std::snprintf(buf, sizeof buf, "%.17g", it.value());
      s << it.row() + 1 << " " << c + 1 << " " << buf << "\n";
    }
  }
  return s.str();
}
}  // namespace

Descriptor linearize(Assembly& assembly, double t, const Eigen::VectorXd& x,
                     const Eigen::VectorXd& lambda) {
  const int n = assembly.num_states(), m = assembly.num_multipliers();
  const int np = assembly.num_probes();
  if (x.size() != n || lambda.size() != m) {
    throw std::runtime_error("linearize: " + std::to_string(x.size()) + " states and " +
                             std::to_string(lambda.size()) + " multipliers given, " +
                             std::to_string(n) + " and " + std::to_string(m) + " expected");
  }
  assembly.derivatives(t, x, lambda);
  const AssemblyBlocks b = assembly.blocks();
  Descriptor d;
  d.num_states = n;
  d.num_multipliers = m;
  Triplets ta, te, tb, tc;
  add(ta, b.a, 0, 0);
  add(ta, b.w, 0, n);
  add(ta, b.dp, n, 0);
  for (int i = 0; i < n; ++i) te.emplace_back(i, i, 1.0);
  const SparseMatrix pt = assembly.probe_rows().transpose();
  add(tb, SparseMatrix(b.bw * pt), 0, 0);
  add(tc, SparseMatrix(assembly.probe_rows() * b.cp), 0, 0);
  d.a.resize(n + m, n + m);
  d.a.setFromTriplets(ta.begin(), ta.end());
  d.e.resize(n + m, n + m);
  d.e.setFromTriplets(te.begin(), te.end());
  d.b.resize(n + m, np);
  d.b.setFromTriplets(tb.begin(), tb.end());
  d.c.resize(np, n + m);
  d.c.setFromTriplets(tc.begin(), tc.end());
  d.port_motion = SparseMatrix(b.cp);
  d.port_motion.conservativeResize(b.cp.rows(), n + m);
  d.port_force = SparseMatrix(b.bw);
  d.port_force.conservativeResize(n + m, b.bw.cols());
  // A port is connected when a joint row, a bushing or a probe reads its motion.
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(b.cp.rows());
  if (m > 0) weight += assembly.g().cwiseAbs().transpose() * Eigen::VectorXd::Ones(m);
  if (np > 0) weight += assembly.probe_rows().cwiseAbs().transpose() * Eigen::VectorXd::Ones(np);
  weight += assembly.bushing_stiffness().cwiseAbs() * Eigen::VectorXd::Ones(b.cp.rows());
  for (std::size_t s = 0; s < assembly.subsystems().size(); ++s) {
    const auto& sub = *assembly.subsystems()[s];
    for (std::size_t k = 0; k < sub.ports().size(); ++k) {
      const int g = assembly.port_offset(static_cast<int>(s)) + static_cast<int>(k);
      DescriptorPort p{sub.name(), sub.ports()[k].name, sub.ports()[k].position,
                       weight.segment(6 * g, 6).sum() > 0.0};
      d.ports.push_back(std::move(p));
    }
  }
  d.z_names = assembly.state_names();
  for (const auto& s : assembly.state_names()) d.row_names.push_back("der(" + s + ")");
  for (const auto& s : assembly.multiplier_names()) {
    d.z_names.push_back(s);
    d.row_names.push_back(s);
  }
  for (const auto& p : assembly.probe_names()) {
    d.input_names.push_back(p + ".force");
    d.output_names.push_back(p + ".displacement");
  }
  return d;
}

void balance(Eigen::MatrixXd& a, Eigen::VectorXd& scale) {
  // A diagonal similarity D^-1 A D in powers of 2 (Parlett and Reinsch, as LAPACK's gebal).
  scale = Eigen::VectorXd::Ones(a.rows());
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < a.rows(); ++i) {
      const double c = a.col(i).cwiseAbs().sum() - std::abs(a(i, i));
      const double r = a.row(i).cwiseAbs().sum() - std::abs(a(i, i));
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0;
      const double total = c + r;
      double cc = c, rr = r;
      while (cc < rr / 2) cc *= 2, rr /= 2, f *= 2;
      while (cc >= rr * 2) cc /= 2, rr *= 2, f /= 2;
      if ((cc + rr) < 0.95 * total) {
        changed = true;
        scale[i] *= f;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
  }
}

std::vector<Mode> compute_modes(const Descriptor& d, ModalOptions options) {
  const int n = d.num_states, m = d.num_multipliers;
  const Eigen::MatrixXd az = Eigen::MatrixXd(d.a);
  const Eigen::MatrixXd ax = az.topLeftCorner(n, n);
  Eigen::MatrixXd dp = az.bottomLeftCorner(m, n), w = az.topRightCorner(n, m);
  // Mechanical structure (positions integrate velocities, forces act on accelerations):
  // d/dt (Dp x) = Dp A_x x = Dv x and Dp W = 0, so the velocity constraint is Dv = Dp A_x.
  const Eigen::MatrixXd dv = dp * ax;
  const double a_norm = az.norm();
  if (m > 0 && (dp * w).cwiseAbs().maxCoeff() > 1e-9 * a_norm) {
    throw std::runtime_error("modes: the multipliers act on the position constraints directly "
                             "(Dp W != 0); the descriptor is not a mechanical system");
  }
  Eigen::MatrixXd basis;  // orthonormal null space of [Dp; Dv]
  Eigen::MatrixXd proj = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd lambda_of;  // lambda = lambda_of * x on the constraint manifold
  if (m > 0) {
    Eigen::MatrixXd dd(2 * m, n);
    dd << dp, dv;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(dd, Eigen::ComputeFullV);
    const auto& sv = svd.singularValues();
    int rank = 0;
    for (int i = 0; i < sv.size(); ++i) {
      if (sv[i] > 1e-10 * sv[0]) ++rank;
    }
    basis = svd.matrixV().rightCols(n - rank);
    const Eigen::MatrixXd dvw = dv * w;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(dvw);
    if (!lu.isInvertible()) {
      throw std::runtime_error("modes: the constraint forces are singular (Dv W)");
    }
    // x' = A_x x + W lambda with Dv x' = 0: lambda = -(Dv W)^-1 Dv A_x x.
    lambda_of = -lu.solve(dv * ax);
    proj = ax + w * lambda_of;
  } else {
    basis = Eigen::MatrixXd::Identity(n, n);
    proj = ax;
    lambda_of = Eigen::MatrixXd::Zero(0, n);
  }
  Eigen::MatrixXd ar = basis.transpose() * proj * basis;
  // Balance first: the rows of light beam nodes carry K / m ~ 1e12 next to unit rows, and
  // unbalanced the eigenvalues of the low modes lost about 6 digits (3e-6 relative against the
  // sparse solver, whose residuals were 1e-12).
  Eigen::VectorXd dscale;
  balance(ar, dscale);
  Eigen::EigenSolver<Eigen::MatrixXd> es(ar);
  if (es.info() != Eigen::Success) throw std::runtime_error("modes: eigen solver failed");
  const Eigen::VectorXcd ev = es.eigenvalues();
  const Eigen::MatrixXcd vec = dscale.cast<std::complex<double>>().asDiagonal() * es.eigenvectors();
  const double radius = ev.size() ? ev.cwiseAbs().maxCoeff() : 0.0;
  const double zero = std::max(1e-6, options.zero_tolerance * radius);
  std::vector<Mode> out;
  for (int i = 0; i < ev.size(); ++i) {
    const std::complex<double> s = ev[i];
    if (s.imag() < 0.0 && std::abs(s) > zero) continue;  // the conjugate is kept
    Mode mode;
    mode.eigenvalue = s;
    mode.rigid = std::abs(s) <= zero;
    const double mag = std::abs(s);
    mode.natural_frequency_hz = mode.rigid ? 0.0 : mag / (2 * std::numbers::pi);
    mode.damped_frequency_hz = mode.rigid ? 0.0 : std::abs(s.imag()) / (2 * std::numbers::pi);
    mode.damping_ratio = mode.rigid || mag == 0.0 ? 0.0 : -s.real() / mag;
    const Eigen::VectorXcd xz = basis.cast<std::complex<double>>() * vec.col(i);
    Eigen::VectorXcd z(n + m);
    z.head(n) = xz;
    if (m > 0) z.tail(m) = lambda_of.cast<std::complex<double>>() * xz;
    const Eigen::VectorXcd r = az.cast<std::complex<double>>() * z -
                               s * (Eigen::MatrixXd(d.e).cast<std::complex<double>>() * z);
    mode.residual = r.norm() / (a_norm * z.norm());
    mode.shape = z / z.norm();
    out.push_back(std::move(mode));
  }
  std::sort(out.begin(), out.end(), [](const Mode& a, const Mode& b) {
    return std::abs(a.eigenvalue) < std::abs(b.eigenvalue);
  });
  return out;
}

void write_descriptor(const Descriptor& d, const std::filesystem::path& dir) {
  io::write_file_atomically(dir / "E.mtx", matrix_market(d.e));
  io::write_file_atomically(dir / "A.mtx", matrix_market(d.a));
  io::write_file_atomically(dir / "B.mtx", matrix_market(d.b));
  io::write_file_atomically(dir / "C.mtx", matrix_market(d.c));
  nlohmann::json j;
  j["description"] = "E z' = A z + B u, y = C z; z = [states; multipliers], 1-based in .mtx";
  j["num_states"] = d.num_states;
  j["num_multipliers"] = d.num_multipliers;
  j["columns"] = d.z_names;
  j["rows"] = d.row_names;
  j["inputs"] = d.input_names;
  j["outputs"] = d.output_names;
  io::write_file_atomically(dir / "index.json", j.dump(2) + "\n");
}

void write_modes(const std::vector<Mode>& modes, const std::filesystem::path& file) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& m : modes) {
    j.push_back({{"eigenvalue_re", m.eigenvalue.real()},
                 {"eigenvalue_im", m.eigenvalue.imag()},
                 {"natural_frequency_hz", m.natural_frequency_hz},
                 {"damped_frequency_hz", m.damped_frequency_hz},
                 {"damping_ratio", m.damping_ratio},
                 {"rigid", m.rigid},
                 {"residual", m.residual}});
  }
  io::write_file_atomically(file, j.dump(2) + "\n");
}

}  // namespace mowersim::coupling
