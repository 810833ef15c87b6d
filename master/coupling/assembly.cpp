#include "master/coupling/assembly.hpp"

#include <Eigen/Dense>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mowersim::coupling {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return s;
}

// Fixed-joint rows over [y_a; y_b] (6 x 12), COUPLING.md "Joints":
//   u_b - u_a - theta_a x r_ab = u_b - u_a + [r_ab]x theta_a = 0,   theta_b - theta_a = 0.
Eigen::Matrix<double, 6, 12> fixed_rows(const Eigen::Vector3d& r_ab) {
  Eigen::Matrix<double, 6, 12> g = Eigen::Matrix<double, 6, 12>::Zero();
  g.block<3, 3>(0, 0) = -Eigen::Matrix3d::Identity();
  g.block<3, 3>(0, 3) = skew(r_ab);
  g.block<3, 3>(0, 6) = Eigen::Matrix3d::Identity();
  g.block<3, 3>(3, 3) = -Eigen::Matrix3d::Identity();
  g.block<3, 3>(3, 9) = Eigen::Matrix3d::Identity();
  return g;
}

// Two unit vectors orthogonal to the unit vector e and to each other.
std::pair<Eigen::Vector3d, Eigen::Vector3d> orthogonal_pair(const Eigen::Vector3d& e) {
  const Eigen::Vector3d trial =
      std::abs(e.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = e.cross(trial).normalized();
  return {e1, e.cross(e1)};
}

SparseMatrix block_diagonal(const std::vector<SparseMatrix>& blocks, int rows, int cols) {
  Triplets t;
  int r0 = 0, c0 = 0;
  for (const auto& b : blocks) {
    for (int c = 0; c < b.outerSize(); ++c) {
      for (SparseMatrix::InnerIterator it(b, c); it; ++it) {
        t.emplace_back(r0 + it.row(), c0 + it.col(), it.value());
      }
    }
    r0 += static_cast<int>(b.rows());
    c0 += static_cast<int>(b.cols());
  }
  SparseMatrix m(rows, cols);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

// Appends the entries of v, at (r_to + r, c_to + c): one subsystem's block placed in the
// assembly's matrix (v holds its declared pattern, LocalJacobian).
void add_entries(Triplets& t, const SparseMatrix& v, int r_to, int c_to) {
  for (int c = 0; c < v.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(v, c); it; ++it) {
      t.emplace_back(r_to + static_cast<int>(it.row()), c_to + c, it.value());
    }
  }
}

// The output rows of dy/dx (12 per port: motion(6) then velocity(6)) split into the stacked
// port motions' and velocities' rows (6 per port each), in one pass.
void add_output_entries(Triplets& motion, Triplets& velocity, const SparseMatrix& dydx, int y_to, int c_to) {
  for (int c = 0; c < dydx.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(dydx, c); it; ++it) {
      const int r = static_cast<int>(it.row()), port = r / 12, within = r % 12;
      (within < 6 ? motion : velocity).emplace_back(y_to + 6 * port + within % 6, c_to + c, it.value());
    }
  }
}

SparseMatrix from_triplets(const Triplets& t, int rows, int cols) {
  SparseMatrix m(rows, cols);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

SparseMatrix abs_of(const SparseMatrix& m) { return m.cwiseAbs(); }

}  // namespace

