#include "master/cli/checks.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "master/cli/commands.hpp"

namespace mowersim::cli {

namespace {

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

std::string point(const Eigen::Vector3d& p) {
  return format("(%.4g, %.4g, %.4g) m", p.x(), p.y(), p.z());
}

}  // namespace

void check_input_file(const std::filesystem::path& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw std::runtime_error("cannot read " + what + " " + path.string() + ": it is a folder");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot read " + what + " " + path.string() + ": " +
                             std::strerror(errno));
  }
}

void check_output_folder(const std::filesystem::path& folder) {
  const std::string where = "output folder " + folder.string();
  std::error_code ec;
  if (std::filesystem::exists(folder, ec) && !std::filesystem::is_directory(folder, ec)) {
    throw std::runtime_error(where + " cannot be written: it exists and is not a folder");
  }
  std::filesystem::create_directories(folder, ec);
  if (ec) throw std::runtime_error(where + " cannot be created: " + ec.message());
  const std::string probe =
      (folder / (".mowersim-write-check." + std::to_string(static_cast<long>(::getpid()))))
          .string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) throw std::runtime_error(where + " cannot be written: " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

void check_stop_time(double stop_time, double step) {
  if (!(stop_time > 0.0) || !std::isfinite(stop_time)) {
    throw UsageError(format("--stop-time must be positive, got %g s", stop_time));
  }
  if (!(step > 0.0) || step > stop_time) {
    throw UsageError(format("--step must be in (0, stop time %g s], got %g s", stop_time, step));
  }
  const double steps = stop_time / step;
  const double whole = std::round(steps);
  if (std::abs(steps - whole) > 1e-9 * std::max(1.0, steps)) {
    const double below = std::floor(steps) * step, above = std::ceil(steps) * step;
    throw UsageError(format("--stop-time %g s is not a multiple of --step %g s", stop_time, step) +
                     format(" (%.4g steps); outputs and co-simulation steps are every --step, so "
                            "the run would end at %g s: give --stop-time %g",
                            steps, below, below) +
                     format(" or %g s, or a --step that divides it", above));
  }
}

std::vector<std::string> check_joint_offsets(const system::SystemSpec& spec,
                                             const coupling::Assembly& assembly,
                                             bool accept_offsets) {
  std::vector<std::string> warnings;
  auto position = [&](const system::PortRef& r) {
    const coupling::Subsystem& s = assembly.subsystem(r.component);
    return s.ports()[s.port_index(r.port)].position;
  };
  for (const auto& j : spec.joints) {
    if (j.a.is_ground() || j.b.is_ground() || j.type == system::JointType::rod) continue;
    const bool pivot =
        j.type == system::JointType::spherical || j.type == system::JointType::revolute;
    const double limit = pivot ? kPivotTolerance : kRigidOffsetLimit;
    const Eigen::Vector3d pa = position(j.a), pb = position(j.b);
    const double distance = (pb - pa).norm();
    if (!(distance > limit)) continue;
    const std::string a = j.a.component + "." + j.a.port, b = j.b.component + "." + j.b.port;
    std::string what = spec.file.string() + ":" + std::to_string(j.line) + ": " +
                       system::joint_type_name(j.type) + " joint '" + j.name + "': ports " + a + " at " +
                       point(pa) + " and " + b + " at " + point(pb) + " are " +
                       format("%.4g m", distance) + " apart in the reference pose";
    if (accept_offsets) {
      warnings.push_back(what + "; accepted (--accept-offsets): " +
                         (pivot ? "the joint acts at " + b + ", carried rigidly by " + j.a.component
                                : j.b.component + " is held rigidly at that offset from " + a));
      continue;
    }
    throw std::runtime_error(what + format(" (more than %g m", limit) + " for a " +
                             system::joint_type_name(j.type) +
                             " joint); place the ports at the same point (their position "
                             "parameters: mowersim info " +
                             spec.file.string() + "), or pass --accept-offsets to keep " +
                             (pivot ? "the pivot at " + b + " on a rigid arm from " + a
                                    : std::string("the rigid offset")));
  }
  return warnings;
}

}  // namespace mowersim::cli
