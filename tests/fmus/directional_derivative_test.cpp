// For every built FMU: fmi2GetDirectionalDerivative equals central finite differences of
// fmi2GetDerivatives and of the outputs, to 1e-6 relative per column, and every non-zero
// entry is declared in the ModelStructure dependencies.
#include <gtest/gtest.h>

#include <set>

#include "tests/fmus/fmu_test_support.hpp"

namespace mowersim::testing {
namespace {

using import::Fmu;
using import::FmuInstance;

class EveryFmu : public ::testing::TestWithParam<std::string> {};

// [der; outputs] at the instance's current states and inputs (ME, continuous-time mode).
Eigen::VectorXd evaluate(FmuInstance& me, const Roles& r) {
  const std::vector<double> dx = me.derivatives();
  const std::vector<double> y = me.get_reals(r.outputs);
  Eigen::VectorXd f(dx.size() + y.size());
  for (std::size_t i = 0; i < dx.size(); ++i) f[i] = dx[i];
  for (std::size_t i = 0; i < y.size(); ++i) f[dx.size() + i] = y[i];
  return f;
}

TEST_P(EveryFmu, DirectionalDerivativesEqualFiniteDifferences) {
  const Fmu fmu(fmu_path(GetParam()));
  FmuInstance me(fmu, "dd", fmi2ModelExchange);
  const Roles r = roles_of(fmu.description());
  me.setup_experiment();
  me.enter_initialization_mode();
  set_operating_point(me, 7);
  me.exit_initialization_mode();
  me.enter_continuous_time_mode();
  const Eigen::MatrixXd j = jacobian_from_fmu(me, r);
  std::vector<double> x = me.states();
  std::vector<double> u = me.get_reals(r.inputs);
  const std::size_t nx = x.size();
  // Relative tolerance of the issue.
  const double tol = 1e-6;
  for (std::size_t c = 0; c < nx + u.size(); ++c) {
    double& slot = c < nx ? x[c] : u[c - nx];
    const double base = slot;
    // States: a small step keeps the tire on one side of its contact kink. Inputs enter every
    // mowersim model linearly, so their step can be large (100 N or N m), which keeps the
    // rounding of the large state-driven part of f (stiff beam modes) out of the quotient.
    const double h = c < nx ? 1e-7 * std::max(1.0, std::abs(base)) : 100.0;
    auto at = [&](double v) {
      slot = v;
      if (c < nx) me.set_states(x); else me.set_reals(r.inputs, u);
      return evaluate(me, r);
    };
    const Eigen::VectorXd fd = (at(base + h) - at(base - h)) / (2 * h);
    at(base);
    const double scale = std::max(j.col(c).cwiseAbs().maxCoeff(), fd.cwiseAbs().maxCoeff());
    EXPECT_LE((j.col(c) - fd).cwiseAbs().maxCoeff(), tol * scale + 1e-12)
        << GetParam() << ": column " << c << (c < nx ? " (state)" : " (input)");
  }
}

TEST_P(EveryFmu, JacobianNonZerosAreDeclaredDependencies) {
  const Fmu fmu(fmu_path(GetParam()));
  const auto& md = fmu.description();
  FmuInstance me(fmu, "deps", fmi2ModelExchange);
  const Roles r = roles_of(md);
  me.setup_experiment();
  me.enter_initialization_mode();
  set_operating_point(me, 11);
  me.exit_initialization_mode();
  me.enter_continuous_time_mode();
  const Eigen::MatrixXd j = jacobian_from_fmu(me, r);
  std::vector<fmi2ValueReference> knowns = r.states;
  knowns.insert(knowns.end(), r.inputs.begin(), r.inputs.end());
  std::vector<const import::Unknown*> rows;
  for (const auto& d : md.derivatives) rows.push_back(&d);
  for (const auto& o : md.outputs) rows.push_back(&o);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(j.rows()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_TRUE(rows[i]->has_dependencies);
    std::set<fmi2ValueReference> declared;
    for (int idx : rows[i]->dependencies) declared.insert(md.variables[idx - 1].value_reference);
    for (std::size_t c = 0; c < knowns.size(); ++c) {
      if (j(i, c) != 0.0) {
        EXPECT_TRUE(declared.count(knowns[c]))
            << GetParam() << ": " << md.variables[rows[i]->index - 1].name << " depends on vr "
            << knowns[c] << " but does not declare it";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltFmus, EveryFmu, ::testing::ValuesIn(all_fmus()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace mowersim::testing
