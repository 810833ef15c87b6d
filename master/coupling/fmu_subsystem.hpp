// FmuSubsystem: a Subsystem on an FMI 2.0 FMU (master/import). One ModelExchange instance serves
// the strong coupling, statics and linearization (states set, derivatives, directional
// derivatives); one CoSimulation instance, made by cs_initialize, serves co-simulation with
// fmi2GetFMUstate / fmi2SetFMUstate for rollback.
#pragma once

#include <memory>

#include "master/coupling/subsystem.hpp"
#include "master/import/fmu.hpp"
#include "master/system/system_spec.hpp"

namespace mowersim::coupling {

struct FmuSubsystemOptions {
  double tolerance = 1e-10;  // relative tolerance passed to fmi2SetupExperiment (CS integrators)
  // jacobian(): true: one fmi2GetDirectionalDerivative call per group of structurally
  // independent columns of d[x'; y]/d[x; w] (no two share a row of the declared pattern, so the
  // sum of their columns separates exactly); false: one call per column (the reference).
  bool group_columns = true;
};

class FmuSubsystem : public Subsystem {
 public:
  // Loads spec.fmu, applies spec.parameters, sets "gravity" to `gravity` (every mowersim FMU has
  // it) and initializes the ME instance. Throws import::ImportError / import::FmiError from the
  // importer, std::runtime_error naming the component for a missing port variable or parameter.
  FmuSubsystem(const system::ComponentSpec& spec, bool gravity, FmuSubsystemOptions options = {});
  ~FmuSubsystem() override;

  const std::string& name() const override { return name_; }
  int num_states() const override { return static_cast<int>(state_vr_.size()); }
  const std::vector<std::string>& state_names() const override { return state_names_; }
  const std::vector<PortInfo>& ports() const override { return ports_; }
  Eigen::VectorXd start_states() const override { return x_start_; }

  void set_time(double t) override;
  void set_states(const Eigen::VectorXd& x) override;
  Eigen::VectorXd states() const override;
  void set_port_wrench(int port, const Vector6d& w) override;
  Eigen::VectorXd derivatives() override;
  Vector6d port_motion(int port) override;
  Vector6d port_velocity(int port) override;
  LocalJacobian jacobian() override;
  const LocalPattern& pattern() const override { return pattern_; }
  // Directional-derivative calls one jacobian() makes: the column groups (or the columns with
  // any declared dependency, without grouping). Fixed by the pattern.
  int num_jacobian_calls() const { return static_cast<int>(column_groups_.size()); }
  int num_event_indicators() const override { return me_->num_event_indicators(); }
  Eigen::VectorXd event_indicators() override;
  // fmi2EnterEventMode, fmi2NewDiscreteStates, fmi2EnterContinuousTimeMode.
  void handle_event() override;

  void cs_initialize(double t0, const Eigen::VectorXd& x0) override;
  void cs_set_port_wrench(int port, const Vector6d& w) override;
  void cs_set_port_wrench_rate(int port, const Vector6d& rate) override;
  bool cs_interpolates_inputs() const override { return fmu_->description().can_interpolate_inputs; }
  void cs_do_step(double t, double h) override;
  Vector6d cs_port_motion(int port) override;
  Vector6d cs_port_velocity(int port) override;
  Eigen::VectorXd cs_states() override;
  void cs_save_state() override;
  void cs_restore_state() override;

  // The Real variable `variable` (any causality) by name, from the ME instance at the point last
  // set / from the CS instance after its last step. Throws std::runtime_error naming the
  // component and the variable if the FMU has no Real variable of that name (or cs_ before
  // cs_initialize), import::FmiError from the FMU.
  double real_variable(const std::string& variable) override;
  double cs_real_variable(const std::string& variable) override;

  // The FMU's model description, and Real variables (any causality: outputs, port quantities,
  // parameters) read by value reference from the model-exchange instance at the point last set
  // (set_time, set_states, set_port_wrench). For listings and extra output columns; throws
  // import::FmiError.
  const import::ModelDescription& description() const { return fmu_->description(); }
  std::vector<double> get_reals(const std::vector<fmi2ValueReference>& vrs) const {
    return me_->get_reals(vrs);
  }

 private:
  void configure(import::FmuInstance& f);
  fmi2ValueReference real_reference(const std::string& variable) const;
  std::string name_;
  system::ComponentSpec spec_;
  bool gravity_;
  FmuSubsystemOptions options_;
  std::shared_ptr<const import::Fmu> fmu_;
  std::unique_ptr<import::FmuInstance> me_, cs_;
  fmi2FMUstate saved_ = nullptr;
  std::vector<fmi2ValueReference> state_vr_, derivative_vr_;
  std::vector<std::vector<fmi2ValueReference>> out_vr_, in_vr_;  // per port: 12 outputs, 6 inputs
  std::vector<fmi2ValueReference> all_out_vr_;                   // stacked port outputs
  std::vector<fmi2ValueReference> unknown_vr_, known_vr_;        // [x'; y] and [x; w]
  std::vector<std::string> state_names_;
  std::vector<PortInfo> ports_;
  Eigen::VectorXd x_start_;
  LocalPattern pattern_;
  // Columns of [x; w] (states, then 6 per port) evaluated together, and the rows of the stacked
  // unknowns [x'; y] each column may touch (its declared pattern).
  std::vector<std::vector<int>> column_groups_;
  std::vector<std::vector<int>> column_rows_;
};

}  // namespace mowersim::coupling
