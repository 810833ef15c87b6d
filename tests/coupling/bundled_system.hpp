// A bundled system (vehicles/<ssd>) loaded from its FMUs, for the coupling tests.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "master/coupling/assembly.hpp"
#include "master/coupling/fmu_subsystem.hpp"
#include "master/system/ssd_reader.hpp"

namespace mowersim::coupling::testing {

// `ssd` relative to vehicles/, e.g. "example/beam_on_tires.ssd".
inline std::unique_ptr<Assembly> load_bundled(const std::string& ssd) {
  const system::SystemSpec spec =
      system::read_ssd(std::filesystem::path(MOWERSIM_SOURCE_DIR) / "vehicles" / ssd);
  std::vector<std::unique_ptr<Subsystem>> subs;
  for (const auto& c : spec.components)
    subs.push_back(std::make_unique<FmuSubsystem>(c, spec.gravity));
  return std::make_unique<Assembly>(std::move(subs), spec.joints, spec.probes);
}

}  // namespace mowersim::coupling::testing
