#include "components/beam/section.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace mowersim::beam {
namespace {

using ::testing::HasSubstr;

// Closed-form quantities compared with an algebraically different closed form: only rounding
// separates them (a few ulps of the largest term), so 1e-12 relative.
constexpr double kRoundoff = 1e-12;

// Tube used throughout: 40 mm wide (local y), 60 mm high (local z), 3 mm wall.
constexpr double kWidth = 0.040;
constexpr double kHeight = 0.060;
constexpr double kWall = 0.003;

TEST(RectangularTube, AreaAndSecondMomentsMatchWallByWallSum) {
  const RectangularTube tube(kWidth, kHeight, kWall);
  // Independent reference: two horizontal walls (full width, thickness t, centroid at
  // z = +-(h - t)/2) and two vertical walls (thickness t, clear height h - 2t), with the
  // parallel-axis theorem.
  const double b = kWidth, h = kHeight, t = kWall;
  const double flange_area = b * t;
  const double web_area = t * (h - 2 * t);
  const double area = 2 * flange_area + 2 * web_area;
  const double iy = 2 * (b * t * t * t / 12 + flange_area * std::pow((h - t) / 2, 2)) +
                    2 * (t * std::pow(h - 2 * t, 3) / 12);
  const double iz = 2 * (t * b * b * b / 12) +
                    2 * ((h - 2 * t) * t * t * t / 12 + web_area * std::pow((b - t) / 2, 2));
  EXPECT_NEAR(tube.area(), area, kRoundoff * area);
  EXPECT_NEAR(tube.iy(), iy, kRoundoff * iy);
  EXPECT_NEAR(tube.iz(), iz, kRoundoff * iz);
  EXPECT_NEAR(tube.polar_moment(), iy + iz, kRoundoff * (iy + iz));
  // Taller than wide: stiffer about y (vertical bending).
  EXPECT_GT(tube.iy(), tube.iz());
}

TEST(RectangularTube, TorsionConstantMatchesRoarkHollowRectangle) {
  const RectangularTube tube(kWidth, kHeight, kWall);
  // Roark's Formulas for Stress and Strain (7th ed., Table 10.7, hollow rectangle, walls t and
  // t1): K = 2 t t1 (a - t)^2 (b - t1)^2 / (a t + b t1 - t^2 - t1^2), a, b outer sides.
  const double a = kWidth, b = kHeight, t = kWall, t1 = kWall;
  const double roark =
      2 * t * t1 * std::pow(a - t, 2) * std::pow(b - t1, 2) / (a * t + b * t1 - t * t - t1 * t1);
  EXPECT_NEAR(tube.torsion_constant(), roark, kRoundoff * roark);
  // A closed tube is far stiffer in torsion than its walls as open strips (sum b t^3 / 3).
  const double open_strips = (2 * (a - t) + 2 * (b - t)) * t * t * t / 3;
  EXPECT_GT(tube.torsion_constant(), 50 * open_strips);
}

TEST(RectangularTube, CowperShearCoefficientMatchesPublishedLimits) {
  const double nu = 0.3;
  // Thin square box (m = n = 1): 10 * 1.3 * 16 / (324 + 0.3 * 302 + 10 * (3.3 + 3))
  // = 208 / 477.6, evaluated by hand from Cowper (1966) Table 1.
  EXPECT_NEAR(cowper_box_shear_coefficient(1.0, 1.0, nu), 208.0 / 477.6, kRoundoff);
  // Vanishing flanges (m -> 0): two webs are two rectangles; Cowper's rectangle value
  // 10 (1 + nu) / (12 + 11 nu). With m = 1e-9 the neglected terms are O(m) = 1e-9.
  EXPECT_NEAR(cowper_box_shear_coefficient(1.0, 1e-9, nu), 10 * (1 + nu) / (12 + 11 * nu), 1e-8);
  // The tube: webs along the shear force carry it; shear along z (tall webs) is stiffer.
  const RectangularTube tube(kWidth, kHeight, kWall);
  EXPECT_DOUBLE_EQ(tube.shear_coefficient_z(nu),
                   cowper_box_shear_coefficient(kHeight - kWall, kWidth - kWall, nu));
  EXPECT_DOUBLE_EQ(tube.shear_coefficient_y(nu),
                   cowper_box_shear_coefficient(kWidth - kWall, kHeight - kWall, nu));
  EXPECT_GT(tube.shear_coefficient_z(nu), tube.shear_coefficient_y(nu));
  // Thin-walled theory: A_web / A is the classic rough estimate of kappa for a box; Cowper's
  // value lies within 20 % of it for this tube (a plausibility bound, not a reference).
  const double web_fraction = 2 * (kHeight - kWall) * kWall / tube.area();
  EXPECT_NEAR(tube.shear_coefficient_z(nu), web_fraction, 0.2 * web_fraction);
}

TEST(RectangularTube, PropertiesBundleEveryConstant) {
  const RectangularTube tube(kWidth, kHeight, kWall);
  const SectionProperties p = tube.properties(0.29);
  EXPECT_EQ(p.area, tube.area());
  EXPECT_EQ(p.iy, tube.iy());
  EXPECT_EQ(p.iz, tube.iz());
  EXPECT_EQ(p.torsion_constant, tube.torsion_constant());
  EXPECT_EQ(p.polar_moment, tube.polar_moment());
  EXPECT_EQ(p.shear_coefficient_y, tube.shear_coefficient_y(0.29));
  EXPECT_EQ(p.shear_coefficient_z, tube.shear_coefficient_z(0.29));
  EXPECT_NO_THROW(validate(p));
}

// Expects construction to throw std::invalid_argument whose message contains `fragment`.
void expect_tube_rejected(double width, double height, double wall, const char* fragment) {
  try {
    RectangularTube tube(width, height, wall);
    ADD_FAILURE() << "no exception for " << width << ", " << height << ", " << wall;
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr(fragment));
  }
}

