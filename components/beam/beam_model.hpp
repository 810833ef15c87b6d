// TimoshenkoBeam as a component with a variable table: a straight thin-walled rectangular tube
// of N equal Timoshenko elements (builder.hpp), every node a port n0 .. nN. N fixes the number
// of states, so it is chosen when the model (and its FMU) is made, not as a parameter.
//
// Mass form: the parameter lumped_mass chooses the consistent or the lumped element mass
// (element.hpp). The declared Jacobian pattern (the FMU's dependencies) must hold for every
// parameter value, so it is also fixed when the model is made, by `sparse_pattern`:
//   false: the pattern of the consistent mass (dense M^-1 K), lumped_mass may be either value;
//   true:  the sparse pattern of the lumped mass (M^-1 K has the pattern of K), lumped_mass
//          defaults to true and setup() refuses false.
// The TimoshenkoBeam FMU is the first (consistent by default), TimoshenkoBeamLumped the second.
#pragma once

#include <array>

#include "components/core/linear_structure.hpp"

namespace mowersim::beam {

inline constexpr int kDefaultElements = 48;  // paper section 2.3: 48 elements of about 33 mm
inline constexpr double kStandardGravity = 9.80665;  // m/s^2

class TimoshenkoBeamModel : public core::LinearStructureModel {
 public:
  // Throws std::invalid_argument if num_elements < 1.
  explicit TimoshenkoBeamModel(int num_elements = kDefaultElements, bool sparse_pattern = false);
  void declare(core::VariableTable& table) override;
  void setup(const core::ModelContext& context) override;
  int num_elements() const { return num_elements_; }

 private:
  int num_elements_;
  bool sparse_pattern_;
  bool lumped_mass_;
  // Defaults: an assumed MTR 122 longeron, 40 x 80 x 3 mm steel tube, 48 x 33 mm long
  // (docs/fmus.md and docs/beam.md).
  double length_ = 48 * 0.033;
  double width_ = 0.040;
  double height_ = 0.080;
  double wall_thickness_ = 0.003;
  double youngs_modulus_ = 210e9;
  double poissons_ratio_ = 0.29;
  double density_ = 7850.0;
  double shear_modulus_ = 0.0;  // 0: E / (2 (1 + nu))
  std::array<double, 3> start_{0.0, 0.0, 0.0};
  std::array<double, 3> axis_{1.0, 0.0, 0.0};
  std::array<double, 3> orientation_{0.0, 0.0, 1.0};
  double rayleigh_alpha_ = 0.0;
  double rayleigh_beta_ = 0.0;
  bool gravity_ = true;
  std::vector<core::Port> ports_;
};

}  // namespace mowersim::beam