Assembly::Assembly(std::vector<std::unique_ptr<Subsystem>> subsystems,
                   const std::vector<system::JointSpec>& joints,
                   const std::vector<system::ProbeSpec>& probes)
    : subsystems_(std::move(subsystems)) {
  for (std::size_t s = 0; s < subsystems_.size(); ++s) {
    const Subsystem& sub = *subsystems_[s];
    for (std::size_t q = 0; q < s; ++q) {
      if (subsystems_[q]->name() == sub.name()) {
        throw std::runtime_error("two subsystems are called '" + sub.name() + "'");
      }
    }
    state_offset_.push_back(n_);
    port_offset_.push_back(num_ports_);
    n_ += sub.num_states();
    num_ports_ += static_cast<int>(sub.ports().size());
    for (const auto& nm : sub.state_names()) state_names_.push_back(sub.name() + "." + nm);
    // Port motions must not depend on port wrenches (no algebraic loop through the joints).
    if (sub.pattern().dydw.any()) {
      throw std::runtime_error("subsystem '" + sub.name() +
                               "': port outputs depend directly on port inputs (direct "
                               "feedthrough is not supported by the coupling)");
    }
  }
  const int ny = 6 * num_ports_;
  struct End {
    int port = -1;  // global port index, -1 for the ground
    Eigen::Vector3d position;
  };
  auto resolve = [&](const system::PortRef& ref, const std::string& what) {
    End e;
    if (ref.is_ground()) return e;
    for (std::size_t s = 0; s < subsystems_.size(); ++s) {
      if (subsystems_[s]->name() != ref.component) continue;
      int k = -1;
      try {
        k = subsystems_[s]->port_index(ref.port);
      } catch (const std::exception& ex) {
        throw std::runtime_error(what + ": " + ex.what());
      }
      e.port = port_offset_[s] + k;
      e.position = subsystems_[s]->ports()[k].position;
      return e;
    }
    throw std::runtime_error(what + ": no component '" + ref.component + "'");
  };
  // Scatters rows over [y_a; y_b] into global triplets; ground columns vanish.
  auto scatter = [&](const Eigen::MatrixXd& local, const End& a, const End& b, int row0,
                     Triplets& t) {
    for (int r = 0; r < local.rows(); ++r) {
      for (int c = 0; c < 12; ++c) {
        const End& e = c < 6 ? a : b;
        if (e.port < 0 || local(r, c) == 0.0) continue;
        t.emplace_back(row0 + r, 6 * e.port + c % 6, local(r, c));
      }
    }
  };
  Triplets gt, kt, ct;
  std::vector<std::string> all_names;
  int rows = 0;
  static const char* kDof[] = {"x", "y", "z", "rx", "ry", "rz"};
  for (const auto& j : joints) {
    const std::string what = "joint '" + j.name + "'";
    End a = resolve(j.a, what), b = resolve(j.b, what);
    if (a.port < 0 && b.port < 0) throw std::runtime_error(what + " joins the ground to itself");
    if (a.port < 0) std::swap(a, b);  // the ground is always side b
    if (b.port < 0) b.position = a.position;
    const Eigen::Vector3d r_ab = b.position - a.position;
    const Eigen::Matrix<double, 6, 12> fixed = fixed_rows(r_ab);
    Eigen::MatrixXd local;
    std::vector<std::string> names;
    switch (j.type) {
      case system::JointType::fixed:
        local = fixed;
        for (const char* d : kDof) names.push_back(j.name + "." + d);
        break;
      case system::JointType::spherical:
        local = fixed.topRows<3>();
        for (int i = 0; i < 3; ++i) names.push_back(j.name + "." + kDof[i]);
        break;
      case system::JointType::revolute: {
        if (!(j.axis.norm() > 0.0) || !j.axis.allFinite()) {
          throw std::runtime_error(what + ": revolute axis must be a non-zero vector");
        }
        const auto [e1, e2] = orthogonal_pair(j.axis.normalized());
        local.resize(5, 12);
        local.topRows<3>() = fixed.topRows<3>();
        local.row(3) = e1.transpose() * fixed.block<3, 12>(3, 0);
        local.row(4) = e2.transpose() * fixed.block<3, 12>(3, 0);
        for (int i = 0; i < 3; ++i) names.push_back(j.name + "." + kDof[i]);
        names.push_back(j.name + ".r_e1");
        names.push_back(j.name + ".r_e2");
        break;
      }
      case system::JointType::rod: {
        // Massless rigid rod: e . (u_b - u_a) = 0 along e = (p_b - p_a) / |p_b - p_a|; a rod
        // to the ground uses the joint's axis.
        Eigen::Vector3d e = r_ab;
        if (b.port < 0) e = j.axis;
        if (!(e.norm() > 1e-12) || !e.allFinite()) {
          throw std::runtime_error(what + ": rod of zero length (or zero axis to the ground)");
        }
        e.normalize();
        local = Eigen::MatrixXd::Zero(1, 12);
        local.block<1, 3>(0, 0) = -e.transpose();
        local.block<1, 3>(0, 6) = e.transpose();
        names.push_back(j.name + ".axial");
        break;
      }
      case system::JointType::bushing: {
        // Potential 1/2 g^T K g with g = G_fixed y: w = -G^T (K g + C g').
        const Eigen::MatrixXd gk = fixed.transpose() * j.stiffness * fixed;
        const Eigen::MatrixXd gc = fixed.transpose() * j.damping * fixed;
        for (int r = 0; r < 12; ++r) {
          const End& er = r < 6 ? a : b;
          if (er.port < 0) continue;
          for (int c = 0; c < 12; ++c) {
            const End& ec = c < 6 ? a : b;
            if (ec.port < 0) continue;
            if (gk(r, c) != 0.0) kt.emplace_back(6 * er.port + r % 6, 6 * ec.port + c % 6, gk(r, c));
            if (gc(r, c) != 0.0) ct.emplace_back(6 * er.port + r % 6, 6 * ec.port + c % 6, gc(r, c));
          }
        }
        continue;
      }
    }
    scatter(local, a, b, rows, gt);
    rows += static_cast<int>(local.rows());
    all_names.insert(all_names.end(), names.begin(), names.end());
  }
  SparseMatrix g_all(rows, ny);
  g_all.setFromTriplets(gt.begin(), gt.end());
  kb_.resize(ny, ny);
  kb_.setFromTriplets(kt.begin(), kt.end());
  cb_.resize(ny, ny);
  cb_.setFromTriplets(ct.begin(), ct.end());

  // Probes: d . u at the port, one row each.
  Triplets pt;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const auto& p = probes[i];
    const End e = resolve(p.at, "probe '" + p.name + "'");
    if (e.port < 0) throw std::runtime_error("probe '" + p.name + "' is on the ground");
    if (!(p.direction.norm() > 0.0)) {
      throw std::runtime_error("probe '" + p.name + "': direction must be non-zero");
    }
    const Eigen::Vector3d d = p.direction.normalized();
    for (int k = 0; k < 3; ++k) {
      if (d[k] != 0.0) pt.emplace_back(static_cast<int>(i), 6 * e.port + k, p.gain * d[k]);
    }
    probe_names_.push_back(p.name);
  }
  probes_.resize(static_cast<int>(probes.size()), ny);
  probes_.setFromTriplets(pt.begin(), pt.end());

  // Structural pattern of the local blocks.
  std::vector<SparseMatrix> pa, pbw, pcp, pcv;
  for (const auto& s : subsystems_) {
    const LocalPattern& lp = s->pattern();
    const int np = static_cast<int>(s->ports().size());
    pa.push_back(on_pattern(lp.dfdx));
    pbw.push_back(on_pattern(lp.dfdw));
    BoolMatrix mp(6 * np, s->num_states()), vp(6 * np, s->num_states());
    for (int k = 0; k < np; ++k) {
      mp.middleRows(6 * k, 6) = lp.dydx.middleRows(12 * k, 6);
      vp.middleRows(6 * k, 6) = lp.dydx.middleRows(12 * k + 6, 6);
    }
    pcp.push_back(on_pattern(mp));
    pcv.push_back(on_pattern(vp));
  }
  pattern_.bw = block_diagonal(pbw, n_, ny);
  pattern_.cp = block_diagonal(pcp, ny, n_);
  pattern_.cv = block_diagonal(pcv, ny, n_);
  pattern_.a = block_diagonal(pa, n_, n_);
  if (kb_.nonZeros() + cb_.nonZeros() > 0) {
    pattern_.a = SparseMatrix(pattern_.a +
                              pattern_.bw * (abs_of(kb_) * pattern_.cp + abs_of(cb_) * pattern_.cv));
  }

  // Independent rows: Gram-Schmidt in joint order on the rows of D = G dY/dx at the start point.
  // A row whose remainder is below 1e-9 of its own norm is implied by earlier ones.
  set_point(0.0, start_states());
  apply(Eigen::VectorXd::Zero(ny));
  g_ = g_all;
  const AssemblyBlocks start = blocks();
  // Only the states some joint row depends on (the port nodes' states of the structures) take
  // part: the other columns of D are zero and change no norm.
  const SparseMatrix d_sparse = g_all * start.cp;
  std::vector<int> used_column;
  for (int c = 0; c < d_sparse.outerSize(); ++c) {
    if (d_sparse.col(c).nonZeros() > 0) used_column.push_back(c);
  }
  Eigen::MatrixXd d_all = Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(used_column.size()));
  for (std::size_t k = 0; k < used_column.size(); ++k) {
    for (SparseMatrix::InnerIterator it(d_sparse, used_column[k]); it; ++it) {
      d_all(it.row(), static_cast<Eigen::Index>(k)) = it.value();
    }
  }
  Eigen::MatrixXd basis(d_all.cols(), std::min<Eigen::Index>(rows, d_all.cols()));
  Eigen::Index kept_rows = 0;
  std::vector<int> keep;
  for (int r = 0; r < rows; ++r) {
    Eigen::VectorXd v = d_all.row(r).transpose();
    const double norm0 = v.norm();
    for (int pass = 0; pass < 2; ++pass) {
      if (kept_rows > 0) v -= basis.leftCols(kept_rows) * (basis.leftCols(kept_rows).transpose() * v);
    }
    if (norm0 > 0.0 && v.norm() > 1e-9 * norm0) {
      basis.col(kept_rows++) = v / v.norm();
      keep.push_back(r);
      row_names_.push_back(all_names[r]);
    } else {
      dropped_names_.push_back(all_names[r]);
    }
  }
  Triplets kept;
  for (int c = 0; c < g_all.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(g_all, c); it; ++it) {
      const auto pos = std::find(keep.begin(), keep.end(), static_cast<int>(it.row()));
      if (pos != keep.end()) kept.emplace_back(static_cast<int>(pos - keep.begin()), c, it.value());
    }
  }
  g_.resize(static_cast<int>(keep.size()), ny);
  g_.setFromTriplets(kept.begin(), kept.end());
  const SparseMatrix g_abs = abs_of(g_);
  pattern_.w = pattern_.bw * SparseMatrix(g_abs.transpose());
  pattern_.dp = g_abs * pattern_.cp;
  pattern_.dv = g_abs * pattern_.cv;
  // D of the kept rows at the same point: no second evaluation of the subsystems' Jacobians.
  projector_d_.resize(2 * num_multipliers(), n_);
  projector_d_ << Eigen::MatrixXd(g_ * start.cp), Eigen::MatrixXd(g_ * start.cv);
}

