// Element-level checks of the MITC4 shell: rigid-body modes, patch tests against the exact
// strain energy of constant-strain fields, mass totals.
#include "components/plate/shell.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

namespace mowersim::plate {
namespace {

const Material kSteel{210e9, 0.3, 7850.0};
constexpr double kThickness = 0.004;  // m

// A distorted convex quadrilateral (counter-clockwise), m.
std::array<Eigen::Vector2d, 4> distorted_quad() {
  return {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.05, 0.004), Eigen::Vector2d(0.056, 0.041),
          Eigen::Vector2d(-0.004, 0.036)};
}

double quad_area(const std::array<Eigen::Vector2d, 4>& x) {
  double a = 0.0;
  for (int i = 0; i < 4; ++i) {
    const auto& p = x[i];
    const auto& q = x[(i + 1) % 4];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

using Vec24 = Eigen::Matrix<double, 24, 1>;

// Element field from a function of (x, y) returning the 6 nodal DOF.
template <typename F>
Vec24 nodal(const std::array<Eigen::Vector2d, 4>& x, F f) {
  Vec24 u;
  for (int a = 0; a < 4; ++a) u.segment<6>(6 * a) = f(x[a].x(), x[a].y());
  return u;
}

using Dof6 = Eigen::Matrix<double, 6, 1>;

TEST(Mitc4Element, StiffnessIsSymmetricWithExactlySixRigidBodyModes) {
  const ShellSection section(kSteel, kThickness);
  const auto x = distorted_quad();
  const ElementMatrix k = Mitc4Element(x, section).stiffness();
  // Symmetry to round-off: 1e-12 of the largest entry.
  EXPECT_LE((k - k.transpose()).cwiseAbs().maxCoeff(), 1e-12 * k.cwiseAbs().maxCoeff());
  // Diagonal scaling S K S puts membrane (~1e9 N/m) and drilling (~1 N m) terms on one scale;
  // its eigenvalues then lie in [0, 24]. "Zero" = below 1e-9 (round-off ~1e-14).
  Eigen::Matrix<double, 24, 1> s = k.diagonal().cwiseSqrt().cwiseInverse();
  const ElementMatrix scaled = s.asDiagonal() * k * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<ElementMatrix> eig(scaled);
  int zeros = 0;
  for (int i = 0; i < 24; ++i) zeros += eig.eigenvalues()(i) < 1e-9 ? 1 : 0;
  EXPECT_EQ(zeros, 6);
  EXPECT_GT(eig.eigenvalues()(6), 1e-6);  // no near-spurious mode either

  // The six rigid motions themselves produce no force (relative to ||K|| ||u||).
  const std::vector<Vec24> rigid = {
      nodal(x, [](double, double) { return Dof6(1, 0, 0, 0, 0, 0); }),
      nodal(x, [](double, double) { return Dof6(0, 1, 0, 0, 0, 0); }),
      nodal(x, [](double, double) { return Dof6(0, 0, 1, 0, 0, 0); }),
      // rotation about x: displacement theta e_x x r = (0, 0, y) at z = 0
      nodal(x, [](double, double y) { return Dof6(0, 0, y, 1, 0, 0); }),
      // rotation about y: (0, 0, -x)
      nodal(x, [](double xx, double) { return Dof6(0, 0, -xx, 0, 1, 0); }),
      // rotation about z: (-y, x, 0) with rz = 1 (drilling consistent with omega)
      nodal(x, [](double xx, double y) { return Dof6(-y, xx, 0, 0, 0, 1); }),
  };
  for (const Vec24& u : rigid) {
    EXPECT_LE((k * u).norm(), 1e-12 * k.norm() * u.norm());
  }
}

TEST(Mitc4Element, PassesConstantCurvaturePatchTestOnDistortedElement) {
  // Pure bending kappa_xx = c: ry = c x, w = -c x^2 / 2 (so gamma_xz = w_x + ry = 0).
  // Exact strain energy U = 1/2 D c^2 A. MITC4 reproduces it exactly on a straight-sided
  // element (bilinear rotations carry linear fields; tied shear strains vanish).
  const ShellSection section(kSteel, kThickness);
  const auto x = distorted_quad();
  const Mitc4Element e(x, section);
  const double c = 0.7;  // 1/m
  const Vec24 u =
      nodal(x, [c](double xx, double) { return Dof6(0, 0, -c * xx * xx / 2, 0, c * xx, 0); });
  const double energy = 0.5 * u.dot(e.stiffness() * u);
  const double exact = 0.5 * section.flexural_rigidity() * c * c * quad_area(x);
  EXPECT_NEAR(energy, exact, 1e-10 * exact);  // round-off only
  // Twist kappa_xy = ry_y - rx_x with ry = c y / 2, rx = -c x / 2, w = -c x y / 2:
  // gamma_xz = w_x + ry = 0, gamma_yz = w_y - rx = 0, U = 1/2 D (1 - nu)/2 c^2 A.
  const Vec24 t = nodal(x, [c](double xx, double y) {
    return Dof6(0, 0, -c * xx * y / 2, -c * xx / 2, c * y / 2, 0);
  });
  const double twist = 0.5 * t.dot(e.stiffness() * t);
  const double twist_exact =
      0.5 * section.flexural_rigidity() * 0.5 * (1 - 0.3) * c * c * quad_area(x);
  EXPECT_NEAR(twist, twist_exact, 1e-10 * twist_exact);
}

TEST(Mitc4Element, PassesConstantMembraneStrainPatchTest) {
  // u = eps x, v = 0: U = 1/2 E t / (1 - nu^2) eps^2 A. The field has omega = 0 and rz = 0,
  // so the drilling penalty adds nothing.
  const ShellSection section(kSteel, kThickness);
  const auto x = distorted_quad();
  const Mitc4Element e(x, section);
  const double eps = 1e-4;
  const Vec24 u = nodal(x, [eps](double xx, double) { return Dof6(eps * xx, 0, 0, 0, 0, 0); });
  const double exact = 0.5 * 210e9 * kThickness / (1 - 0.09) * eps * eps * quad_area(x);
  EXPECT_NEAR(0.5 * u.dot(e.stiffness() * u), exact, 1e-10 * exact);
}

TEST(Mitc4Element, ConsistentMassCarriesPlateMassAndRotaryInertia) {
  const ShellSection section(kSteel, kThickness);
  const auto x = distorted_quad();
  const ElementMatrix m = Mitc4Element(x, section).mass();
  const double area = quad_area(x);
  // Summing a translational block over all node pairs gives rho t A (partition of unity).
  for (int k = 0; k < 3; ++k) {
    double total = 0.0;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) total += m(6 * a + k, 6 * b + k);
    EXPECT_NEAR(total, 7850.0 * kThickness * area, 1e-12 * total);
  }
  double rotary = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) rotary += m(6 * a + 3, 6 * b + 3);
  EXPECT_NEAR(rotary, 7850.0 * std::pow(kThickness, 3) / 12.0 * area, 1e-12 * rotary);
  Eigen::SelfAdjointEigenSolver<ElementMatrix> eig(m);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);  // positive definite, rz included
}

