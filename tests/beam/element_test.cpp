#include "components/beam/element.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "components/beam/section.hpp"

namespace mowersim::beam {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Matrices rebuilt by quadrature in floating point: agreement to rounding, relative to the
// largest entry of the matrix (entries span L^0 .. L^2 in scale).
constexpr double kMatrixRoundoff = 1e-12;

Material steel() { return {210e9, 0.29, 7850.0}; }
SectionProperties tube() { return RectangularTube(0.040, 0.060, 0.003).properties(0.29); }

// Shape functions of the two-node Timoshenko element derived here from first principles, not
// from the closed-form matrices: the homogeneous static solution of one plane (rotation
// = +dw/dx convention) with constants c = (w0, b1, b2, b3) is
//   psi = b1 + 2 b2 x + 3 b3 x^2,   w = w0 + b1 x + b2 x^2 + b3 x^3 - (Phi L^2 / 2) b3 x,
// because the shear force kappa G A (w' - psi) = -E I psi'' = -6 E I b3 and
// E I / (kappa G A) = Phi L^2 / 12. Nodal values d = (w(0), psi(0), w(L), psi(L)) = A c.
struct PlaneInterpolation {
  double length;
  double phi;
  Eigen::Matrix4d a_inverse;

  PlaneInterpolation(double l, double p) : length(l), phi(p) {
    Eigen::Matrix4d a;
    a.row(0) = w_row(0.0);
    a.row(1) = psi_row(0.0);
    a.row(2) = w_row(l);
    a.row(3) = psi_row(l);
    a_inverse = a.inverse();
  }
  Eigen::RowVector4d w_row(double x) const {
    return {1.0, x, x * x, x * x * x - 0.5 * phi * length * length * x};
  }
  Eigen::RowVector4d psi_row(double x) const { return {0.0, 1.0, 2 * x, 3 * x * x}; }
  Eigen::RowVector4d curvature_row(double x) const { return {0.0, 0.0, 2.0, 6 * x}; }
  // Shear strain w' - psi = -(Phi L^2 / 2) b3.
  Eigen::RowVector4d shear_row() const { return {0.0, 0.0, 0.0, -0.5 * phi * length * length}; }
};

// 4-point Gauss-Legendre on [0, L]: exact for the degree-6 mass integrands.
template <typename Integrand>
Eigen::Matrix4d gauss4(double length, Integrand integrand) {
  const double nodes[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                           0.8611363115940526};
  const double weights[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                             0.3478548451374538};
  Eigen::Matrix4d sum = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 4; ++i) {
    sum += 0.5 * length * weights[i] * integrand(0.5 * length * (1.0 + nodes[i]));
  }
  return sum;
}

class PlaneMatrices : public ::testing::TestWithParam<double> {};

TEST_P(PlaneMatrices, MassEqualsQuadratureOfInterdependentShapeFunctions) {
  const double phi = GetParam();
  const double l = 0.033, rho_a = 4.43, rho_i = 1.6e-3;  // element length m, kg/m, kg m
  const PlaneInterpolation shape(l, phi);
  const Eigen::Matrix4d reference = gauss4(l, [&](double x) -> Eigen::Matrix4d {
    const Eigen::RowVector4d nw = shape.w_row(x) * shape.a_inverse;
    const Eigen::RowVector4d npsi = shape.psi_row(x) * shape.a_inverse;
    return rho_a * nw.transpose() * nw + rho_i * npsi.transpose() * npsi;
  });
  const Eigen::Matrix4d mass = plane_mass(rho_a, rho_i, phi, l);
  EXPECT_LT((mass - reference).cwiseAbs().maxCoeff(),
            kMatrixRoundoff * reference.cwiseAbs().maxCoeff())
      << "closed form\n"
      << mass << "\nquadrature\n"
      << reference;
}

TEST_P(PlaneMatrices, StiffnessEqualsStrainEnergyOfInterdependentShapeFunctions) {
  const double phi = GetParam();
  const double l = 0.033, ei = 2.7e4;  // m, N m^2
  const PlaneInterpolation shape(l, phi);
  // Bending E I psi'^2 plus shear kappa G A gamma^2 = (12 E I / (Phi L^2)) gamma^2, written as
  // 3 E I Phi L^2 b3^2 so that Phi = 0 needs no division.
  Eigen::Matrix4d shear = Eigen::Matrix4d::Zero();
  shear(3, 3) = 3.0 * ei * phi * l * l * l;  // integrated over the length
  const Eigen::Matrix4d reference = gauss4(l,
                                           [&](double x) -> Eigen::Matrix4d {
                                             const Eigen::RowVector4d b =
                                                 shape.curvature_row(x) * shape.a_inverse;
                                             return ei * b.transpose() * b;
                                           }) +
                                    shape.a_inverse.transpose() * shear * shape.a_inverse;
  const Eigen::Matrix4d stiffness = plane_stiffness(ei, phi, l);
  EXPECT_LT((stiffness - reference).cwiseAbs().maxCoeff(),
            kMatrixRoundoff * reference.cwiseAbs().maxCoeff())
      << "closed form\n"
      << stiffness << "\nenergy\n"
      << reference;
}

