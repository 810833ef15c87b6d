#include "components/plate/shell.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mowersim::plate {

namespace {

// Natural coordinates of the nodes, counter-clockwise: (-1,-1), (1,-1), (1,1), (-1,1).
constexpr std::array<double, 4> kNodeR = {-1.0, 1.0, 1.0, -1.0};
constexpr std::array<double, 4> kNodeS = {-1.0, -1.0, 1.0, 1.0};
// 2 x 2 Gauss-Legendre rule, points +-1/sqrt(3), weights 1.
const double kGauss = 1.0 / std::sqrt(3.0);

// DOF offsets inside a node.
constexpr int kUx = 0, kUy = 1, kUz = 2, kRx = 3, kRy = 4, kRz = 5;

struct ShapeFunctions {
  Eigen::Vector4d n;     // N_a
  Eigen::Vector4d dn_r;  // dN_a/dr
  Eigen::Vector4d dn_s;  // dN_a/ds
};

// Bilinear shape functions N_a = (1 + r r_a)(1 + s s_a) / 4.
ShapeFunctions shape(double r, double s) {
  ShapeFunctions f;
  for (int a = 0; a < 4; ++a) {
    f.n(a) = 0.25 * (1.0 + r * kNodeR[a]) * (1.0 + s * kNodeS[a]);
    f.dn_r(a) = 0.25 * kNodeR[a] * (1.0 + s * kNodeS[a]);
    f.dn_s(a) = 0.25 * kNodeS[a] * (1.0 + r * kNodeR[a]);
  }
  return f;
}

// Geometry at one point: Jacobian J = [x_r y_r; x_s y_s], its determinant and the Cartesian
// derivatives of the shape functions.
struct PointGeometry {
  ShapeFunctions f;
  Eigen::Matrix2d jac;
  double det = 0.0;
  Eigen::Vector4d dn_x;
  Eigen::Vector4d dn_y;
};

PointGeometry geometry(const std::array<Eigen::Vector2d, 4>& x, double r, double s) {
  PointGeometry g;
  g.f = shape(r, s);
  g.jac.setZero();
  for (int a = 0; a < 4; ++a) {
    g.jac(0, 0) += g.f.dn_r(a) * x[a].x();
    g.jac(0, 1) += g.f.dn_r(a) * x[a].y();
    g.jac(1, 0) += g.f.dn_s(a) * x[a].x();
    g.jac(1, 1) += g.f.dn_s(a) * x[a].y();
  }
  g.det = g.jac.determinant();
  if (!(g.det > 0.0)) {
    throw std::invalid_argument(
        "Mitc4Element: non-positive Jacobian determinant (degenerate, non-convex or clockwise "
        "quadrilateral)");
  }
  const Eigen::Matrix2d inv = g.jac.inverse();
  for (int a = 0; a < 4; ++a) {
    // [N_x; N_y] = J^-1 [N_r; N_s]
    g.dn_x(a) = inv(0, 0) * g.f.dn_r(a) + inv(0, 1) * g.f.dn_s(a);
    g.dn_y(a) = inv(1, 0) * g.f.dn_r(a) + inv(1, 1) * g.f.dn_s(a);
  }
  return g;
}

// Integrates B^T D B det(J) over the element with the 2 x 2 Gauss rule; `make_b` returns the
// strain-displacement matrix at (r, s) together with the point geometry.
template <int Rows, typename MakeB, typename DMat>
ElementMatrix integrate(const std::array<Eigen::Vector2d, 4>& x, const DMat& d, MakeB make_b) {
  ElementMatrix k = ElementMatrix::Zero();
  for (double r : {-kGauss, kGauss}) {
    for (double s : {-kGauss, kGauss}) {
      const PointGeometry g = geometry(x, r, s);
      const Eigen::Matrix<double, Rows, 24> b = make_b(g, r, s);
      k.noalias() += b.transpose() * d * b * g.det;
    }
  }
  return k;
}

// Row of the covariant transverse shear strain e_r = dw/dr + x_r ry - y_r rx (dir = 0) or
// e_s = dw/ds + x_s ry - y_s rx (dir = 1) evaluated at the point (r, s) from the displacement
// interpolation; used at the MITC4 tying points.
Eigen::Matrix<double, 1, 24> covariant_shear_row(const std::array<Eigen::Vector2d, 4>& x, double r,
                                                 double s, int dir) {
  const ShapeFunctions f = shape(r, s);
  const Eigen::Vector4d& dn = dir == 0 ? f.dn_r : f.dn_s;
  double x_d = 0.0, y_d = 0.0;
  for (int a = 0; a < 4; ++a) {
    x_d += dn(a) * x[a].x();
    y_d += dn(a) * x[a].y();
  }
  Eigen::Matrix<double, 1, 24> row = Eigen::Matrix<double, 1, 24>::Zero();
  for (int a = 0; a < 4; ++a) {
    row(6 * a + kUz) = dn(a);
    row(6 * a + kRy) = f.n(a) * x_d;
    row(6 * a + kRx) = -f.n(a) * y_d;
  }
  return row;
}

}  // namespace

