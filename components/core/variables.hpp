// The variable table of a component: every parameter, state, input and output with its unit,
// bound to storage. The FMI layer generates the modelDescription.xml from this table and reads
// and writes values through it; there is no second list of variables anywhere.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace mowersim::core {

enum class Causality { parameter, calculated_parameter, input, output, local };
enum class Variability { fixed, tunable, continuous };
enum class Type { real, boolean, string };
// What the variable is in the first-order equations x' = f(x, u), y = g(x, u).
enum class Role { parameter, state, derivative, input, output };

struct Variable {
  std::string name;
  std::string unit;  // empty for Boolean and String
  std::string description;
  Type type = Type::real;
  Causality causality = Causality::parameter;
  Variability variability = Variability::fixed;
  Role role = Role::parameter;
  int index = -1;        // position in x (state, derivative), u (input) or y (output)
  double* real = nullptr;  // bound storage of parameters and calculated parameters
  bool* boolean = nullptr;
  std::string* string = nullptr;
  double start = 0.0;  // start value of Real variables (the bound value at declaration)
  bool boolean_start = false;
  std::string string_start;
  double min = -std::numeric_limits<double>::infinity();  // declared range of a parameter
  double max = std::numeric_limits<double>::infinity();

  Variable& tunable() {
    variability = Variability::tunable;
    return *this;
  }
  Variable& range(double lo, double hi) {
    min = lo;
    max = hi;
    return *this;
  }
};

// A mechanical port (docs/fmus.md): outputs p.x p.y p.z p.rx p.ry p.rz (m, rad) and
// p.vx p.vy p.vz p.wx p.wy p.wz (m/s, rad/s), inputs p.fx p.fy p.fz p.mx p.my p.mz (N, N.m),
// calculated parameters p.x0 p.y0 p.z0 (reference position, m).
struct Port {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int input_offset = -1;   // u[input_offset .. +5] = force, moment
  int output_offset = -1;  // y[output_offset .. +5] = displacement, rotation; +6 .. +11 velocities
};

inline constexpr int kPortInputs = 6;
inline constexpr int kPortOutputs = 12;

class VariableTable {
 public:
  // Parameters bound to a member of the model; the member's value now is the start value.
  Variable& parameter(const std::string& name, double& ref, const std::string& unit,
                      const std::string& description);
  Variable& parameter(const std::string& name, bool& ref, const std::string& description);
  Variable& parameter(const std::string& name, std::string& ref, const std::string& description);
  // A value the model computes in setup() from the parameters.
  Variable& calculated(const std::string& name, double& ref, const std::string& unit,
                       const std::string& description);
  // A continuous state and its derivative variable der(name). Returns the state index.
  int state(const std::string& name, const std::string& unit, const std::string& derivative_unit,
            const std::string& description);
  int input(const std::string& name, const std::string& unit, const std::string& description);
  int output(const std::string& name, const std::string& unit, const std::string& description);
  // Declares the inputs, outputs and position of a port. `port` must stay at its address for
  // the model's lifetime (its position is bound as calculated parameters).
  void port(Port& port, const std::string& description);

  const std::vector<Variable>& variables() const { return variables_; }
  int num_states() const { return num_states_; }
  int num_inputs() const { return num_inputs_; }
  int num_outputs() const { return num_outputs_; }
  // Throws std::out_of_range naming the variable if there is none of that name.
  const Variable& find(const std::string& name) const;

 private:
  Variable& add(Variable v);
  std::vector<Variable> variables_;
  int num_states_ = 0;
  int num_inputs_ = 0;
  int num_outputs_ = 0;
};

}  // namespace mowersim::core
