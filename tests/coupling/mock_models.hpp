// Mock components for the coupling tests: plain core::Models, no FMI.
#pragma once

#include <memory>

#include "components/core/linear_structure.hpp"
#include "master/coupling/model_subsystem.hpp"

namespace mowersim::coupling::testing {

// A 6-DOF mass (translational mass `mass`, rotational inertia `inertia` about each axis) on
// diagonal springs `stiffness` (N/m, N m/rad) to the ground, one port "p" at `position`, which is
// also the mass centre. Gravity (9.80665 m/s^2) if the "gravity" parameter is set.
class SpringMass : public core::LinearStructureModel {
 public:
  SpringMass(double mass, double inertia, const Vector6d& stiffness,
             const Eigen::Vector3d& position);
  void declare(core::VariableTable& table) override;
  void setup(const core::ModelContext& context) override;

 private:
  double mass_, inertia_;
  Vector6d stiffness_;
  Eigen::Vector3d position_;
  bool gravity_ = false;
  std::vector<core::Port> ports_;
};

std::unique_ptr<Subsystem> spring_mass(const std::string& name, double mass, double inertia,
                                       const Vector6d& stiffness, const Eigen::Vector3d& position,
                                       bool gravity = false);

}  // namespace mowersim::coupling::testing
