#include "components/beam/element.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mowersim::beam {
namespace {

[[noreturn]] void throw_invalid(const std::string& where, const std::string& name, double value,
                                const std::string& reason) {
  std::ostringstream message;
  message.precision(17);
  message << where << ": " << name << " = " << value << " " << reason;
  throw std::invalid_argument(message.str());
}

// Local DOF indices of the two bending planes in the 12-DOF order ux uy uz rx ry rz (x2).
constexpr int kPlaneXy[4] = {1, 5, 7, 11};  // uy_a rz_a uy_b rz_b
constexpr int kPlaneXz[4] = {2, 4, 8, 10};  // uz_a ry_a uz_b ry_b

// Adds a plane matrix written with rotation = +d(deflection)/dx. For the x-z plane
// ry = -dw/dx, so the rotation rows and columns change sign (sign = -1).
void scatter_plane(const Eigen::Matrix4d& plane, const int (&dofs)[4], double rotation_sign,
                   Matrix12d& target) {
  const double sign[4] = {1.0, rotation_sign, 1.0, rotation_sign};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      target(dofs[i], dofs[j]) += sign[i] * sign[j] * plane(i, j);
    }
  }
}

// Two-node bar matrix value * [1 -1; -1 1] (stiffness) or value * [2 1; 1 2] (mass) on DOFs i, j.
void scatter_bar(double diagonal, double off_diagonal, int i, int j, Matrix12d& target) {
  target(i, i) += diagonal;
  target(j, j) += diagonal;
  target(i, j) += off_diagonal;
  target(j, i) += off_diagonal;
}

}  // namespace

void validate(const Material& material) {
  const std::string where = "Material";
  if (!(material.youngs_modulus > 0.0) || !std::isfinite(material.youngs_modulus)) {
    throw_invalid(where, "youngs_modulus", material.youngs_modulus, "must be finite and > 0");
  }
  if (!(material.poisson_ratio >= 0.0 && material.poisson_ratio < 0.5)) {
    throw_invalid(where, "poisson_ratio", material.poisson_ratio, "must satisfy 0 <= nu < 0.5");
  }
  if (!(material.density > 0.0) || !std::isfinite(material.density)) {
    throw_invalid(where, "density", material.density, "must be finite and > 0");
  }
  if (!(material.shear_modulus_value >= 0.0) || !std::isfinite(material.shear_modulus_value)) {
    throw_invalid(where, "shear_modulus", material.shear_modulus_value,
                  "must be finite and >= 0 (0: E / (2 (1 + nu)))");
  }
}

Eigen::Matrix3d local_axes(const Eigen::Vector3d& axis, const Eigen::Vector3d& orientation) {
  const double axis_length = axis.norm();
  if (!(axis_length > 0.0) || !std::isfinite(axis_length)) {
    throw_invalid("local_axes", "|axis|", axis_length, "must be finite and > 0");
  }
  const double orientation_length = orientation.norm();
  if (!(orientation_length > 0.0) || !std::isfinite(orientation_length)) {
    throw_invalid("local_axes", "|orientation|", orientation_length, "must be finite and > 0");
  }
  const Eigen::Vector3d ex = axis / axis_length;
  const Eigen::Vector3d normal = orientation.cross(ex) / orientation_length;
  // |normal| = sin(angle between orientation and axis).
  if (!(normal.norm() > 1e-9)) {
    std::ostringstream message;
    message << "local_axes: orientation (" << orientation.transpose() << ") is parallel to the "
            << "beam axis (" << axis.transpose() << "); choose an orientation vector in the "
            << "local x-z plane";
    throw std::invalid_argument(message.str());
  }
  const Eigen::Vector3d ey = normal.normalized();
  const Eigen::Vector3d ez = ex.cross(ey);
  Eigen::Matrix3d rotation;
  rotation.row(0) = ex.transpose();
  rotation.row(1) = ey.transpose();
  rotation.row(2) = ez.transpose();
  return rotation;
}

Eigen::Matrix4d plane_stiffness(double bending_stiffness, double phi, double length) {
  const double l = length;
  const double c = bending_stiffness / ((1.0 + phi) * l * l * l);
  Eigen::Matrix4d k;
  k << 12.0, 6.0 * l, -12.0, 6.0 * l,                               //
      6.0 * l, (4.0 + phi) * l * l, -6.0 * l, (2.0 - phi) * l * l,  //
      -12.0, -6.0 * l, 12.0, -6.0 * l,                              //
      6.0 * l, (2.0 - phi) * l * l, -6.0 * l, (4.0 + phi) * l * l;
  return c * k;
}

