#include "components/plate/mesh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace mowersim::plate {

Region rectangle_region(std::string name, const PlanePoint& centre, double size_x, double size_y) {
  const double hx = 0.5 * size_x, hy = 0.5 * size_y;
  return Region{std::move(name),
                {centre + PlanePoint(-hx, -hy), centre + PlanePoint(hx, -hy),
                 centre + PlanePoint(hx, hy), centre + PlanePoint(-hx, hy)}};
}

PlanePoint polygon_centroid(const std::vector<PlanePoint>& polygon) {
  if (polygon.size() < 3) {
    throw std::invalid_argument("polygon_centroid: a polygon needs at least 3 vertices");
  }
  // Shoelace: A = 1/2 sum (x_i y_{i+1} - x_{i+1} y_i),
  // C = 1/(6A) sum (p_i + p_{i+1}) (x_i y_{i+1} - x_{i+1} y_i).
  double twice_area = 0.0;
  PlanePoint acc = PlanePoint::Zero();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const PlanePoint& p = polygon[i];
    const PlanePoint& q = polygon[(i + 1) % polygon.size()];
    const double cross = p.x() * q.y() - q.x() * p.y();
    twice_area += cross;
    acc += (p + q) * cross;
  }
  // Compare the area with the bounding box to decide "zero" in a scale-free way.
  Eigen::AlignedBox2d box;
  for (const PlanePoint& p : polygon) box.extend(p);
  const double box_area = box.sizes().prod();
  if (!(std::abs(twice_area) > 1e-12 * box_area) || box_area == 0.0) {
    throw std::invalid_argument("polygon_centroid: polygon has zero area");
  }
  return acc / (3.0 * twice_area);
}

void validate(const PlateSpec& spec) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("plate spec: " + what);
  };
  if (!(spec.length_x > 0.0) || !std::isfinite(spec.length_x)) fail("length_x must be > 0 m");
  if (!(spec.width_y > 0.0) || !std::isfinite(spec.width_y)) fail("width_y must be > 0 m");
  if (!spec.origin.allFinite()) fail("origin must be finite");
  if (spec.nx < 1 || spec.ny < 1) fail("nx and ny must be >= 1");
  if (static_cast<long long>(spec.nx + 1) * (spec.ny + 1) > 20'000'000) {
    fail("mesh too large (nx, ny)");
  }
  ShellSection(spec.material, spec.thickness, spec.drilling_ratio);  // throws if bad
  std::set<std::string> names;
  for (const Region& r : spec.regions) {
    if (r.name.empty()) fail("region with an empty name");
    if (!names.insert(r.name).second) fail("duplicate region name '" + r.name + "'");
    for (const PlanePoint& p : r.polygon) {
      if (!p.allFinite() || p.x() < 0.0 || p.y() < 0.0 || p.x() > spec.length_x ||
          p.y() > spec.width_y) {
        fail("region '" + r.name + "' has a vertex outside the plate");
      }
    }
    try {
      polygon_centroid(r.polygon);
    } catch (const std::invalid_argument& e) {
      fail("region '" + r.name + "': " + e.what());
    }
  }
  for (const RectHole& h : spec.holes) {
    if (!(h.min.x() < h.max.x() && h.min.y() < h.max.y())) fail("hole with min >= max");
  }
}

PlateMesh generate_mesh(const PlateSpec& spec) {
  validate(spec);
  const double dx = spec.length_x / spec.nx;
  const double dy = spec.width_y / spec.ny;
  const int nodes_x = spec.nx + 1;
  const auto grid = [nodes_x](int i, int j) { return j * nodes_x + i; };

  std::vector<std::array<int, 4>> quads;
  std::vector<int> used(static_cast<std::size_t>(nodes_x) * (spec.ny + 1), 0);
  for (int j = 0; j < spec.ny; ++j) {
    for (int i = 0; i < spec.nx; ++i) {
      const PlanePoint centre((i + 0.5) * dx, (j + 0.5) * dy);
      bool in_hole = false;
      for (const RectHole& h : spec.holes) {
        in_hole = in_hole || (centre.x() > h.min.x() && centre.x() < h.max.x() &&
                              centre.y() > h.min.y() && centre.y() < h.max.y());
      }
      if (in_hole) continue;
      const std::array<int, 4> q = {grid(i, j), grid(i + 1, j), grid(i + 1, j + 1), grid(i, j + 1)};
      for (int n : q) used[n] = 1;
      quads.push_back(q);
    }
  }
  if (quads.empty()) throw std::invalid_argument("plate spec: holes remove every element");

  PlateMesh mesh;
  std::vector<int> new_index(used.size(), -1);
  for (int j = 0; j <= spec.ny; ++j) {
    for (int i = 0; i <= spec.nx; ++i) {
      const int g = grid(i, j);
      if (!used[g]) continue;
      new_index[g] = static_cast<int>(mesh.nodes.size());
      mesh.nodes.push_back(spec.origin + Eigen::Vector3d(i * dx, j * dy, 0.0));
    }
  }
  mesh.quads.reserve(quads.size());
  for (const auto& q : quads) {
    mesh.quads.push_back({new_index[q[0]], new_index[q[1]], new_index[q[2]], new_index[q[3]]});
  }
  return mesh;
}

std::vector<InterfacePoint> find_interface_nodes(const PlateSpec& spec, const PlateMesh& mesh) {
  std::vector<InterfacePoint> result;
  std::set<int> taken;
  for (const Region& region : spec.regions) {
    InterfacePoint p;
    p.region = region.name;
    p.centroid = polygon_centroid(region.polygon);
    const Eigen::Vector2d global = p.centroid + spec.origin.head<2>();
    p.distance = std::numeric_limits<double>::infinity();
    // Linear search: at most a few 1e5 nodes times 20 regions, negligible next to the solve.
    for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
      const double d = (mesh.nodes[n].head<2>() - global).norm();
      if (d < p.distance) {
        p.distance = d;
        p.node = static_cast<int>(n);
      }
    }
    if (!taken.insert(p.node).second) {
      throw std::invalid_argument("interface regions: region '" + region.name +
                                  "' selects a node already used by another region; refine "
                                  "the mesh or move the region");
    }
    result.push_back(p);
  }
  return result;
}

}  // namespace mowersim::plate
