// Full (unreduced) plate FE model against published plate frequencies: free-free square plate
// (Leissa; Gorman), simply supported (closed form) and clamped (Leissa) square plates.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "components/plate/assembly.hpp"
#include "components/plate/modes.hpp"

namespace mowersim::plate {
namespace {

// Square steel plate a = 1 m, t = 5 mm (a/t = 200: thin, the Mindlin shear and rotary-inertia
// corrections to the classical frequencies are below 0.05 % for the modes checked here).
PlateSpec square_plate(int n) {
  PlateSpec s;
  s.length_x = 1.0;
  s.width_y = 1.0;
  s.thickness = 0.005;
  s.nx = n;
  s.ny = n;
  s.material = Material{210e9, 0.3, 7850.0};
  return s;
}

// lambda = omega a^2 sqrt(rho t / D), the frequency parameter of Leissa (1969).
std::vector<double> frequency_parameters(const PlateSpec& s, const core::SparseMatrix& k,
                                         const core::SparseMatrix& m, int count, double shift,
                                         int skip, double* residual = nullptr) {
  const Modes modes = solve_modes(k, m, count + skip, shift);
  if (residual) *residual = max_relative_residual(k, m, modes, skip);
  std::printf("lambda (%d x %d):", s.nx, s.ny);
  const double d = ShellSection(s.material, s.thickness).flexural_rigidity();
  const double scale = s.length_x * s.length_x * std::sqrt(s.material.density * s.thickness / d);
  std::vector<double> lambda;
  for (int i = skip; i < count + skip; ++i) {
    lambda.push_back(std::sqrt(modes.omega2(i)) * scale);
    std::printf(" %.4f", lambda.back());
  }
  std::printf("\n");
  return lambda;
}

// Free square plate, nu = 0.3, first five elastic modes (modes 4 and 5 are a degenerate pair).
// Leissa, "Vibration of Plates", NASA SP-160 (1969), and Leissa, J. Sound Vib. 31 (1973)
// 257-293: 36-term Ritz values 13.489, 19.789, 24.432, 35.024, 35.024 (upper bounds).
const std::vector<double> kLeissaFree = {13.489, 19.789, 24.432, 35.024, 35.024};
// Converged values of the same problem (Gorman's superposition method, J. Sound Vib. 57 (1978)
// 437-447, reproduced by later differential-quadrature studies): 13.468, 19.596, 24.270,
// 34.801, 34.801. The Ritz values above are 0.2 to 1.0 % higher than these.
const std::vector<double> kConvergedFree = {13.468, 19.596, 24.270, 34.801, 34.801};

double max_relative_error(const std::vector<double>& got, const std::vector<double>& ref) {
  double worst = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    worst = std::max(worst, std::abs(got[i] - ref[i]) / ref[i]);
  }
  return worst;
}

TEST(PlateFe, FreeFreeSquarePlateMatchesLeissaAndConvergesUnderRefinement) {
  // Six rigid-body modes, then the elastic ones; shift -10 (rad/s)^2 makes K - shift M
  // positive definite.
  std::vector<double> errors;
  std::vector<double> last;
  for (int n : {8, 16, 32}) {
    const PlateSpec s = square_plate(n);
    const auto model = assemble(s, generate_mesh(s));
    // Exactly six rigid-body modes: the 6th eigenvalue ~0, the 7th the first elastic one.
    const Modes modes = solve_modes(model.stiffness, model.mass, 7, -10.0);
    EXPECT_LT(std::sqrt(std::abs(modes.omega2(5))), 1e-3 * std::sqrt(modes.omega2(6)));
    double residual = 0.0;
    last = frequency_parameters(s, model.stiffness, model.mass, 5, -10.0, 6, &residual);
    // Independent check of the eigenpairs: ||K phi - w^2 M phi|| relative to its two terms.
    // Measured 5e-8 to 2e-7: the bending mode's K phi is a small difference of membrane- and
    // shear-sized terms (~1e6 times larger), so round-off is amplified; 1e-6 leaves margin and
    // still means a frequency error ~ residual^2, far below 1e-6.
    EXPECT_LT(residual, 1e-6) << "n = " << n;
    errors.push_back(max_relative_error(last, kConvergedFree));
    std::printf("free square plate %2d x %2d: lambda =", n, n);
    for (double l : last) std::printf(" %.3f", l);
    std::printf("  max error vs converged %.3f %%\n", 100 * errors.back());
  }
  // Converged mesh (32 x 32): within 1 % of Leissa's published values and of the converged
  // values (the brief's acceptance tolerance; measured 0.9 % and 0.2 %).
  EXPECT_LT(max_relative_error(last, kLeissaFree), 0.01);
  EXPECT_LT(max_relative_error(last, kConvergedFree), 0.01);
  // The error falls with refinement, at about the O(h^2) rate of a bilinear element
  // (ratio 4 per halving; require > 2.5 to leave room for pre-asymptotic meshes).
  EXPECT_GT(errors[0] / errors[1], 2.5);
  EXPECT_GT(errors[1] / errors[2], 2.5);
}

// DOF of nodes on the plate edge, for supports.
std::vector<int> supported_free_dofs(const PlateSpec& s, const PlateMesh& mesh, bool clamped) {
  std::vector<int> keep;
  const double tol = 1e-9;
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    const Eigen::Vector3d& p = mesh.nodes[n];
    const bool on_x_edge = std::abs(p.x()) < tol || std::abs(p.x() - s.length_x) < tol;
    const bool on_y_edge = std::abs(p.y()) < tol || std::abs(p.y() - s.width_y) < tol;
    for (int d = 0; d < 6; ++d) {
      // Bending-only problem: in-plane DOF and drilling fixed everywhere.
      bool fixed = d == 0 || d == 1 || d == 5;
      if (on_x_edge || on_y_edge) fixed = fixed || d == 2;  // w = 0
      // Hard simple support: the rotation about the edge normal... i.e. the one that would
      // tilt the edge line, is held (rx on x = const edges, ry on y = const edges).
      if (on_x_edge) fixed = fixed || d == 3 || (clamped && d == 4);
      if (on_y_edge) fixed = fixed || d == 4 || (clamped && d == 3);
      if (!fixed) keep.push_back(static_cast<int>(6 * n + d));
    }
  }
  return keep;
}