// Phi = 0 (Euler-Bernoulli limit), slender and moderate elements, the longeron element (24.65:
// the 40 x 60 x 3 mm tube, x-z plane, at 33 mm, shorter than the section is high) and the
// 48-element L/h = 5 test beam (687).
INSTANTIATE_TEST_SUITE_P(ShearParameters, PlaneMatrices,
                         ::testing::Values(0.0, 0.05, 3.2, 24.65, 687.0));

TEST(TimoshenkoBeamElement, ShearParameterFollowsDefinition) {
  const SectionProperties s = tube();
  const Material m = steel();
  const double l = 0.033;
  const TimoshenkoBeamElement element({0, 0, 0}, {l, 0, 0}, s, m);
  const double g = 210e9 / (2 * 1.29);  // isotropic G = E / (2 (1 + nu)), Pa
  EXPECT_DOUBLE_EQ(m.shear_modulus(), g);
  EXPECT_NEAR(element.shear_parameter_z(),
              12 * 210e9 * s.iy / (s.shear_coefficient_z * g * s.area * l * l), 1e-14);
  EXPECT_NEAR(element.shear_parameter_y(),
              12 * 210e9 * s.iz / (s.shear_coefficient_y * g * s.area * l * l), 1e-14);
}

// A shear modulus given apart from E (an effective bending E, the MTR 122's rails) replaces
// E / (2 (1 + nu)) in the torsion G J / L and in both shear parameters; E stays in the axial
// and bending terms. Closed forms of the element, to rounding.
TEST(TimoshenkoBeamElement, GivenShearModulusSetsTorsionAndShearTermsOnly) {
  const SectionProperties s = tube();
  Material m{54.6e9, 0.29, 7850.0};
  m.shear_modulus_value = 81.4e9;
  const double l = 0.033;
  const TimoshenkoBeamElement element({0, 0, 0}, {l, 0, 0}, s, m);
  EXPECT_DOUBLE_EQ(m.shear_modulus(), 81.4e9);
  const Matrix12d k = element.local_stiffness();
  EXPECT_NEAR(k(3, 3), 81.4e9 * s.torsion_constant / l, 1e-12 * k(3, 3));  // rx
  EXPECT_NEAR(k(0, 0), 54.6e9 * s.area / l, 1e-12 * k(0, 0));              // ux
  const double phi_z = 12 * 54.6e9 * s.iy / (s.shear_coefficient_z * 81.4e9 * s.area * l * l);
  EXPECT_NEAR(element.shear_parameter_z(), phi_z, 1e-12 * phi_z);
  // Bending uz: 12 E I / ((1 + Phi) L^3) (Przemieniecki).
  EXPECT_NEAR(k(2, 2), 12 * 54.6e9 * s.iy / ((1 + phi_z) * l * l * l), 1e-12 * k(2, 2));
  m.shear_modulus_value = -1.0;
  EXPECT_THAT([&] { validate(m); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("shear_modulus = -1")));
}

