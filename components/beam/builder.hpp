// Mesh builder: a straight, uniform Timoshenko beam as a core::StructuralModel.
#pragma once

#include <Eigen/Core>

#include "components/beam/element.hpp"
#include "components/beam/section.hpp"
#include "components/core/structure.hpp"

namespace mowersim::beam {

struct BeamProperties {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();       // node 0, m
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // axis direction (normalized here)
  // Lies in the local x-z plane; fixes the section axes (see element.hpp). Must not be
  // parallel to `direction`.
  Eigen::Vector3d orientation = Eigen::Vector3d::UnitZ();
  double length = 0.0;        // m
  SectionProperties section;  // e.g. RectangularTube(w, h, t).properties(nu)
  Material material;
  // Rayleigh damping C = rayleigh_alpha M + rayleigh_beta K: alpha in 1/s, beta in s.
  double rayleigh_alpha = 0.0;
  double rayleigh_beta = 0.0;
  MassForm mass_form = MassForm::kConsistent;  // element mass matrix (element.hpp)
};

// Builds num_elements equal elements between start and start + length * direction/|direction|.
// Node i sits at start + i L / N * direction; its DOFs are 6i .. 6i+5 named "n<i>.ux", "n<i>.uy",
// "n<i>.uz", "n<i>.rx", "n<i>.ry", "n<i>.rz". Mass and stiffness are assembled in global axes
// into symmetric sparse matrices; damping = rayleigh_alpha M + rayleigh_beta K (always
// allocated, zero when both factors are zero). No supports: the model is free-free.
// Throws std::invalid_argument naming the parameter and its value when num_elements < 1,
// length is not finite and > 0, direction is zero or not finite, orientation is parallel to
// direction, the rayleigh factors are negative or not finite, or the section or material is
// invalid (E > 0, 0 <= nu < 0.5, density > 0).
core::StructuralModel build_beam(const BeamProperties& properties, int num_elements);

}  // namespace mowersim::beam