TEST(RectangularTube, RejectsInvalidDimensionsNamingTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expect_tube_rejected(0.0, kHeight, kWall, "width = 0");
  expect_tube_rejected(-0.04, kHeight, kWall, "width = -0.04");
  expect_tube_rejected(nan, kHeight, kWall, "width = nan");
  expect_tube_rejected(inf, kHeight, kWall, "width");
  expect_tube_rejected(kWidth, 0.0, kWall, "height = 0");
  expect_tube_rejected(kWidth, nan, kWall, "height = nan");
  expect_tube_rejected(kWidth, kHeight, 0.0, "wall_thickness = 0");
  expect_tube_rejected(kWidth, kHeight, nan, "wall_thickness = nan");
  expect_tube_rejected(kWidth, kHeight, 0.020, "wall_thickness = 0.02");  // = width / 2
  expect_tube_rejected(kWidth, kHeight, 0.020, "width / 2");
  expect_tube_rejected(0.08, kHeight, 0.031, "height / 2");  // > height / 2
}

TEST(RectangularTube, RejectsPoissonRatioOutsideRange) {
  const RectangularTube tube(kWidth, kHeight, kWall);
  EXPECT_THAT([&] { tube.shear_coefficient_z(0.5); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("poisson_ratio = 0.5")));
  EXPECT_THAT([&] { tube.properties(-0.1); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("poisson_ratio")));
}

TEST(SectionProperties, ValidateNamesTheBadMember) {
  SectionProperties p = RectangularTube(kWidth, kHeight, kWall).properties(0.29);
  p.torsion_constant = 0.0;
  EXPECT_THAT([&] { validate(p); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("torsion_constant = 0")));
  p = RectangularTube(kWidth, kHeight, kWall).properties(0.29);
  p.shear_coefficient_y = 1.5;
  EXPECT_THAT([&] { validate(p); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("shear_coefficient_y")));
}

}  // namespace
}  // namespace mowersim::beam
