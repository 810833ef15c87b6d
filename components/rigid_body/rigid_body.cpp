#include "components/rigid_body/rigid_body.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>

namespace mowersim::rigid_body {

namespace {
std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}
}  // namespace

void validate(const RigidBodyProperties& body) {
  if (!std::isfinite(body.mass) || body.mass <= 0.0) {
    throw core::InvalidParameter("mass must be positive and finite, got " + number(body.mass));
  }
  if (!body.cog.allFinite()) throw core::InvalidParameter("cog_x/cog_y/cog_z must be finite");
  if (!body.inertia.allFinite()) throw core::InvalidParameter("inertia entries must be finite");
  Eigen::LLT<Eigen::Matrix3d> llt(body.inertia);
  if (llt.info() != Eigen::Success || body.inertia.diagonal().minCoeff() <= 0.0) {
    std::ostringstream s;
    s << "inertia tensor (ixx iyy izz ixy ixz iyz) = (" << body.inertia(0, 0) << " "
      << body.inertia(1, 1) << " " << body.inertia(2, 2) << " " << body.inertia(0, 1) << " "
      << body.inertia(0, 2) << " " << body.inertia(1, 2) << ") kg m^2 is not positive definite";
    throw core::InvalidParameter(s.str());
  }
}

Eigen::Matrix<double, 6, 6> mass_matrix(const RigidBodyProperties& body) {
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  m.topLeftCorner<3, 3>() = body.mass * Eigen::Matrix3d::Identity();
  m.bottomRightCorner<3, 3>() = body.inertia;
  return m;
}

Eigen::Matrix<double, 6, 6> point_map(const Eigen::Vector3d& cog, const Eigen::Vector3d& point) {
  const Eigen::Vector3d r = point - cog;
  Eigen::Matrix3d skew;
  skew << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  Eigen::Matrix<double, 6, 6> t = Eigen::Matrix<double, 6, 6>::Identity();
  t.topRightCorner<3, 3>() = -skew;
  return t;
}

RigidBody::RigidBody() {
  ports_.resize(kMaxPorts);
  for (int k = 0; k < kMaxPorts; ++k) ports_[k].name = "p" + std::to_string(k + 1);
}

void RigidBody::declare(core::VariableTable& table) {
  table.parameter("mass", mass_, "kg", "Mass of the body");
  table.parameter("cog_x", cog_[0], "m", "Centre of gravity, x (forward)");
  table.parameter("cog_y", cog_[1], "m", "Centre of gravity, y (left)");
  table.parameter("cog_z", cog_[2], "m", "Centre of gravity, z (up)");
  table.parameter("ixx", ixx_, "kg.m2", "Moment of inertia about x through the COG");
  table.parameter("iyy", iyy_, "kg.m2", "Moment of inertia about y through the COG");
  table.parameter("izz", izz_, "kg.m2", "Moment of inertia about z through the COG");
  table.parameter("ixy", ixy_, "kg.m2", "Inertia tensor entry xy (= -integral x y dm)");
  table.parameter("ixz", ixz_, "kg.m2", "Inertia tensor entry xz (= -integral x z dm)");
  table.parameter("iyz", iyz_, "kg.m2", "Inertia tensor entry yz (= -integral y z dm)");
  table.parameter("gravity", gravity_, "Apply gravity (9.80665 m/s2 along -z) to the body");
  static const char* kAxis[] = {"x", "y", "z"};
  for (int k = 0; k < kMaxPorts; ++k) {
    for (int i = 0; i < 3; ++i) {
      table.parameter(ports_[k].name + "_" + kAxis[i], port_xyz_[k][i], "m",
                      "Position of port " + ports_[k].name + " along " + kAxis[i]);
    }
  }
  static const char* kDof[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  static const char* kUnit[] = {"m", "m", "m", "rad", "rad", "rad"};
  std::vector<std::string> names, units, descriptions;
  for (int i = 0; i < 6; ++i) {
    names.push_back(std::string("cog.") + kDof[i]);
    units.push_back(kUnit[i]);
  }
  for (int k = 0; k < kMaxPorts; ++k) descriptions.push_back("port " + ports_[k].name);
  declare_structure(table, names, units, ports_, descriptions, /*may_damp=*/false);
}

void RigidBody::setup(const core::ModelContext&) {
  RigidBodyProperties body;
  body.mass = mass_;
  body.cog = Eigen::Vector3d(cog_[0], cog_[1], cog_[2]);
  body.inertia << ixx_, ixy_, ixz_, ixy_, iyy_, iyz_, ixz_, iyz_, izz_;
  validate(body);
  static const char* kAxis[] = {"x", "y", "z"};
  core::StructuralModel s;
  s.mass = mass_matrix(body).sparseView();
  s.stiffness.resize(6, 6);
  s.nodes = {body.cog};
  std::vector<core::SparseMatrix> maps;
  for (int k = 0; k < kMaxPorts; ++k) {
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(port_xyz_[k][i])) {
        throw core::InvalidParameter(ports_[k].name + "_" + kAxis[i] + " must be finite");
      }
    }
    ports_[k].position = Eigen::Vector3d(port_xyz_[k][0], port_xyz_[k][1], port_xyz_[k][2]);
    const Eigen::Matrix<double, 6, 6> t = point_map(body.cog, ports_[k].position);
    // Keep the full pattern of the map (the lever arm terms may be zero for this position).
    std::vector<Eigen::Triplet<double>> trip;
    for (int r = 0; r < 6; ++r) trip.emplace_back(r, r, 1.0);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (r != c) trip.emplace_back(r, 3 + c, t(r, 3 + c));
    core::SparseMatrix tk(6, 6);
    tk.setFromTriplets(trip.begin(), trip.end());
    maps.push_back(std::move(tk));
  }
  // Full 6x6 pattern of the inertia block so the declared dependencies do not hinge on values.
  std::vector<Eigen::Triplet<double>> mt;
  const Eigen::Matrix<double, 6, 6> md = mass_matrix(body);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      if (r == c || (r >= 3 && c >= 3)) mt.emplace_back(r, c, md(r, c));
  s.mass.setFromTriplets(mt.begin(), mt.end());
  assemble(std::move(s), std::move(maps), gravity_ ? kStandardGravity : 0.0);
}

}  // namespace mowersim::rigid_body
