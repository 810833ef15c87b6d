#include "components/beam/section.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mowersim::beam {
namespace {

// Throws std::invalid_argument "<where>: <name> = <value> <reason>".
[[noreturn]] void throw_invalid(const std::string& where, const std::string& name, double value,
                                const std::string& reason) {
  std::ostringstream message;
  message.precision(17);
  message << where << ": " << name << " = " << value << " " << reason;
  throw std::invalid_argument(message.str());
}

void require_positive(const std::string& where, const std::string& name, double value) {
  // !(value > 0) also rejects NaN.
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw_invalid(where, name, value, "must be finite and > 0");
  }
}

void require_poisson_ratio(const std::string& where, double poisson_ratio) {
  if (!(poisson_ratio >= 0.0 && poisson_ratio < 0.5)) {
    throw_invalid(where, "poisson_ratio", poisson_ratio, "must satisfy 0 <= nu < 0.5");
  }
}

}  // namespace

void validate(const SectionProperties& section) {
  const std::string where = "SectionProperties";
  require_positive(where, "area", section.area);
  require_positive(where, "iy", section.iy);
  require_positive(where, "iz", section.iz);
  require_positive(where, "torsion_constant", section.torsion_constant);
  require_positive(where, "polar_moment", section.polar_moment);
  require_positive(where, "shear_coefficient_y", section.shear_coefficient_y);
  require_positive(where, "shear_coefficient_z", section.shear_coefficient_z);
  // A shear coefficient above 1 would make the section stiffer in shear than a uniform shear
  // stress distribution allows; it indicates swapped or mistyped inputs.
  if (section.shear_coefficient_y > 1.0) {
    throw_invalid(where, "shear_coefficient_y", section.shear_coefficient_y, "must be <= 1");
  }
  if (section.shear_coefficient_z > 1.0) {
    throw_invalid(where, "shear_coefficient_z", section.shear_coefficient_z, "must be <= 1");
  }
}

RectangularTube::RectangularTube(double width, double height, double wall_thickness)
    : width_(width), height_(height), wall_thickness_(wall_thickness) {
  const std::string where = "RectangularTube";
  require_positive(where, "width", width);
  require_positive(where, "height", height);
  require_positive(where, "wall_thickness", wall_thickness);
  if (wall_thickness >= 0.5 * width) {
    throw_invalid(where, "wall_thickness", wall_thickness,
                  "must be < width / 2 = " + std::to_string(0.5 * width));
  }
  if (wall_thickness >= 0.5 * height) {
    throw_invalid(where, "wall_thickness", wall_thickness,
                  "must be < height / 2 = " + std::to_string(0.5 * height));
  }
}

double RectangularTube::area() const {
  const double inner_width = width_ - 2.0 * wall_thickness_;
  const double inner_height = height_ - 2.0 * wall_thickness_;
  return width_ * height_ - inner_width * inner_height;
}

double RectangularTube::iy() const {
  const double inner_width = width_ - 2.0 * wall_thickness_;
  const double inner_height = height_ - 2.0 * wall_thickness_;
  return (width_ * std::pow(height_, 3) - inner_width * std::pow(inner_height, 3)) / 12.0;
}

double RectangularTube::iz() const {
  const double inner_width = width_ - 2.0 * wall_thickness_;
  const double inner_height = height_ - 2.0 * wall_thickness_;
  return (height_ * std::pow(width_, 3) - inner_height * std::pow(inner_width, 3)) / 12.0;
}

double RectangularTube::torsion_constant() const {
  // Bredt-Batho: constant shear flow q = T / (2 Am) round the midline, twist rate
  // T pm / (4 Am^2 G t)  =>  J = 4 Am^2 t / pm.
  const double midline_width = width_ - wall_thickness_;
  const double midline_height = height_ - wall_thickness_;
  const double enclosed_area = midline_width * midline_height;
  const double midline_perimeter = 2.0 * (midline_width + midline_height);
  return 4.0 * enclosed_area * enclosed_area * wall_thickness_ / midline_perimeter;
}

double RectangularTube::polar_moment() const { return iy() + iz(); }

double cowper_box_shear_coefficient(double web_depth, double flange_width, double poisson_ratio) {
  require_positive("cowper_box_shear_coefficient", "web_depth", web_depth);
  require_positive("cowper_box_shear_coefficient", "flange_width", flange_width);
  require_poisson_ratio("cowper_box_shear_coefficient", poisson_ratio);
  const double nu = poisson_ratio;
  // Equal flange and web thickness: m = (w t1) / (d t) = w / d, n = w / d.
  const double m = flange_width / web_depth;
  const double n = flange_width / web_depth;
  const double numerator = 10.0 * (1.0 + nu) * (1.0 + 3.0 * m) * (1.0 + 3.0 * m);
  const double denominator = (12.0 + 72.0 * m + 150.0 * m * m + 90.0 * m * m * m) +
                             nu * (11.0 + 66.0 * m + 135.0 * m * m + 90.0 * m * m * m) +
                             10.0 * n * n * ((3.0 + nu) * m + 3.0 * m * m);
  return numerator / denominator;
}

double RectangularTube::shear_coefficient_y(double poisson_ratio) const {
  // Shear force along y: the webs are the two walls parallel to y (depth b - t), the flanges the
  // two walls parallel to z (width h - t).
  return cowper_box_shear_coefficient(width_ - wall_thickness_, height_ - wall_thickness_,
                                      poisson_ratio);
}

double RectangularTube::shear_coefficient_z(double poisson_ratio) const {
  return cowper_box_shear_coefficient(height_ - wall_thickness_, width_ - wall_thickness_,
                                      poisson_ratio);
}

SectionProperties RectangularTube::properties(double poisson_ratio) const {
  SectionProperties section;
  section.area = area();
  section.iy = iy();
  section.iz = iz();
  section.torsion_constant = torsion_constant();
  section.polar_moment = polar_moment();
  section.shear_coefficient_y = shear_coefficient_y(poisson_ratio);
  section.shear_coefficient_z = shear_coefficient_z(poisson_ratio);
  return section;
}

}  // namespace mowersim::beam
