// CraigBamptonPlate as a component with a variable table: the reduced plate of a resource
// folder (resource.hpp) as a linear structure whose ports are the interface nodes, named after
// their connection regions. The resource found when the model is made (the FMU's resources
// folder) fixes the number of interface nodes and modes, hence of states; a String parameter
// may point to another resource of the same sizes.
#pragma once

#include "components/core/linear_structure.hpp"
#include "components/plate/resource.hpp"

namespace mowersim::plate {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2

class CraigBamptonPlateModel : public core::LinearStructureModel {
 public:
  // Reads the resource in `resource_dir`. Throws ResourceError naming the file if it is
  // missing or invalid.
  explicit CraigBamptonPlateModel(const std::string& resource_dir);
  void declare(core::VariableTable& table) override;
  void setup(const core::ModelContext& context) override;

 private:
  std::string default_dir_;
  ReducedResource resource_;
  std::string resource_path_;  // parameter: empty = the FMU's own resource
  double rayleigh_alpha_ = 0.0;
  double rayleigh_beta_ = 0.0;
  bool gravity_ = true;
  std::vector<core::Port> ports_;
};

}  // namespace mowersim::plate