TEST(PlateFe, SimplySupportedSquarePlateMatchesClosedForm) {
  // Navier solution for a hard simply supported square plate: lambda_mn = pi^2 (m^2 + n^2)
  // (Leissa 1969, eq. 4.19): 2 pi^2, 5 pi^2 (twice), 8 pi^2.
  const double pi2 = std::numbers::pi * std::numbers::pi;
  const std::vector<double> exact = {2 * pi2, 5 * pi2, 5 * pi2, 8 * pi2};
  const PlateSpec s = square_plate(32);
  const PlateMesh mesh = generate_mesh(s);
  const auto model = assemble(s, mesh);
  const std::vector<int> keep = supported_free_dofs(s, mesh, false);
  const auto lambda = frequency_parameters(s, restrict_dofs(model.stiffness, keep),
                                           restrict_dofs(model.mass, keep), 4, 0.0, 0);
  // 32 x 32 mesh: O(h^2) discretisation error, measured 0.10 % for (1,1), 0.39 % for (2,2);
  // allow 0.5 %.
  EXPECT_LT(max_relative_error(lambda, exact), 0.005);
}

TEST(PlateFe, ClampedSquarePlateMatchesLeissa) {
  // Clamped square plate: lambda = 35.985, 73.394, 73.394, 108.22 (Leissa 1969, Table 4.23).
  const std::vector<double> leissa = {35.985, 73.394, 73.394, 108.22};
  const PlateSpec s = square_plate(32);
  const PlateMesh mesh = generate_mesh(s);
  const auto model = assemble(s, mesh);
  const std::vector<int> keep = supported_free_dofs(s, mesh, true);
  const auto lambda = frequency_parameters(s, restrict_dofs(model.stiffness, keep),
                                           restrict_dofs(model.mass, keep), 4, 0.0, 0);
  // 32 x 32 mesh: measured 0.22 % (mode 1) to 0.61 % (mode 4); allow 1 %.
  EXPECT_LT(max_relative_error(lambda, leissa), 0.01);
}

}  // namespace
}  // namespace mowersim::plate
