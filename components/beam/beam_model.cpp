#include "components/beam/beam_model.hpp"

#include <stdexcept>

#include "components/beam/builder.hpp"

namespace mowersim::beam {

TimoshenkoBeamModel::TimoshenkoBeamModel(int num_elements, bool sparse_pattern)
    : num_elements_(num_elements), sparse_pattern_(sparse_pattern), lumped_mass_(sparse_pattern) {
  if (num_elements < 1) throw std::invalid_argument("a beam needs at least one element");
  ports_.resize(num_elements + 1);
  for (int i = 0; i <= num_elements; ++i) ports_[i].name = "n" + std::to_string(i);
}

void TimoshenkoBeamModel::declare(core::VariableTable& t) {
  t.parameter("length", length_, "m", "Length of the beam");
  t.parameter("width", width_, "m", "Outer width of the tube section (along the local y axis)");
  t.parameter("height", height_, "m", "Outer height of the tube section (along the local z axis)");
  t.parameter("wall_thickness", wall_thickness_, "m", "Wall thickness of the tube");
  t.parameter("youngs_modulus", youngs_modulus_, "Pa", "Young's modulus E");
  t.parameter("poissons_ratio", poissons_ratio_, "1", "Poisson's ratio; G = E / (2 (1 + nu))");
  t.parameter("density", density_, "kg/m3", "Mass density");
  static const char* kAxis[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    t.parameter(std::string("start_") + kAxis[i], start_[i], "m",
                std::string("Position of node n0, ") + kAxis[i]);
  }
  for (int i = 0; i < 3; ++i) {
    t.parameter(std::string("axis_") + kAxis[i], axis_[i], "1",
                std::string("Direction of the beam axis (normalized), ") + kAxis[i]);
  }
  for (int i = 0; i < 3; ++i) {
    t.parameter(std::string("orientation_") + kAxis[i], orientation_[i], "1",
                std::string("Vector in the local x-z plane that fixes the section's height "
                            "direction, ") +
                    kAxis[i]);
  }
  t.parameter("rayleigh_alpha", rayleigh_alpha_, "1/s", "Mass-proportional damping, C = a M + b K");
  t.parameter("rayleigh_beta", rayleigh_beta_, "s",
              "Stiffness-proportional damping, C = a M + b K");
  t.parameter("gravity", gravity_, "Apply gravity (9.80665 m/s2 along -z) to the beam");
  declare_modal_cutoff(t);
  std::vector<std::string> names, units, descriptions;
  static const char* kDof[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  static const char* kUnit[] = {"m", "m", "m", "rad", "rad", "rad"};
  for (int n = 0; n <= num_elements_; ++n) {
    for (int d = 0; d < 6; ++d) {
      names.push_back("n" + std::to_string(n) + "." + kDof[d]);
      units.push_back(kUnit[d]);
    }
    descriptions.push_back("node n" + std::to_string(n));
  }
  declare_structure(t, names, units, ports_, descriptions, /*may_damp=*/true);
  // Last, so that the value references of the variables above stay as they were.
  t.parameter("shear_modulus", shear_modulus_, "Pa",
              "Shear modulus G of the torsion and shear terms when it is given apart from E "
              "(an effective E for bending); 0: G = E / (2 (1 + nu))");
  // Declared after the states and ports, so that their value references stay as before.
  t.parameter("lumped_mass", lumped_mass_,
              sparse_pattern_
                  ? "Lumped mass with rotary inertia (this FMU declares its sparse Jacobian "
                    "pattern, so it must stay true; TimoshenkoBeam has the consistent mass)"
                  : "Lumped mass with rotary inertia instead of the consistent mass (the "
                    "declared dependencies stay dense: TimoshenkoBeamLumped declares sparse ones)");
  declare_numerical_damping(t);
}

void TimoshenkoBeamModel::setup(const core::ModelContext&) {
  BeamProperties p;
  p.start = Eigen::Vector3d(start_[0], start_[1], start_[2]);
  p.direction = Eigen::Vector3d(axis_[0], axis_[1], axis_[2]);
  p.orientation = Eigen::Vector3d(orientation_[0], orientation_[1], orientation_[2]);
  p.length = length_;
  p.material.youngs_modulus = youngs_modulus_;
  p.material.poisson_ratio = poissons_ratio_;
  p.material.density = density_;
  p.material.shear_modulus_value = shear_modulus_;
  p.rayleigh_alpha = rayleigh_alpha_;
  p.rayleigh_beta = rayleigh_beta_;
  if (sparse_pattern_ && !lumped_mass_) {
    throw core::InvalidParameter(
        "lumped_mass = false: this beam declares the sparse Jacobian pattern of the lumped mass, "
        "which the consistent mass does not fit; use the TimoshenkoBeam FMU for it");
  }
  p.mass_form = lumped_mass_ ? MassForm::kLumped : MassForm::kConsistent;
  core::StructuralModel s;
  try {
    p.section = RectangularTube(width_, height_, wall_thickness_).properties(poissons_ratio_);
    s = build_beam(p, num_elements_);
  } catch (const std::invalid_argument& e) {
    throw core::InvalidParameter(e.what());
  }
  std::vector<core::SparseMatrix> maps;
  for (int n = 0; n <= num_elements_; ++n) {
    ports_[n].position = s.nodes[n];
    core::SparseMatrix t(6, s.num_dofs());
    for (int d = 0; d < 6; ++d) t.insert(d, 6 * n + d) = 1.0;
    maps.push_back(std::move(t));
  }
  assemble(
      std::move(s), std::move(maps), gravity_ ? kStandardGravity : 0.0,
      sparse_pattern_ ? core::InverseMassPattern::kNodeBlocks : core::InverseMassPattern::kDense);
}

}  // namespace mowersim::beam