Subsystem& Assembly::subsystem(const std::string& name) const {
  for (const auto& s : subsystems_) {
    if (s->name() == name) return *s;
  }
  throw std::runtime_error("the assembly has no component '" + name + "'");
}

Eigen::VectorXd Assembly::start_states() const {
  Eigen::VectorXd x(n_);
  for (std::size_t s = 0; s < subsystems_.size(); ++s) {
    x.segment(state_offset_[s], subsystems_[s]->num_states()) = subsystems_[s]->start_states();
  }
  return x;
}

void Assembly::set_point(double t, const Eigen::VectorXd& x) {
  if (x.size() != n_) {
    throw std::runtime_error("assembly: " + std::to_string(x.size()) + " states given, " +
                             std::to_string(n_) + " expected");
  }
  for (std::size_t s = 0; s < subsystems_.size(); ++s) {
    subsystems_[s]->set_time(t);
    subsystems_[s]->set_states(x.segment(state_offset_[s], subsystems_[s]->num_states()));
  }
}

void Assembly::apply(const Eigen::VectorXd& w) {
  for (std::size_t s = 0; s < subsystems_.size(); ++s) {
    const int np = static_cast<int>(subsystems_[s]->ports().size());
    for (int k = 0; k < np; ++k) {
      subsystems_[s]->set_port_wrench(k, w.segment<6>(6 * (port_offset_[s] + k)));
    }
  }
}

