// Static equilibrium of an assembly (gravity preload): x' = 0 and the joints closed,
//   r(z) = [f(x, G^T lambda); G Y(x)] = 0,   z = [x; lambda],
// solved by Newton iterations with the sparse Jacobian J = [A W; Dp 0] (docs/coupling.md,
// "Static equilibrium"). Velocities come out zero from the rows q' = v.
//
// Each Newton step is the minimum-norm solution of the equilibrated system
//   Js ds = -rs,   Js = Dr J Dc,  rs = Dr r,  dz = Dc ds   (sparse Ruiz: rows and columns of
// Js have largest entries ~1),
// found by iterated Tikhonov regularization: one sparse LU of the augmented matrix
// [delta I, Js; Js^T, -delta I] (never singular), then refinements
// (Js^T Js + delta^2 I) ds_k+1 = -Js^T rs + delta^2 ds_k from ds_0 = 0. Directions without
// stiffness (a free rigid-body translation, a wheel's spin) get no step, so a floating direction
// that no load excites stays where the guess put it. Singular values of Js below ~delta are
// treated as such directions (the limit of the method, see the docs).
//
// Converged when every row's residual is small against the terms that cancel in it:
//   |rs_i| <= residual_tolerance * (T_i + floor_fraction * max_k T_k),
//   T = Dr (|J| |z| + |r - J z|),
// the floor standing for rows with nothing to cancel (q' = v at rest).
//
// Piecewise linear components (the tire's contact) converge once their active pieces settle;
// the Tire's Jacobian on its kink z = 0 is the contact branch (components/tire/tire.hpp), so a
// tire that starts on the undeformed tire is pushed into contact by its load.
#pragma once

#include <string>

#include "master/coupling/assembly.hpp"

namespace mowersim::coupling {

struct StaticOptions {
  int max_iterations = 30;            // Newton iterations (Jacobians)
  double residual_tolerance = 1e-10;  // per row, relative to the terms that cancel in it
  double floor_fraction = 1e-6;       // of the largest row's terms: rows with nothing to cancel
  double regularization = 1e-12;      // delta, relative to the equilibrated matrix (entries <= 1)
  int max_refinements = 60;           // iterated-Tikhonov solves per Newton step
  int equilibration_passes = 8;       // Ruiz passes
  // After convergence: up to this many residual corrections with the last factorization (no new
  // Jacobian), each kept only if it at least halves the worst row. They take the tolerance's
  // 1e-10 of the cancelling terms to rounding, so a dynamic run from the equilibrium starts at
  // rest in every mode (docs/coupling.md, "Static equilibrium").
  int polish_steps = 2;
};

struct StaticEquilibrium {
  Eigen::VectorXd x, lambda;
  int iterations = 0;            // Newton steps taken (= Jacobians evaluated)
  double residual = 0.0;         // |[f; G Y]|_inf at the solution (mixed units)
  double scaled_residual = 0.0;  // worst row of the convergence test (ratio to its terms)
  int refinements = 0;           // regularized solves in all (each a pair of triangular solves)
};

// Expects x_guess of assembly.num_states() entries (usually assembly.start_states()).
// Throws std::runtime_error when there is no equilibrium the Newton iterations can reach:
// - a load that nothing carries (a body with gravity and no support, a moment about a free
//   hinge): the message names the direction as component, port and axis (and the state and
//   the residual row) and says what to add;
// - a joint row that cannot be closed (a singular joint set): the row is named;
// - no convergence in max_iterations: the worst row is named with its residual.
StaticEquilibrium solve_static_equilibrium(Assembly& assembly, const Eigen::VectorXd& x_guess,
                                           double t = 0.0, StaticOptions options = {});

}  // namespace mowersim::coupling
