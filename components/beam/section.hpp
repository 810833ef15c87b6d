// Cross-section properties of a straight beam, and the thin-walled rectangular tube used for the
// longerons of the MTR 122 chassis.
//
// Local section axes: the beam axis is local x; the section lies in the local y-z plane with its
// centroid (= shear centre for a doubly symmetric section) at the origin. The tube's `width` is
// measured along local y, its `height` along local z. Bending in the x-z plane (deflection uz,
// rotation ry) is resisted by iy (second moment about local y); bending in the x-y plane
// (deflection uy, rotation rz) by iz.
#pragma once

namespace mowersim::beam {

// Section constants used by the Timoshenko beam element. SI units.
struct SectionProperties {
  double area = 0.0;                 // A, m^2
  double iy = 0.0;                   // second moment about local y, integral of z^2 dA, m^4
  double iz = 0.0;                   // second moment about local z, integral of y^2 dA, m^4
  double torsion_constant = 0.0;     // J (St Venant), m^4: torque = G J dtheta/dx
  double polar_moment = 0.0;         // Ip = iy + iz, m^4: rotary inertia of the section per rho
  double shear_coefficient_y = 0.0;  // kappa_y for a shear force along local y (x-y bending)
  double shear_coefficient_z = 0.0;  // kappa_z for a shear force along local z (x-z bending)
};

// Throws std::invalid_argument naming the first member that is not finite and positive, or a
// shear coefficient outside (0, 1].
void validate(const SectionProperties& section);

// Thin-walled closed rectangular tube of uniform wall thickness with sharp corners.
//   width:          outer dimension along local y, m
//   height:         outer dimension along local z, m
//   wall_thickness: t, m
// Area and second moments are exact for the hollow rectangle (outer minus inner rectangle).
// The torsion constant and the shear coefficients use thin-walled theory on the wall midline
// (see the member comments); both are accurate when t is small against width and height.
class RectangularTube {
 public:
  // Throws std::invalid_argument naming the parameter and its value when width, height or
  // wall_thickness is not finite and positive, or when wall_thickness >= width / 2 or
  // >= height / 2 (no hollow left).
  RectangularTube(double width, double height, double wall_thickness);

  double width() const { return width_; }
  double height() const { return height_; }
  double wall_thickness() const { return wall_thickness_; }

  // A = b h - (b - 2t)(h - 2t), m^2.
  double area() const;
  // Iy = (b h^3 - bi hi^3) / 12, bi = b - 2t, hi = h - 2t, m^4.
  double iy() const;
  // Iz = (h b^3 - hi bi^3) / 12, m^4.
  double iz() const;
  // Bredt-Batho thin-walled closed section, J = 4 Am^2 t / pm with the area enclosed by the
  // wall midline Am = (b - t)(h - t) and the midline perimeter pm = 2 (b - t) + 2 (h - t)
  // (Young & Budynas, Roark's Formulas for Stress and Strain, 7th ed., Table 10.7 case 16).
  double torsion_constant() const;
  // Ip = Iy + Iz, m^4.
  double polar_moment() const;
  // Cowper's shear coefficient of a thin-walled box section (G. R. Cowper, "The shear
  // coefficient in Timoshenko's beam theory", J. Appl. Mech. 33 (1966) 335-340, Table 1):
  //   kappa = 10 (1 + nu) (1 + 3 m)^2 /
  //           [12 + 72 m + 150 m^2 + 90 m^3 + nu (11 + 66 m + 135 m^2 + 90 m^3)
  //            + 10 n^2 ((3 + nu) m + 3 m^2)]
  // with webs of midline depth d parallel to the shear force, flanges of midline width w
  // normal to it, uniform thickness: m = w t / (d t) = w / d, n = w / d.
  // Throws std::invalid_argument unless 0 <= poisson_ratio < 0.5.
  double shear_coefficient_y(double poisson_ratio) const;  // shear along y: d = b - t, w = h - t
  double shear_coefficient_z(double poisson_ratio) const;  // shear along z: d = h - t, w = b - t

  // All constants at once. Throws as the shear coefficients do.
  SectionProperties properties(double poisson_ratio) const;

 private:
  double width_;
  double height_;
  double wall_thickness_;
};

// Cowper's box-section coefficient for web midline depth `web_depth` (parallel to the shear
// force) and flange midline width `flange_width`, equal wall thickness; see above.
double cowper_box_shear_coefficient(double web_depth, double flange_width, double poisson_ratio);

}  // namespace mowersim::beam
