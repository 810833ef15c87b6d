#include "components/beam/builder.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mowersim::beam {
namespace {

[[noreturn]] void throw_invalid(const std::string& name, double value, const std::string& reason) {
  std::ostringstream message;
  message.precision(17);
  message << "build_beam: " << name << " = " << value << " " << reason;
  throw std::invalid_argument(message.str());
}

void validate(const BeamProperties& properties, int num_elements) {
  if (num_elements < 1) {
    throw_invalid("num_elements", num_elements, "must be >= 1");
  }
  if (!(properties.length > 0.0) || !std::isfinite(properties.length)) {
    throw_invalid("length", properties.length, "must be finite and > 0");
  }
  const double direction_norm = properties.direction.norm();
  if (!(direction_norm > 0.0) || !std::isfinite(direction_norm)) {
    throw_invalid("|direction|", direction_norm, "must be finite and > 0");
  }
  if (!properties.start.allFinite()) {
    std::ostringstream message;
    message << "build_beam: start = (" << properties.start.transpose() << ") must be finite";
    throw std::invalid_argument(message.str());
  }
  if (!(properties.rayleigh_alpha >= 0.0) || !std::isfinite(properties.rayleigh_alpha)) {
    throw_invalid("rayleigh_alpha", properties.rayleigh_alpha, "must be finite and >= 0");
  }
  if (!(properties.rayleigh_beta >= 0.0) || !std::isfinite(properties.rayleigh_beta)) {
    throw_invalid("rayleigh_beta", properties.rayleigh_beta, "must be finite and >= 0");
  }
  beam::validate(properties.material);
  beam::validate(properties.section);
}

}  // namespace

core::StructuralModel build_beam(const BeamProperties& properties, int num_elements) {
  validate(properties, num_elements);
  const Eigen::Vector3d direction = properties.direction.normalized();
  const double element_length = properties.length / num_elements;
  const int num_nodes = num_elements + 1;
  const int num_dofs = core::kNodeDofs * num_nodes;

  core::StructuralModel model;
  model.nodes.reserve(num_nodes);
  for (int i = 0; i < num_nodes; ++i) {
    // i * L / N rather than repeated addition, so the last node lands on start + L direction.
    model.nodes.push_back(properties.start + (properties.length * i / num_elements) * direction);
  }
  static const char* const kDofSuffix[core::kNodeDofs] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  model.dof_names.reserve(num_dofs);
  for (int i = 0; i < num_nodes; ++i) {
    // Appends rather than operator+ chains: GCC 12 emits a false -Wrestrict on the latter.
    std::string prefix = "n";
    prefix += std::to_string(i);
    for (const char* suffix : kDofSuffix) {
      std::string name = prefix;
      name += '.';
      name += suffix;
      model.dof_names.push_back(std::move(name));
    }
  }

  // Uniform mesh: every element has the same matrices. Build them once from the nominal
  // element length (node positions only differ from it by rounding).
  const TimoshenkoBeamElement element(Eigen::Vector3d::Zero(), element_length * direction,
                                      properties.section, properties.material,
                                      properties.orientation);
  const Matrix12d element_stiffness = element.stiffness();
  const Matrix12d element_mass = element.mass(properties.mass_form);

  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> stiffness_entries;
  std::vector<Triplet> mass_entries;
  stiffness_entries.reserve(static_cast<size_t>(num_elements) * 144);
  mass_entries.reserve(static_cast<size_t>(num_elements) * 144);
  for (int e = 0; e < num_elements; ++e) {
    const int offset = core::kNodeDofs * e;  // element DOFs are offset .. offset + 11
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 12; ++j) {
        if (element_stiffness(i, j) != 0.0) {
          stiffness_entries.emplace_back(offset + i, offset + j, element_stiffness(i, j));
        }
        if (element_mass(i, j) != 0.0) {
          mass_entries.emplace_back(offset + i, offset + j, element_mass(i, j));
        }
      }
    }
  }
  model.stiffness.resize(num_dofs, num_dofs);
  model.stiffness.setFromTriplets(stiffness_entries.begin(), stiffness_entries.end());
  model.mass.resize(num_dofs, num_dofs);
  model.mass.setFromTriplets(mass_entries.begin(), mass_entries.end());
  model.damping =
      properties.rayleigh_alpha * model.mass + properties.rayleigh_beta * model.stiffness;
  model.damping.makeCompressed();
  return model;
}

}  // namespace mowersim::beam
