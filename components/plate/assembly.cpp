#include "components/plate/assembly.hpp"

#include <string>

namespace mowersim::plate {

core::StructuralModel assemble(const PlateSpec& spec, const PlateMesh& mesh) {
  validate(spec);
  const ShellSection section(spec.material, spec.thickness, spec.drilling_ratio);
  const int n_dofs = core::kNodeDofs * static_cast<int>(mesh.nodes.size());
  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> k_trip, m_trip;
  k_trip.reserve(mesh.quads.size() * 24 * 24);
  m_trip.reserve(mesh.quads.size() * 24 * 24);
  for (const auto& quad : mesh.quads) {
    std::array<Eigen::Vector2d, 4> xy;
    for (int a = 0; a < 4; ++a) xy[a] = mesh.nodes[quad[a]].head<2>();
    const Mitc4Element element(xy, section);
    const ElementMatrix ke = element.stiffness();
    const ElementMatrix me = element.mass();
    for (int a = 0; a < 4; ++a) {
      for (int i = 0; i < 6; ++i) {
        const int row = 6 * quad[a] + i;
        for (int b = 0; b < 4; ++b) {
          for (int j = 0; j < 6; ++j) {
            const int col = 6 * quad[b] + j;
            const double kv = ke(6 * a + i, 6 * b + j);
            const double mv = me(6 * a + i, 6 * b + j);
            if (kv != 0.0) k_trip.emplace_back(row, col, kv);
            if (mv != 0.0) m_trip.emplace_back(row, col, mv);
          }
        }
      }
    }
  }
  core::StructuralModel model;
  model.stiffness.resize(n_dofs, n_dofs);
  model.stiffness.setFromTriplets(k_trip.begin(), k_trip.end());
  model.mass.resize(n_dofs, n_dofs);
  model.mass.setFromTriplets(m_trip.begin(), m_trip.end());
  model.nodes = mesh.nodes;
  model.dof_names.reserve(n_dofs);
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    for (int i = 0; i < 6; ++i) {
      // Appended piecewise: GCC 12 gives a false -Wrestrict for "n" + std::to_string(n) + ...
      std::string name = "n";
      name += std::to_string(n);
      name += '.';
      name += kDofSuffix[i];
      model.dof_names.push_back(std::move(name));
    }
  }
  return model;
}

core::SparseMatrix restrict_dofs(const core::SparseMatrix& a, const std::vector<int>& keep) {
  std::vector<int> map(a.rows(), -1);
  for (std::size_t i = 0; i < keep.size(); ++i) map[keep[i]] = static_cast<int>(i);
  std::vector<Eigen::Triplet<double>> trip;
  for (int col = 0; col < a.outerSize(); ++col) {
    if (map[col] < 0) continue;
    for (core::SparseMatrix::InnerIterator it(a, col); it; ++it) {
      if (map[it.row()] >= 0) trip.emplace_back(map[it.row()], map[col], it.value());
    }
  }
  core::SparseMatrix r(static_cast<int>(keep.size()), static_cast<int>(keep.size()));
  r.setFromTriplets(trip.begin(), trip.end());
  return r;
}

}  // namespace mowersim::plate
