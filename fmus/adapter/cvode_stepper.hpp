// Numerical co-simulation step for models without an exact step: SUNDIALS CVODE (BDF, Newton,
// dense direct linear solver with the model's analytic Jacobian) with root finding on the
// model's event indicators. One owner of every SUNDIALS object (RAII).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "components/core/model.hpp"

namespace mowersim::fmu {

class CvodeStepper {
 public:
  // `on_event(i, rising, t)` is called for every event indicator crossing found in a step.
  using EventCallback = std::function<void(int, bool, double)>;
  CvodeStepper(const core::Model& model, int num_states, double relative_tolerance);
  ~CvodeStepper();
  CvodeStepper(const CvodeStepper&) = delete;
  CvodeStepper& operator=(const CvodeStepper&) = delete;

  // Integrates x from t to t + h. Throws std::runtime_error with CVODE's flag name
  // if the integration fails.
  // Inputs vary linearly over the step: u(t + s) = u + du s.
  void step(double t, double h, const Eigen::VectorXd& u, const Eigen::VectorXd& du,
            Eigen::VectorXd& x, const EventCallback& on_event);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mowersim::fmu
