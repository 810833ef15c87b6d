// Structured quadrilateral mesh of a horizontal rectangular plate, optional rectangular holes,
// and the named interface regions whose centroids select the Craig-Bampton interface nodes.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "components/plate/shell.hpp"

namespace mowersim::plate {

// Plate coordinates: (x, y) in m measured from the plate corner `PlateSpec::origin` along the
// global x and y axes (the plate is horizontal, its mid-surface at z = origin.z()).
using PlanePoint = Eigen::Vector2d;

// A named connection region given as a simple polygon in plate coordinates (vertices in order,
// either orientation, not closed: the last vertex connects to the first). Rectangles are made
// with `rectangle_region`.
struct Region {
  std::string name;
  std::vector<PlanePoint> polygon;
};

// Axis-parallel rectangle given by its centre and side lengths (m), as a 4-vertex region.
Region rectangle_region(std::string name, const PlanePoint& centre, double size_x, double size_y);

// Area centroid of a simple polygon (shoelace formula). Throws std::invalid_argument for fewer
// than three vertices or zero area.
PlanePoint polygon_centroid(const std::vector<PlanePoint>& polygon);

// Axis-parallel rectangular opening in plate coordinates: elements whose centre lies inside
// are removed (so the opening is resolved to the element size).
struct RectHole {
  PlanePoint min;
  PlanePoint max;
};

// Everything that defines the plate model.
struct PlateSpec {
  double length_x = 1.0;                             // plate size along x, m
  double width_y = 1.0;                              // plate size along y, m
  double thickness = 0.004;                          // t, m
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // global position of corner (0, 0), m
  int nx = 10;                                       // elements along x
  int ny = 10;                                       // elements along y
  Material material;
  double drilling_ratio = 1e-3;  // see ShellSection
  std::vector<RectHole> holes;
  std::vector<Region> regions;  // interface regions, in DOF order
};

// Throws std::invalid_argument naming the offending field if the spec is unusable (sizes,
// element counts, material, regions outside the plate, duplicate region names).
void validate(const PlateSpec& spec);

struct PlateMesh {
  std::vector<Eigen::Vector3d> nodes;     // global coordinates, m
  std::vector<std::array<int, 4>> quads;  // counter-clockwise node indices
};

// Structured nx x ny mesh of the rectangle, holes removed and unused nodes dropped (node
// numbering stays row-major in y then x order among the remaining nodes).
// Throws std::invalid_argument (via validate) for a bad spec.
PlateMesh generate_mesh(const PlateSpec& spec);

// One interface node per region: the mesh node nearest to the region's centroid.
struct InterfacePoint {
  std::string region;
  PlanePoint centroid;    // plate coordinates, m
  int node = -1;          // index into PlateMesh::nodes
  double distance = 0.0;  // from centroid to the node, m
};

// Throws std::invalid_argument if two regions select the same node (refine the mesh).
std::vector<InterfacePoint> find_interface_nodes(const PlateSpec& spec, const PlateMesh& mesh);

}  // namespace mowersim::plate
