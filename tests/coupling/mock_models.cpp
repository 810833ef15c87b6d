#include "tests/coupling/mock_models.hpp"

namespace mowersim::coupling::testing {

SpringMass::SpringMass(double mass, double inertia, const Vector6d& stiffness,
                       const Eigen::Vector3d& position)
    : mass_(mass), inertia_(inertia), stiffness_(stiffness), position_(position) {
  ports_.resize(1);
  ports_[0].name = "p";
}

void SpringMass::declare(core::VariableTable& table) {
  table.parameter("gravity", gravity_, "Apply gravity");
  static const char* kDof[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  static const char* kUnit[] = {"m", "m", "m", "rad", "rad", "rad"};
  std::vector<std::string> names, units;
  for (int i = 0; i < 6; ++i) {
    names.push_back(std::string("c.") + kDof[i]);
    units.push_back(kUnit[i]);
  }
  declare_structure(table, names, units, ports_, {"the mass centre"}, /*may_damp=*/false);
}

void SpringMass::setup(const core::ModelContext&) {
  core::StructuralModel s;
  std::vector<Eigen::Triplet<double>> m, k;
  for (int i = 0; i < 6; ++i) {
    m.emplace_back(i, i, i < 3 ? mass_ : inertia_);
    k.emplace_back(i, i, stiffness_[i]);
  }
  s.mass.resize(6, 6);
  s.mass.setFromTriplets(m.begin(), m.end());
  s.stiffness.resize(6, 6);
  s.stiffness.setFromTriplets(k.begin(), k.end());
  s.nodes = {position_};
  ports_[0].position = position_;
  core::SparseMatrix t(6, 6);
  t.setIdentity();
  assemble(std::move(s), {t}, gravity_ ? 9.80665 : 0.0);
}

std::unique_ptr<Subsystem> spring_mass(const std::string& name, double mass, double inertia,
                                       const Vector6d& stiffness, const Eigen::Vector3d& position,
                                       bool gravity) {
  return std::make_unique<ModelSubsystem>(
      name, std::make_unique<SpringMass>(mass, inertia, stiffness, position),
      std::vector<system::ParameterValue>{}, gravity);
}

}  // namespace mowersim::coupling::testing