ShellSection::ShellSection(const Material& material, double thickness, double drilling_ratio)
    : material_(material), thickness_(thickness), drilling_ratio_(drilling_ratio) {
  if (!(material.youngs_modulus > 0.0)) {
    throw std::invalid_argument("ShellSection: Young's modulus must be > 0 Pa");
  }
  if (!(material.poisson_ratio > -1.0 && material.poisson_ratio < 0.5)) {
    throw std::invalid_argument("ShellSection: Poisson's ratio must be in (-1, 0.5)");
  }
  if (!(material.density > 0.0)) {
    throw std::invalid_argument("ShellSection: density must be > 0 kg/m^3");
  }
  if (!(thickness > 0.0)) throw std::invalid_argument("ShellSection: thickness must be > 0 m");
  if (!(drilling_ratio >= 0.0)) {
    throw std::invalid_argument("ShellSection: drilling ratio must be >= 0");
  }
}

double ShellSection::flexural_rigidity() const {
  const double nu = material_.poisson_ratio;
  return material_.youngs_modulus * std::pow(thickness_, 3) / (12.0 * (1.0 - nu * nu));
}

double ShellSection::shear_modulus() const {
  return material_.youngs_modulus / (2.0 * (1.0 + material_.poisson_ratio));
}

namespace {
Eigen::Matrix3d isotropic_plane_stress(double factor, double nu) {
  Eigen::Matrix3d d;
  d << 1.0, nu, 0.0, nu, 1.0, 0.0, 0.0, 0.0, 0.5 * (1.0 - nu);
  return factor * d;
}
}  // namespace

Eigen::Matrix3d ShellSection::membrane_matrix() const {
  const double nu = material_.poisson_ratio;
  return isotropic_plane_stress(material_.youngs_modulus * thickness_ / (1.0 - nu * nu), nu);
}

Eigen::Matrix3d ShellSection::bending_matrix() const {
  return isotropic_plane_stress(flexural_rigidity(), material_.poisson_ratio);
}

double ShellSection::shear_stiffness() const { return 5.0 / 6.0 * shear_modulus() * thickness_; }

Mitc4Element::Mitc4Element(const std::array<Eigen::Vector2d, 4>& nodes, const ShellSection& section)
    : nodes_(nodes), section_(section) {
  // Check the Jacobian at the corners and the centre: positive everywhere for a convex,
  // counter-clockwise quadrilateral.
  for (int a = 0; a < 4; ++a) geometry(nodes_, kNodeR[a], kNodeS[a]);
  geometry(nodes_, 0.0, 0.0);
}

ElementMatrix Mitc4Element::membrane_stiffness() const {
  // Bilinear (Q4) plane stress, full 2 x 2 integration:
  // eps_xx = u_x, eps_yy = v_y, gamma_xy = u_y + v_x.
  return integrate<3>(nodes_, section_.membrane_matrix(),
                      [](const PointGeometry& g, double, double) {
                        Eigen::Matrix<double, 3, 24> b = Eigen::Matrix<double, 3, 24>::Zero();
                        for (int a = 0; a < 4; ++a) {
                          b(0, 6 * a + kUx) = g.dn_x(a);
                          b(1, 6 * a + kUy) = g.dn_y(a);
                          b(2, 6 * a + kUx) = g.dn_y(a);
                          b(2, 6 * a + kUy) = g.dn_x(a);
                        }
                        return b;
                      });
}

ElementMatrix Mitc4Element::bending_stiffness() const {
  // kappa_xx = ry_x, kappa_yy = -rx_y, kappa_xy = ry_y - rx_x; full 2 x 2 integration.
  return integrate<3>(nodes_, section_.bending_matrix(),
                      [](const PointGeometry& g, double, double) {
                        Eigen::Matrix<double, 3, 24> b = Eigen::Matrix<double, 3, 24>::Zero();
                        for (int a = 0; a < 4; ++a) {
                          b(0, 6 * a + kRy) = g.dn_x(a);
                          b(1, 6 * a + kRx) = -g.dn_y(a);
                          b(2, 6 * a + kRy) = g.dn_y(a);
                          b(2, 6 * a + kRx) = -g.dn_x(a);
                        }
                        return b;
                      });
}

