// From a plate description to its Craig-Bampton resource: mesh, assembly, interface nodes,
// reduction, and the MTR 122 central plate (geometry and reasons in docs/plate.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "components/core/structure.hpp"
#include "components/plate/craig_bampton.hpp"
#include "components/plate/mesh.hpp"
#include "components/plate/resource.hpp"

namespace mowersim::plate {

struct PlateReduction {
  PlateSpec spec;
  PlateMesh mesh;
  core::StructuralModel full;             // unreduced FE model
  std::vector<InterfacePoint> interface;  // one per region, in region order
  CraigBamptonResult reduction;
};

// Mesh, assemble, pick the interface nodes (nearest to each region centroid) and reduce with
// `num_modes` fixed-interface modes. Throws std::invalid_argument for a bad spec (no regions,
// two regions on one node, ...), std::runtime_error for solver failures.
PlateReduction reduce_plate(const PlateSpec& spec, int num_modes, bool keep_basis = false);

// The resource form of a reduction (metadata "source" = describe(spec)).
ReducedResource to_resource(const PlateReduction& reduction);

// JSON description of the plate (geometry, mesh, material, regions) for the metadata.
nlohmann::json describe(const PlateSpec& spec);

// MTR 122 central plate: 0.72 m x 0.64 m x 4 mm steel, corner at (0.80, -0.32, 0.352) m in the
// vehicle frame (origin at the rear end of the longerons on the centre line, on the ground;
// x forward, y left, z up), 20 mm elements, a 120 mm square opening for the engine's vertical
// PTO shaft, 16 weld and 4 bolt regions (mtr122_regions).
PlateSpec mtr122_plate();

// The 20 interface regions of the MTR 122 plate for a plate of the given size (plate
// coordinates): weld_L1..weld_L8 and weld_R1..weld_R8 (40 x 40 mm stitches over the left and
// right longeron, centre 20 mm in from the edge, numbered from the rear, pitch length_x/8),
// then bolt_RR, bolt_RL, bolt_FR, bolt_FL (30 x 30 mm around the engine's bolt pattern,
// 400 x 330 mm, centred on the plate).
std::vector<Region> mtr122_regions(double length_x, double width_y);

// Sets the MTR 122 opening and regions on a plate of any size (spec.length_x, spec.width_y):
// used after changing the size of mtr122_plate().
void apply_mtr122_layout(PlateSpec& spec);

// Default number of retained fixed-interface modes for the MTR 122 resource.
inline constexpr int kMtr122DefaultModes = 30;

// Builds the MTR 122 plate, reduces it and writes the resource folder `dir`.
// Throws as reduce_plate and write_resource.
void make_mtr122_resource(const std::string& dir, int num_modes = kMtr122DefaultModes);

}  // namespace mowersim::plate
