// Two-node, 12-DOF, 3D Timoshenko beam element: axial, torsion and bending in two planes with
// shear deformation and rotary inertia.
//
// Local axes: x from node a to node b; the section axes y and z follow from an `orientation`
// vector that lies in the local x-z plane (it must not be parallel to the axis):
//   ex = (b - a) / |b - a|,  ey = normalize(orientation x ex),  ez = ex x ey.
// With the default orientation (global z) a beam along global x has local y = global y and
// local z = global z, i.e. the section `width` lies horizontally and its `height` vertically.
//
// DOF order, local and global alike: node a ux uy uz rx ry rz, then node b (m, rad).
// Rotations follow the right-hand rule, so in the x-y plane rz = +dv/dx and in the x-z plane
// ry = -dw/dx in the shear-free limit.
//
// Stiffness: the exact (end-load) Timoshenko stiffness of the uniform beam, J. S. Przemieniecki,
// Theory of Matrix Structural Analysis, McGraw-Hill 1968, ch. 5 (beam element including shear
// deformation), with the shear parameter
//   Phi = 12 E I / (kappa G A L^2),  G = E / (2 (1 + nu)).
// Mass: the consistent mass obtained with the same "interdependent interpolation" shape
// functions (cubic deflection, quadratic rotation, both depending on Phi), translational part
// from rho A and rotary part from rho I: Z. Friedman and J. B. Kosmatka, "An improved two-node
// Timoshenko beam finite element", Computers & Structures 47 (1993) 473-481. The test suite
// re-derives this matrix by Gauss quadrature of the shape functions.
// Axial and torsion use linear shape functions: k = E A / L, G J / L; consistent masses
// rho A L / 6 [2 1; 1 2] and rho Ip L / 6 [2 1; 1 2] (torsional inertia from the polar
// moment Ip, torsional stiffness from the St Venant constant J).
//
// Lumped mass (MassForm::kLumped): half of the element's translational mass rho A L on each
// node's ux, uy, uz and half of its section rotary inertia, rho Ip L, rho Iy L and rho Iz L,
// on each node's rx, ry, rz (a diagonal matrix in local axes; the usual "lumped mass with
// rotary inertia", e.g. Cook, Malkus, Plesha & Witt, Concepts and Applications of Finite
// Element Analysis, 4th ed., sec. 11.3). In global axes the translational block stays
// diagonal and the rotary block of a skewed beam is a full 3 x 3 per node: the assembled mass
// is block-diagonal, so M^-1 K keeps the pattern of K. It gives the same rigid-body mass and
// the section's own rotary inertia, but not the rho A L^3 / 12 rotary inertia of the element
// about its centre (carried by the node spacing instead). Frequencies are lower than with the
// consistent mass; the cost is measured in docs/beam.md.
#pragma once

#include <Eigen/Core>

#include "components/beam/section.hpp"

namespace mowersim::beam {

// Linear elastic isotropic material, SI units.
struct Material {
  double youngs_modulus = 0.0;       // E, Pa
  double poisson_ratio = 0.0;        // nu, 1
  double density = 0.0;              // rho, kg/m^3
  double shear_modulus_value = 0.0;  // G, Pa, when given apart from E; 0: isotropic

  // G = E / (2 (1 + nu)), Pa (isotropic elasticity), unless shear_modulus_value > 0.
  double shear_modulus() const {
    return shear_modulus_value > 0.0 ? shear_modulus_value
                                     : youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  }
};

// Throws std::invalid_argument naming the parameter and value unless E > 0, 0 <= nu < 0.5,
// density > 0 and shear_modulus_value >= 0 (all finite).
void validate(const Material& material);

using Matrix12d = Eigen::Matrix<double, 12, 12>;

// How an element distributes its inertia over its nodes (see the file comment).
enum class MassForm {
  kConsistent,  // interdependent-interpolation consistent mass (Friedman & Kosmatka)
  kLumped,      // diagonal in local axes: half of rho A L, rho Ip L, rho Iy L, rho Iz L per node
};

// Rows are the local unit axes ex, ey, ez expressed in global coordinates (see the file
// comment), so v_local = R v_global. Throws std::invalid_argument if `axis` is zero or not
// finite, or if `orientation` is zero or (within 1e-9 rad) parallel to `axis`.
Eigen::Matrix3d local_axes(const Eigen::Vector3d& axis, const Eigen::Vector3d& orientation);

// One bending plane in the DOF order (deflection a, rotation a, deflection b, rotation b) with
// rotation = +d(deflection)/dx in the shear-free limit (the x-y plane convention).
//   bending_stiffness: E I, N m^2;  phi: shear parameter, 1;  length: L, m.
// Przemieniecki (1968): E I / ((1 + Phi) L^3) *
//   [ 12    6L          -12   6L
//     6L   (4 + Phi) L^2 -6L  (2 - Phi) L^2
//    -12   -6L           12  -6L
//     6L   (2 - Phi) L^2 -6L  (4 + Phi) L^2 ]
Eigen::Matrix4d plane_stiffness(double bending_stiffness, double phi, double length);

// Consistent mass of one bending plane, same DOF order: translational part from
// mass_per_length = rho A (kg/m) and rotary part from rotary_inertia_per_length = rho I (kg m),
// Friedman & Kosmatka (1993). Reduces to the Euler-Bernoulli consistent mass plus the
// Rayleigh rotary mass when phi = 0.
Eigen::Matrix4d plane_mass(double mass_per_length, double rotary_inertia_per_length, double phi,
                           double length);

class TimoshenkoBeamElement {
 public:
  // node_a, node_b: end points, m. Throws std::invalid_argument for coincident nodes, an
  // orientation parallel to the axis, or invalid section or material (see validate()).
  TimoshenkoBeamElement(const Eigen::Vector3d& node_a, const Eigen::Vector3d& node_b,
                        const SectionProperties& section, const Material& material,
                        const Eigen::Vector3d& orientation = Eigen::Vector3d::UnitZ());

  double length() const { return length_; }
  // Phi_y = 12 E Iz / (kappa_y G A L^2): bending in the x-y plane (uy, rz).
  double shear_parameter_y() const;
  // Phi_z = 12 E Iy / (kappa_z G A L^2): bending in the x-z plane (uz, ry).
  double shear_parameter_z() const;
  // Rows: local axes in global coordinates.
  const Eigen::Matrix3d& rotation() const { return rotation_; }
  // T = blockdiag(R, R, R, R): q_local = T q_global.
  Matrix12d transformation() const;

  Matrix12d local_stiffness() const;                                  // N/m, N, N m/rad
  Matrix12d local_mass(MassForm form = MassForm::kConsistent) const;  // kg, kg m, kg m^2
  Matrix12d stiffness() const;                                        // T^T K_local T, global axes
  Matrix12d mass(MassForm form = MassForm::kConsistent) const;        // T^T M_local T, global axes

 private:
  double length_;
  SectionProperties section_;
  Material material_;
  Eigen::Matrix3d rotation_;
};

}  // namespace mowersim::beam