ElementMatrix Mitc4Element::shear_stiffness() const {
  // MITC4 (Bathe & Dvorkin, Int. J. Numer. Meth. Eng. 21 (1985) 367-383, eqs. 8-9): the
  // covariant transverse shear strains are sampled at the edge midpoints
  // A = (0, 1), C = (0, -1) for e_r and B = (1, 0), D = (-1, 0) for e_s and interpolated
  //   e_r = (1 + s)/2 e_r^A + (1 - s)/2 e_r^C,   e_s = (1 + r)/2 e_s^B + (1 - r)/2 e_s^D.
  // Cartesian strains follow from [e_r; e_s] = J [gamma_xz; gamma_yz].
  const Eigen::Matrix<double, 1, 24> e_r_a = covariant_shear_row(nodes_, 0.0, 1.0, 0);
  const Eigen::Matrix<double, 1, 24> e_r_c = covariant_shear_row(nodes_, 0.0, -1.0, 0);
  const Eigen::Matrix<double, 1, 24> e_s_b = covariant_shear_row(nodes_, 1.0, 0.0, 1);
  const Eigen::Matrix<double, 1, 24> e_s_d = covariant_shear_row(nodes_, -1.0, 0.0, 1);
  const Eigen::Matrix2d d = section_.shear_stiffness() * Eigen::Matrix2d::Identity();
  return integrate<2>(nodes_, d, [&](const PointGeometry& g, double r, double s) {
    Eigen::Matrix<double, 2, 24> covariant;
    covariant.row(0) = 0.5 * (1.0 + s) * e_r_a + 0.5 * (1.0 - s) * e_r_c;
    covariant.row(1) = 0.5 * (1.0 + r) * e_s_b + 0.5 * (1.0 - r) * e_s_d;
    const Eigen::Matrix<double, 2, 24> b = g.jac.inverse() * covariant;
    return b;
  });
}

ElementMatrix Mitc4Element::drilling_stiffness() const {
  // Penalty on the difference between the drilling rotation rz and the in-plane rotation of
  // the membrane field, omega = (v_x - u_y) / 2 (the idea of Hughes & Brezzi, Comput. Methods
  // Appl. Mech. Eng. 72 (1989) 105-121, used here only as a small stabilisation):
  //   K_d = gamma_d * int (rz - omega)^2 dA.
  // A rigid rotation about z (rz = omega) costs nothing, so a free plate keeps exactly six
  // rigid-body modes. gamma_d (N m/rad per m^2) is set so that the largest rz diagonal entry
  // of K_d equals drilling_ratio * (smallest rx/ry diagonal entry of the bending stiffness).
  const auto make_b = [](const PointGeometry& g, double, double) {
    Eigen::Matrix<double, 1, 24> b = Eigen::Matrix<double, 1, 24>::Zero();
    for (int a = 0; a < 4; ++a) {
      b(6 * a + kRz) = g.f.n(a);
      b(6 * a + kUx) = 0.5 * g.dn_y(a);
      b(6 * a + kUy) = -0.5 * g.dn_x(a);
    }
    return b;
  };
  const ElementMatrix unit = integrate<1>(nodes_, Eigen::Matrix<double, 1, 1>::Identity(), make_b);
  const ElementMatrix kb = bending_stiffness();
  double k_rot_min = kb(kRx, kRx);
  double unit_rz_max = 0.0;
  for (int a = 0; a < 4; ++a) {
    k_rot_min = std::min({k_rot_min, kb(6 * a + kRx, 6 * a + kRx), kb(6 * a + kRy, 6 * a + kRy)});
    unit_rz_max = std::max(unit_rz_max, unit(6 * a + kRz, 6 * a + kRz));
  }
  return (section_.drilling_ratio() * k_rot_min / unit_rz_max) * unit;
}

ElementMatrix Mitc4Element::stiffness() const {
  return membrane_stiffness() + bending_stiffness() + shear_stiffness() + drilling_stiffness();
}

ElementMatrix Mitc4Element::mass() const {
  // Consistent mass, 2 x 2 Gauss (exact for parallelograms): m_ab = int rho h N_a N_b dA with
  // h = t for translations and h = t^3 / 12 for rotations (rotary inertia of Mindlin theory).
  // The drilling rotation rz has no physical inertia; it is given the same rho t^3/12 so that
  // M is positive definite (its effect lies far above the bending frequencies, docs/plate.md).
  const double rho = section_.material().density;
  const double t = section_.thickness();
  const double m_trans = rho * t;
  const double m_rot = rho * t * t * t / 12.0;
  Eigen::Matrix4d nn = Eigen::Matrix4d::Zero();
  for (double r : {-kGauss, kGauss}) {
    for (double s : {-kGauss, kGauss}) {
      const PointGeometry g = geometry(nodes_, r, s);
      nn.noalias() += g.f.n * g.f.n.transpose() * g.det;
    }
  }
  ElementMatrix m = ElementMatrix::Zero();
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      for (int k = 0; k < 3; ++k) m(6 * a + k, 6 * b + k) = m_trans * nn(a, b);
      for (int k = 3; k < 6; ++k) m(6 * a + k, 6 * b + k) = m_rot * nn(a, b);
    }
  }
  return m;
}

}  // namespace mowersim::plate
