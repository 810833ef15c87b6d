// Flat four-node shell element for a horizontal plate: MITC4 bending and transverse shear
// (Bathe & Dvorkin 1985), bilinear plane-stress membrane, penalty drilling stabilisation and a
// consistent mass matrix with rotary inertia. Six DOF per node: ux uy uz rx ry rz.
#pragma once

#include <Eigen/Core>
#include <array>

namespace mowersim::plate {

// Isotropic, linear elastic material.
struct Material {
  double youngs_modulus = 210e9;  // E, Pa
  double poisson_ratio = 0.29;    // nu, -
  double density = 7850.0;        // rho, kg/m^3
};

// Section of a homogeneous shell of constant thickness. Holds the constitutive matrices of
// Reissner-Mindlin plate theory (e.g. Bathe, "Finite Element Procedures", 2nd ed., sec. 5.4.2).
class ShellSection {
 public:
  // Throws std::invalid_argument unless E > 0, -1 < nu < 0.5, rho > 0, t > 0, and
  // drilling_ratio >= 0.
  ShellSection(const Material& material, double thickness, double drilling_ratio = 1e-3);

  const Material& material() const { return material_; }
  double thickness() const { return thickness_; }  // t, m
  // Ratio of the fictitious drilling stiffness to the smallest diagonal rotational bending
  // stiffness of an element (see docs/plate.md, "drilling stabilisation").
  double drilling_ratio() const { return drilling_ratio_; }

  // Flexural rigidity D = E t^3 / (12 (1 - nu^2)), N m.
  double flexural_rigidity() const;
  // Shear modulus G = E / (2 (1 + nu)), Pa.
  double shear_modulus() const;
  // Membrane constitutive matrix E t / (1 - nu^2) [1 nu 0; nu 1 0; 0 0 (1-nu)/2], N/m,
  // acting on (eps_xx, eps_yy, gamma_xy).
  Eigen::Matrix3d membrane_matrix() const;
  // Bending constitutive matrix D [1 nu 0; nu 1 0; 0 0 (1-nu)/2], N m, acting on the
  // curvatures (kappa_xx, kappa_yy, kappa_xy).
  Eigen::Matrix3d bending_matrix() const;
  // Transverse shear stiffness k G t (N/m) with the shear correction factor k = 5/6
  // (Reissner), acting on (gamma_xz, gamma_yz).
  double shear_stiffness() const;

 private:
  Material material_;
  double thickness_;
  double drilling_ratio_;
};

// Element matrices in the global DOF order of the element: node a (0..3) owns rows 6a..6a+5
// = ux uy uz rx ry rz. Units: N/m, N, N m/rad (stiffness), kg, kg m^2 (mass).
using ElementMatrix = Eigen::Matrix<double, 24, 24>;

// MITC4 flat shell quadrilateral lying in a plane z = const. Nodes counter-clockwise seen from
// +z; coordinates (x, y) in m. Kinematics (right-handed rotations): u = z ry, v = -z rx, so
// kappa_xx = d ry/dx, kappa_yy = -d rx/dy, kappa_xy = d ry/dy - d rx/dx,
// gamma_xz = dw/dx + ry, gamma_yz = dw/dy - rx.
class Mitc4Element {
 public:
  // Throws std::invalid_argument if the quadrilateral is degenerate, not convex or ordered
  // clockwise (the Jacobian determinant must be positive at all integration points).
  Mitc4Element(const std::array<Eigen::Vector2d, 4>& nodes, const ShellSection& section);

  // Stiffness: membrane + bending + MITC4 transverse shear + drilling penalty.
  ElementMatrix stiffness() const;
  // Consistent mass: rho t N^T N for ux uy uz, rho t^3/12 N^T N for rx ry and (fictitious,
  // so that M is positive definite) for rz.
  ElementMatrix mass() const;

  // Parts of the stiffness, exposed for tests.
  ElementMatrix membrane_stiffness() const;
  ElementMatrix bending_stiffness() const;
  ElementMatrix shear_stiffness() const;
  ElementMatrix drilling_stiffness() const;

 private:
  std::array<Eigen::Vector2d, 4> nodes_;
  ShellSection section_;
};

}  // namespace mowersim::plate
