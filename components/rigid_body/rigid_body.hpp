// RigidBody: 6 DOF rigid body in small motion about its reference pose, with up to 8 ports.
// DOF: displacement and small rotation of the centre of gravity (COG), vehicle axes.
// A port at position p moves as u_p = u + theta x (p - cog), and its wrench acts on the COG
// as f and m + (p - cog) x f.
#pragma once

#include <array>

#include "components/core/linear_structure.hpp"

namespace mowersim::rigid_body {

inline constexpr int kMaxPorts = 8;
inline constexpr double kStandardGravity = 9.80665;  // m/s^2, ISO 80000-3

struct RigidBodyProperties {
  double mass = 1.0;  // kg
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();  // m
  // Inertia tensor about the COG in vehicle axes, kg m^2. The off-diagonal entries are the tensor
  // components (ixy = -integral of x y dm), not the products of inertia.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();
};

// Throws core::InvalidParameter naming the value if mass <= 0, any entry is not finite, or the
// inertia tensor is not symmetric positive definite.
void validate(const RigidBodyProperties& body);

// 6 x 6 mass matrix about the COG: diag(m, m, m) and the inertia tensor.
Eigen::Matrix<double, 6, 6> mass_matrix(const RigidBodyProperties& body);

// 6 x 6 map from COG motion [u; theta] to the motion of a point at `point`: [I, -[r]x; 0, I].
Eigen::Matrix<double, 6, 6> point_map(const Eigen::Vector3d& cog, const Eigen::Vector3d& point);

class RigidBody : public core::LinearStructureModel {
 public:
  RigidBody();
  void declare(core::VariableTable& table) override;
  void setup(const core::ModelContext& context) override;

 private:
  double mass_ = 1.0;
  std::array<double, 3> cog_{};
  double ixx_ = 1.0, iyy_ = 1.0, izz_ = 1.0, ixy_ = 0.0, ixz_ = 0.0, iyz_ = 0.0;
  std::array<std::array<double, 3>, kMaxPorts> port_xyz_{};
  bool gravity_ = true;
  std::vector<core::Port> ports_;
};

}  // namespace mowersim::rigid_body
