// Helpers for black-box tests of the built FMUs through the master's importer.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "master/import/fmu.hpp"

namespace mowersim::testing {

// build/fmus/<name>.fmu
std::string fmu_path(const std::string& name);

// Names of every FMU the build made (build/fmus/*.fmu), sorted.
std::vector<std::string> all_fmus();

// A representative operating point for black-box checks: small pseudo-random states and
// inputs (seeded, repeatable). A variable named "z" (the tire's vertical state) is put 5 mm
// into compression so the tire is in contact, away from its lift-off kink.
void set_operating_point(import::FmuInstance& me, unsigned seed, bool states = true);

// Value references by role, in model-description order.
struct Roles {
  std::vector<fmi2ValueReference> states, derivatives, inputs, outputs;
};
Roles roles_of(const import::ModelDescription& md);

// Integrates an ME instance (in continuous-time mode) from t0 to t1 with its inputs as set, by
// SUNDIALS CVODE (BDF, dense Newton matrix from directional derivatives: independent of the
// FMU's own stepping code), relative tolerance rtol; fires no events. Returns the states.
std::vector<double> integrate_me(import::FmuInstance& me, double t0, double t1, double rtol);

// Positions in Roles::states (= rows of the derivatives) of q.<dof> and v.<dof> of a structure
// FMU, for the DOF names given (e.g. "n3.uz"). Throws std::out_of_range for an unknown DOF.
struct StateIndex {
  std::vector<int> q, v;
};
StateIndex state_index(const import::ModelDescription& md, const Roles& r,
                       const std::vector<std::string>& dofs);

// Dense Jacobian d[der; outputs]/d[states; inputs] from directional derivatives, one column per
// known.
Eigen::MatrixXd jacobian_from_fmu(const import::FmuInstance& fmu, const Roles& r);

}  // namespace mowersim::testing