TEST(TimoshenkoBeamElement, LocalAxesAreRightHandedAndFollowOrientation) {
  const Eigen::Matrix3d aligned = local_axes({2, 0, 0}, {0, 0, 1});
  EXPECT_LT((aligned - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  const Eigen::Vector3d axis(1.0, -2.0, 0.5);
  const Eigen::Vector3d orientation(0.3, 0.1, 1.0);
  const Eigen::Matrix3d r = local_axes(axis, orientation);
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  EXPECT_LT((r.row(0).transpose() - axis.normalized()).norm(), 1e-15);
  EXPECT_NEAR(r.row(1).dot(orientation), 0.0, 1e-15);  // y normal to the orientation vector
  EXPECT_GT(r.row(2).dot(orientation), 0.0);           // z on the orientation's side
}

TEST(TimoshenkoBeamElement, RejectsOrientationParallelToAxisAndCoincidentNodes) {
  EXPECT_THAT(
      [] {
        local_axes({0, 0, 1}, {0, 0, 2});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("orientation")));
  EXPECT_THAT(
      [] {
        TimoshenkoBeamElement({1, 1, 1}, {1, 1, 1}, tube(), steel());
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("length = 0")));
  Material bad = steel();
  bad.density = -1.0;
  EXPECT_THAT(
      [&] {
        TimoshenkoBeamElement({0, 0, 0}, {1, 0, 0}, tube(), bad);
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("density = -1")));
}

// A skewed element: arbitrary axis and orientation, so every block of T is exercised.
TimoshenkoBeamElement skewed_element() {
  return TimoshenkoBeamElement({0.1, -0.2, 0.3}, {0.1 + 0.02, -0.2 + 0.025, 0.3 - 0.011}, tube(),
                               steel(), {0.2, 0.1, 1.0});
}

// Global rigid-body motion: translation v and small rotation omega about point c.
Eigen::Matrix<double, 12, 1> rigid_motion(const TimoshenkoBeamElement& element,
                                          const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& v, const Eigen::Vector3d& omega,
                                          const Eigen::Vector3d& c) {
  Eigen::Matrix<double, 12, 1> q;
  q.segment<3>(0) = v + omega.cross(a - c);
  q.segment<3>(3) = omega;
  q.segment<3>(6) = v + omega.cross(b - c);
  q.segment<3>(9) = omega;
  return q;
}

TEST(TimoshenkoBeamElement, SkewedElementIsSymmetricWithSixRigidBodyModes) {
  const TimoshenkoBeamElement element = skewed_element();
  const Matrix12d k = element.stiffness();
  const Matrix12d m = element.mass();
  // Symmetry: T^T K T is symmetric up to rounding of the products.
  EXPECT_LT((k - k.transpose()).norm(), 1e-14 * k.norm());
  EXPECT_LT((m - m.transpose()).norm(), 1e-14 * m.norm());
  EXPECT_EQ(Eigen::LLT<Matrix12d>(m).info(), Eigen::Success);
  // Six independent rigid-body motions produce no elastic force. Independent reference: rigid
  // kinematics, u = v + omega x (x - c). Tolerance: rounding relative to ||K|| ||q||.
  const Eigen::Vector3d a(0.1, -0.2, 0.3), b(0.12, -0.175, 0.289), c(0.5, 0.4, -0.3);
  for (int i = 0; i < 6; ++i) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero();
    (i < 3 ? v : omega)(i % 3) = 1.0;
    const Eigen::Matrix<double, 12, 1> q = rigid_motion(element, a, b, v, omega, c);
    EXPECT_LT((k * q).norm(), 1e-12 * k.norm() * q.norm()) << "rigid motion " << i;
  }
  // ... and exactly six: the seventh eigenvalue of K is a true stiffness.
  Eigen::SelfAdjointEigenSolver<Matrix12d> eigen(k);
  const Eigen::VectorXd lambda = eigen.eigenvalues();
  EXPECT_LT(std::abs(lambda(5)), 1e-12 * lambda(11));
  EXPECT_GT(lambda(6), 1e-8 * lambda(11));
}

TEST(TimoshenkoBeamElement, RigidMotionKineticEnergyMatchesRigidBodyInertia) {
  // Rigid motions are represented exactly by the shape functions, so q^T M q must equal the
  // rigid-body inertia of a uniform bar: m = rho A L about any translation, rho A L^3 / 12 +
  // rho I L about a section axis through the midpoint, rho Ip L about the beam axis.
  const TimoshenkoBeamElement element = skewed_element();
  const SectionProperties s = tube();
  const double rho = 7850.0, l = element.length();
  const Eigen::Vector3d a(0.1, -0.2, 0.3), b(0.12, -0.175, 0.289), mid = 0.5 * (a + b);
  const Matrix12d m = element.mass();
  const Eigen::Matrix3d r = element.rotation();
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const double mass = rho * s.area * l;
  const Eigen::Vector3d direction = Eigen::Vector3d(1, 2, -3).normalized();
  auto energy = [&](const Eigen::Matrix<double, 12, 1>& q) { return q.dot(m * q); };
  EXPECT_NEAR(energy(rigid_motion(element, a, b, direction, zero, mid)), mass, 1e-12 * mass);
  const double about_y = mass * l * l / 12 + rho * s.iy * l;
  const double about_z = mass * l * l / 12 + rho * s.iz * l;
  const double about_x = rho * s.polar_moment * l;
  EXPECT_NEAR(energy(rigid_motion(element, a, b, zero, r.row(1).transpose(), mid)), about_y,
              1e-12 * about_y);
  EXPECT_NEAR(energy(rigid_motion(element, a, b, zero, r.row(2).transpose(), mid)), about_z,
              1e-12 * about_z);
  EXPECT_NEAR(energy(rigid_motion(element, a, b, zero, r.row(0).transpose(), mid)), about_x,
              1e-12 * about_x);
}

}  // namespace
}  // namespace mowersim::beam
