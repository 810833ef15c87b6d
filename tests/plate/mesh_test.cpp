// Mesh generator, region centroids, interface node choice and the MTR 122 layout.
#include <gtest/gtest.h>

#include <set>

#include "components/plate/plate_model.hpp"

namespace mowersim::plate {
namespace {

TEST(PolygonCentroid, MatchesHandComputedValuesInEitherOrientation) {
  // L-shape = 2x1 rectangle (centroid (1, 0.5), area 2) + 1x1 square at (0..1, 1..2)
  // (centroid (0.5, 1.5), area 1): centroid ((2*1 + 0.5)/3, (2*0.5 + 1.5)/3) = (5/6, 5/6).
  std::vector<PlanePoint> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const PlanePoint c = polygon_centroid(l);
  EXPECT_NEAR(c.x(), 5.0 / 6.0, 1e-14);
  EXPECT_NEAR(c.y(), 5.0 / 6.0, 1e-14);
  std::reverse(l.begin(), l.end());
  EXPECT_NEAR((polygon_centroid(l) - c).norm(), 0.0, 1e-14);
  EXPECT_THROW(polygon_centroid({{0, 0}, {1, 1}}), std::invalid_argument);
  EXPECT_THROW(polygon_centroid({{0, 0}, {1, 1}, {2, 2}}), std::invalid_argument);  // no area
}

TEST(PlateMesh, HasStructuredNodesAndRemovesHoleElements) {
  PlateSpec s;
  s.length_x = 0.4;
  s.width_y = 0.2;
  s.nx = 4;
  s.ny = 2;
  s.origin = {1.0, 2.0, 0.3};
  PlateMesh mesh = generate_mesh(s);
  EXPECT_EQ(mesh.nodes.size(), 15u);
  EXPECT_EQ(mesh.quads.size(), 8u);
  EXPECT_NEAR((mesh.nodes.back() - Eigen::Vector3d(1.4, 2.2, 0.3)).norm(), 0.0, 1e-15);
  // A hole over the two left-hand elements (centres (0.05, 0.05), (0.05, 0.15)) removes them
  // and the three nodes on x = 0 that only they use.
  s.holes.push_back({{0.0, 0.0}, {0.1, 0.2}});
  mesh = generate_mesh(s);
  EXPECT_EQ(mesh.quads.size(), 6u);
  EXPECT_EQ(mesh.nodes.size(), 12u);
  for (const auto& q : mesh.quads)
    for (int n : q) EXPECT_LT(n, 12);
}

TEST(PlateMesh, ValidateNamesTheBadField) {
  PlateSpec s;
  s.thickness = 0.0;
  EXPECT_THROW(generate_mesh(s), std::invalid_argument);
  s = PlateSpec{};
  s.nx = 0;
  EXPECT_THROW(generate_mesh(s), std::invalid_argument);
  s = PlateSpec{};
  s.regions = {rectangle_region("a", {0.5, 0.5}, 0.1, 0.1),
               rectangle_region("a", {0.2, 0.2}, 0.1, 0.1)};
  try {
    generate_mesh(s);
    FAIL() << "duplicate region accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate region name 'a'"), std::string::npos);
  }
  s.regions = {rectangle_region("out", {0.99, 0.5}, 0.1, 0.1)};
  EXPECT_THROW(generate_mesh(s), std::invalid_argument);
}

TEST(InterfaceNodes, NearestNodeToCentroidAndDistinctNodes) {
  PlateSpec s;
  s.nx = 10;
  s.ny = 10;  // 0.1 m grid
  // Triangle with centroid (0.34, 0.21): nearest node (0.3, 0.2) = index 2 * 11 + 3.
  s.regions = {Region{"tri", {{0.3, 0.1}, {0.42, 0.23}, {0.3, 0.3}}}};
  const PlanePoint c = polygon_centroid(s.regions[0].polygon);
  EXPECT_NEAR(c.x(), 0.34, 1e-12);
  EXPECT_NEAR(c.y(), 0.21, 1e-12);
  const auto points = find_interface_nodes(s, generate_mesh(s));
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].node, 2 * 11 + 3);
  // Two regions whose centroids round to the same node are refused.
  s.regions.push_back(rectangle_region("near", {0.31, 0.19}, 0.02, 0.02));
  EXPECT_THROW(find_interface_nodes(s, generate_mesh(s)), std::invalid_argument);
}

TEST(Mtr122Plate, HasTwentyRegionsOnDistinctNodesNearTheirCentroids) {
  const PlateSpec spec = mtr122_plate();
  ASSERT_EQ(spec.regions.size(), 20u);
  int welds = 0, bolts = 0;
  for (const Region& r : spec.regions) {
    welds += r.name.rfind("weld_", 0) == 0;
    bolts += r.name.rfind("bolt_", 0) == 0;
  }
  EXPECT_EQ(welds, 16);
  EXPECT_EQ(bolts, 4);
  const PlateMesh mesh = generate_mesh(spec);
  const auto points = find_interface_nodes(spec, mesh);
  std::set<int> nodes;
  for (const auto& p : points) {
    nodes.insert(p.node);
    // Within half an element diagonal (20 mm elements: 14.1 mm) of the centroid.
    EXPECT_LE(p.distance, 0.5 * std::hypot(0.02, 0.02) + 1e-12) << p.region;
  }
  EXPECT_EQ(nodes.size(), 20u);
  // Weld nodes lie on the longeron axes (y = +-0.30 m in vehicle coordinates).
  for (const auto& p : points) {
    if (p.region.rfind("weld_L", 0) == 0) {
      EXPECT_NEAR(mesh.nodes[p.node].y(), 0.30, 1e-12);
    }
    if (p.region.rfind("weld_R", 0) == 0) {
      EXPECT_NEAR(mesh.nodes[p.node].y(), -0.30, 1e-12);
    }
  }
}

}  // namespace
}  // namespace mowersim::plate