Eigen::VectorXd Assembly::port_motions() {
  Eigen::VectorXd y(6 * num_ports_);
  for (std::size_t s = 0; s < subsystems_.size(); ++s) {
    const int np = static_cast<int>(subsystems_[s]->ports().size());
    for (int k = 0; k < np; ++k) y.segment<6>(6 * (port_offset_[s] + k)) = subsystems_[s]->port_motion(k);
  }
  return y;
}

Eigen::VectorXd Assembly::port_velocities() {
  Eigen::VectorXd y(6 * num_ports_);
  for (std::size_t s = 0; s < subsystems_.size(); ++s) {
    const int np = static_cast<int>(subsystems_[s]->ports().size());
    for (int k = 0; k < np; ++k) y.segment<6>(6 * (port_offset_[s] + k)) = subsystems_[s]->port_velocity(k);
  }
  return y;
}

Eigen::VectorXd Assembly::wrenches(const Eigen::VectorXd& lambda, const Eigen::VectorXd& y,
                                   const Eigen::VectorXd& yv) const {
  Eigen::VectorXd w = g_.transpose() * lambda;
  if (kb_.nonZeros() > 0) w -= kb_ * y;
  if (cb_.nonZeros() > 0) w -= cb_ * yv;
  return w;
}

void Assembly::set_inputs(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                          const Eigen::VectorXd& external) {
  set_point(t, x);
  const int ny = 6 * num_ports_;
  Eigen::VectorXd w = g_.transpose() * lambda;
  if (kb_.nonZeros() + cb_.nonZeros() > 0) w = wrenches(lambda, port_motions(), port_velocities());
  if (external.size() == ny) w += external;
  apply(w);
}

