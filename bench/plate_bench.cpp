// Times the Craig-Bampton reduction of the MTR 122 plate for the default mesh (20 mm) and
// finer ones. Usage: plate_bench [refinement ...] (default: 1 2 4; refinement r divides the
// element size by r, i.e. r^2 times the elements). Run under /usr/bin/time -v for peak memory.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "components/plate/assembly.hpp"
#include "components/plate/modes.hpp"
#include "components/plate/plate_model.hpp"

int main(int argc, char** argv) {
  using namespace mowersim::plate;
  std::vector<int> refinements;
  for (int i = 1; i < argc; ++i) refinements.push_back(std::atoi(argv[i]));
  if (refinements.empty()) refinements = {1, 2, 4};
  std::printf("%6s %8s %8s %10s %10s %10s %10s %10s %9s\n", "refine", "elements", "dofs",
              "assembly_s", "constr_s", "modes_s", "project_s", "total_s", "f30_hz");
  for (int r : refinements) {
    if (r < 1) {
      std::fprintf(stderr, "plate_bench: refinement must be >= 1\n");
      return 2;
    }
    PlateSpec spec = mtr122_plate();
    spec.nx *= r;
    spec.ny *= r;
    const auto t0 = std::chrono::steady_clock::now();
    const PlateMesh mesh = generate_mesh(spec);
    const auto full = assemble(spec, mesh);
    const auto t1 = std::chrono::steady_clock::now();
    const PlateReduction red = reduce_plate(spec, kMtr122DefaultModes);
    const auto t2 = std::chrono::steady_clock::now();
    const double assembly = std::chrono::duration<double>(t1 - t0).count();
    const double total = std::chrono::duration<double>(t2 - t1).count();
    const auto& w2 = red.reduction.fixed_interface_omega2;
    std::printf("%6d %8zu %8d %10.3f %10.3f %10.3f %10.3f %10.3f %9.1f\n", r, mesh.quads.size(),
                full.num_dofs(), assembly, red.reduction.seconds_constraint_modes,
                red.reduction.seconds_normal_modes, red.reduction.seconds_projection, total,
                frequency_hz(w2(w2.size() - 1)));
  }
  return 0;
}