Eigen::Matrix4d plane_mass(double mass_per_length, double rotary_inertia_per_length, double phi,
                           double length) {
  const double l = length;
  const double p = phi;
  const double p2 = phi * phi;
  // Translational part, factor rho A L / (1 + Phi)^2.
  const double t11 = 13.0 / 35.0 + 7.0 / 10.0 * p + p2 / 3.0;
  const double t12 = (11.0 / 210.0 + 11.0 / 120.0 * p + p2 / 24.0) * l;
  const double t13 = 9.0 / 70.0 + 3.0 / 10.0 * p + p2 / 6.0;
  const double t14 = -(13.0 / 420.0 + 3.0 / 40.0 * p + p2 / 24.0) * l;
  const double t22 = (1.0 / 105.0 + p / 60.0 + p2 / 120.0) * l * l;
  const double t24 = -(1.0 / 140.0 + p / 60.0 + p2 / 120.0) * l * l;
  Eigen::Matrix4d translational;
  translational << t11, t12, t13, t14,  //
      t12, t22, -t14, t24,              //
      t13, -t14, t11, -t12,             //
      t14, t24, -t12, t22;
  // Rotary part, factor rho I / ((1 + Phi)^2 L).
  const double r11 = 6.0 / 5.0;
  const double r12 = (1.0 / 10.0 - p / 2.0) * l;
  const double r22 = (2.0 / 15.0 + p / 6.0 + p2 / 3.0) * l * l;
  const double r24 = (-1.0 / 30.0 - p / 6.0 + p2 / 6.0) * l * l;
  Eigen::Matrix4d rotary;
  rotary << r11, r12, -r11, r12,  //
      r12, r22, -r12, r24,        //
      -r11, -r12, r11, -r12,      //
      r12, r24, -r12, r22;
  const double scale = 1.0 / ((1.0 + p) * (1.0 + p));
  return scale * (mass_per_length * l * translational + rotary_inertia_per_length / l * rotary);
}

TimoshenkoBeamElement::TimoshenkoBeamElement(const Eigen::Vector3d& node_a,
                                             const Eigen::Vector3d& node_b,
                                             const SectionProperties& section,
                                             const Material& material,
                                             const Eigen::Vector3d& orientation)
    : length_((node_b - node_a).norm()), section_(section), material_(material) {
  if (!(length_ > 0.0) || !std::isfinite(length_)) {
    throw_invalid("TimoshenkoBeamElement", "length", length_,
                  "must be finite and > 0 (coincident or non-finite nodes)");
  }
  validate(section_);
  validate(material_);
  rotation_ = local_axes(node_b - node_a, orientation);
}

double TimoshenkoBeamElement::shear_parameter_y() const {
  const double g = material_.shear_modulus();
  return 12.0 * material_.youngs_modulus * section_.iz /
         (section_.shear_coefficient_y * g * section_.area * length_ * length_);
}

double TimoshenkoBeamElement::shear_parameter_z() const {
  const double g = material_.shear_modulus();
  return 12.0 * material_.youngs_modulus * section_.iy /
         (section_.shear_coefficient_z * g * section_.area * length_ * length_);
}

Matrix12d TimoshenkoBeamElement::transformation() const {
  Matrix12d t = Matrix12d::Zero();
  for (int block = 0; block < 4; ++block) {
    t.block<3, 3>(3 * block, 3 * block) = rotation_;
  }
  return t;
}

Matrix12d TimoshenkoBeamElement::local_stiffness() const {
  const double e = material_.youngs_modulus;
  const double g = material_.shear_modulus();
  const double l = length_;
  Matrix12d k = Matrix12d::Zero();
  const double axial = e * section_.area / l;
  scatter_bar(axial, -axial, 0, 6, k);
  const double torsion = g * section_.torsion_constant / l;
  scatter_bar(torsion, -torsion, 3, 9, k);
  scatter_plane(plane_stiffness(e * section_.iz, shear_parameter_y(), l), kPlaneXy, 1.0, k);
  scatter_plane(plane_stiffness(e * section_.iy, shear_parameter_z(), l), kPlaneXz, -1.0, k);
  return k;
}

Matrix12d TimoshenkoBeamElement::local_mass(MassForm form) const {
  const double rho = material_.density;
  const double l = length_;
  Matrix12d m = Matrix12d::Zero();
  if (form == MassForm::kLumped) {
    // ux uy uz rx ry rz per node: rho A, rho A, rho A, rho Ip, rho Iy, rho Iz, times L / 2.
    const double per_node[6] = {section_.area,         section_.area, section_.area,
                                section_.polar_moment, section_.iy,   section_.iz};
    for (int node = 0; node < 2; ++node) {
      for (int d = 0; d < 6; ++d) m(6 * node + d, 6 * node + d) = rho * per_node[d] * l / 2.0;
    }
    return m;
  }
  const double axial = rho * section_.area * l / 6.0;
  scatter_bar(2.0 * axial, axial, 0, 6, m);
  const double torsion = rho * section_.polar_moment * l / 6.0;
  scatter_bar(2.0 * torsion, torsion, 3, 9, m);
  // x-y bending rotates about z: rotary inertia rho Iz; x-z bending: rho Iy.
  scatter_plane(plane_mass(rho * section_.area, rho * section_.iz, shear_parameter_y(), l),
                kPlaneXy, 1.0, m);
  scatter_plane(plane_mass(rho * section_.area, rho * section_.iy, shear_parameter_z(), l),
                kPlaneXz, -1.0, m);
  return m;
}

Matrix12d TimoshenkoBeamElement::stiffness() const {
  const Matrix12d t = transformation();
  return t.transpose() * local_stiffness() * t;
}

Matrix12d TimoshenkoBeamElement::mass(MassForm form) const {
  const Matrix12d t = transformation();
  return t.transpose() * local_mass(form) * t;
}

}  // namespace mowersim::beam