Eigen::VectorXd Assembly::derivatives(double t, const Eigen::VectorXd& x,
                                      const Eigen::VectorXd& lambda,
                                      const Eigen::VectorXd& external) {
  set_inputs(t, x, lambda, external);
  Eigen::VectorXd dx(n_);
  for (std::size_t s = 0; s < subsystems_.size(); ++s) {
    dx.segment(state_offset_[s], subsystems_[s]->num_states()) = subsystems_[s]->derivatives();
  }
  return dx;
}

AssemblyBlocks Assembly::blocks() {
  // Each subsystem's blocks straight into the block-diagonal assembly matrices (subsystem order:
  // states and ports stacked), entries where its declared pattern is set.
  const int ny = 6 * num_ports_;
  Triplets ta, tbw, tcp, tcv;
  int x0 = 0, y0 = 0;
  for (const auto& s : subsystems_) {
    const LocalJacobian j = s->jacobian();
    const int nx = s->num_states(), np = static_cast<int>(s->ports().size());
    add_entries(ta, j.dfdx, x0, x0);
    add_entries(tbw, j.dfdw, x0, y0);
    add_output_entries(tcp, tcv, j.dydx, y0, x0);
    x0 += nx;
    y0 += 6 * np;
  }
  AssemblyBlocks b;
  b.bw = from_triplets(tbw, n_, ny);
  b.cp = from_triplets(tcp, ny, n_);
  b.cv = from_triplets(tcv, ny, n_);
  b.a = from_triplets(ta, n_, n_);
  if (kb_.nonZeros() + cb_.nonZeros() > 0) b.a = SparseMatrix(b.a - b.bw * (kb_ * b.cp + cb_ * b.cv));
  b.w = b.bw * SparseMatrix(g_.transpose());
  b.dp = g_ * b.cp;
  b.dv = g_ * b.cv;
  return b;
}

Eigen::VectorXd Assembly::project(const Eigen::VectorXd& x) const {
  if (projector_d_.rows() == 0) return x;
  const Eigen::VectorXd r = projector_d_ * x;
  const Eigen::MatrixXd ddt = projector_d_ * projector_d_.transpose();
  return x - projector_d_.transpose() * ddt.completeOrthogonalDecomposition().solve(r);
}

Eigen::VectorXd Assembly::consistent_multipliers(double t, const Eigen::VectorXd& x) {
  const int m = num_multipliers();
  if (m == 0) return Eigen::VectorXd();
  const Eigen::VectorXd f0 = derivatives(t, x, Eigen::VectorXd::Zero(m));
  const AssemblyBlocks b = blocks();
  const Eigen::MatrixXd dvw = Eigen::MatrixXd(b.dv * b.w);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(dvw);
  if (!lu.isInvertible()) {
    throw std::runtime_error("assembly: the constraint forces cannot hold the joints (dv W is "
                             "singular): a joint acts on directions without inertia");
  }
  return lu.solve(-(b.dv * f0));
}

double Assembly::constraint_violation(double t, const Eigen::VectorXd& x) {
  if (num_multipliers() == 0) return 0.0;
  return constraint_violation(port_motions_at(t, x));
}

double Assembly::constraint_violation(const Eigen::VectorXd& y) const {
  return num_multipliers() == 0 ? 0.0 : (g_ * y).cwiseAbs().maxCoeff();
}

Eigen::VectorXd Assembly::port_motions_at(double t, const Eigen::VectorXd& x) {
  set_point(t, x);
  return port_motions();
}

}  // namespace mowersim::coupling