TEST(Mitc4Element, DrillingStiffnessIsTheDocumentedFractionOfBendingStiffness) {
  const ShellSection section(kSteel, kThickness, 1e-3);
  const Mitc4Element e(distorted_quad(), section);
  const ElementMatrix kb = e.bending_stiffness();
  const ElementMatrix kd = e.drilling_stiffness();
  double kb_min = 1e300, kd_max = 0.0;
  for (int a = 0; a < 4; ++a) {
    kb_min = std::min({kb_min, kb(6 * a + 3, 6 * a + 3), kb(6 * a + 4, 6 * a + 4)});
    kd_max = std::max(kd_max, kd(6 * a + 5, 6 * a + 5));
  }
  EXPECT_NEAR(kd_max, 1e-3 * kb_min, 1e-12 * kb_min);
}

TEST(Mitc4Element, RefusesClockwiseOrDegenerateQuadrilateral) {
  const ShellSection section(kSteel, kThickness);
  auto x = distorted_quad();
  std::swap(x[1], x[3]);  // clockwise
  EXPECT_THROW(Mitc4Element(x, section), std::invalid_argument);
  const std::array<Eigen::Vector2d, 4> flat = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0),
                                               Eigen::Vector2d(2, 0), Eigen::Vector2d(3, 0)};
  EXPECT_THROW(Mitc4Element(flat, section), std::invalid_argument);
  EXPECT_THROW(ShellSection(kSteel, -1.0), std::invalid_argument);
  EXPECT_THROW(ShellSection(Material{210e9, 0.5, 7850}, 0.004), std::invalid_argument);
}

}  // namespace
}  // namespace mowersim::plate
