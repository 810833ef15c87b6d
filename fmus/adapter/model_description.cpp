#include "fmus/adapter/model_description.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mowersim::fmu {

namespace {

using core::Causality;
using core::Role;
using core::Type;
using core::Variability;
using core::Variable;

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Shortest text that reads back as the same double.
std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// SI base-unit exponents (kg, m, s, rad) of every unit a mowersim variable may carry.
struct BaseUnit {
  int kg, m, s, rad;
};
const std::map<std::string, BaseUnit>& unit_table() {
  static const std::map<std::string, BaseUnit> units = {
      {"1", {0, 0, 0, 0}},        {"m", {0, 1, 0, 0}},          {"rad", {0, 0, 0, 1}},
      {"m/s", {0, 1, -1, 0}},     {"rad/s", {0, 0, -1, 1}},     {"m/s2", {0, 1, -2, 0}},
      {"rad/s2", {0, 0, -2, 1}},  {"N", {1, 1, -2, 0}},         {"N.m", {1, 2, -2, 0}},
      {"kg", {1, 0, 0, 0}},       {"kg.m2", {1, 2, 0, 0}},      {"N/m", {1, 0, -2, 0}},
      {"N.s/m", {1, 0, -1, 0}},   {"Pa", {1, -1, -2, 0}},       {"kg/m3", {1, -3, 0, 0}},
      {"s", {0, 0, 1, 0}},        {"1/s", {0, 0, -1, 0}},       {"Hz", {0, 0, -1, 0}},
      {"1/s2", {0, 0, -2, 0}},    {"s", {0, 0, 1, 0}},          {"N.m/rad", {1, 2, -2, -1}},
  };
  return units;
}

std::string base_unit_xml(const BaseUnit& b) {
  std::string s = "<BaseUnit";
  if (b.kg) s += " kg=\"" + std::to_string(b.kg) + "\"";
  if (b.m) s += " m=\"" + std::to_string(b.m) + "\"";
  if (b.s) s += " s=\"" + std::to_string(b.s) + "\"";
  if (b.rad) s += " rad=\"" + std::to_string(b.rad) + "\"";
  return s + "/>";
}

const char* causality_name(Causality c) {
  switch (c) {
    case Causality::parameter: return "parameter";
    case Causality::calculated_parameter: return "calculatedParameter";
    case Causality::input: return "input";
    case Causality::output: return "output";
    case Causality::local: return "local";
  }
  return "local";
}

const char* variability_name(Variability v) {
  switch (v) {
    case Variability::fixed: return "fixed";
    case Variability::tunable: return "tunable";
    case Variability::continuous: return "continuous";
  }
  return "continuous";
}

std::string join(const std::vector<int>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += ' ';
    s += std::to_string(v[i]);
  }
  return s;
}

// 128-bit FNV-1a of the text, printed in the {8-4-4-4-12} GUID layout.
std::string hash_guid(const std::string& text) {
  std::uint64_t a = 0xcbf29ce484222325ULL, b = 0x84222325cbf29ce4ULL;
  for (unsigned char c : text) {
    a = (a ^ c) * 0x100000001b3ULL;
    b = (b ^ (c + 0x9eU)) * 0x100000001b3ULL;
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "{%08x-%04x-%04x-%04x-%012llx}", static_cast<unsigned>(a >> 32),
                static_cast<unsigned>((a >> 16) & 0xffff), static_cast<unsigned>(a & 0xffff),
                static_cast<unsigned>(b >> 48),
                static_cast<unsigned long long>(b & 0xffffffffffffULL));
  return buf;
}

}  // namespace

std::string model_description_xml(const FmuInfo& info, const core::Model& model,
                                  const core::VariableTable& table) {
  const auto& vars = table.variables();
  const int nx = table.num_states();
  const int nu = table.num_inputs();

  // ScalarVariable index (1-based) of each state, derivative, input and output position.
  std::vector<int> state_index(nx), derivative_index(nx), input_index(nu),
      output_index(table.num_outputs());
  std::vector<int> parameter_indices;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const int idx = static_cast<int>(i) + 1;
    switch (vars[i].role) {
      case Role::state: state_index[vars[i].index] = idx; break;
      case Role::derivative: derivative_index[vars[i].index] = idx; break;
      case Role::input: input_index[vars[i].index] = idx; break;
      case Role::output: output_index[vars[i].index] = idx; break;
      case Role::parameter:
        if (vars[i].causality == Causality::parameter) parameter_indices.push_back(idx);
        break;
    }
  }

  // Dependencies from the structural pattern of the Jacobian: rows [x'; y], columns [x; u].
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(nx);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(nu);
  Eigen::SparseMatrix<double, Eigen::RowMajor> jac = model.jacobian(0.0, x0, u0);
  std::vector<std::vector<int>> deps(jac.rows());
  for (int r = 0; r < jac.outerSize(); ++r) {
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(jac, r); it; ++it) {
      const int c = static_cast<int>(it.col());
      deps[r].push_back(c < nx ? state_index[c] : input_index[c - nx]);
    }
    std::sort(deps[r].begin(), deps[r].end());
  }
  auto with_parameters = [&](std::vector<int> d) {
    d.insert(d.end(), parameter_indices.begin(), parameter_indices.end());
    std::sort(d.begin(), d.end());
    d.erase(std::unique(d.begin(), d.end()), d.end());
    return d;
  };

  std::set<std::string> used_units;
  for (const Variable& v : vars) {
    if (v.type != Type::real) continue;
    if (!unit_table().count(v.unit)) {
      throw std::runtime_error("variable '" + v.name + "' has unit '" + v.unit +
                               "' that has no definition in the FMU unit table");
    }
    used_units.insert(v.unit);
  }

  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"" << escape(info.identifier)
    << "\"\n  guid=\"@GUID@\"\n  description=\"" << escape(info.description)
    << "\"\n  generationTool=\"mowersim\"\n  variableNamingConvention=\"structured\"\n"
    << "  numberOfEventIndicators=\"" << model.num_event_indicators() << "\">\n";
  const std::string caps =
      " canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\""
      " providesDirectionalDerivative=\"true\" canNotUseMemoryManagementFunctions=\"true\"";
  o << "  <ModelExchange modelIdentifier=\"" << escape(info.identifier) << "\"" << caps
    << "/>\n";
  o << "  <CoSimulation modelIdentifier=\"" << escape(info.identifier) << "\"" << caps
    << " canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"true\""
       " maxOutputDerivativeOrder=\"0\"/>\n";
  o << "  <UnitDefinitions>\n";
  for (const std::string& u : used_units) {
    o << "    <Unit name=\"" << escape(u) << "\">" << base_unit_xml(unit_table().at(u))
      << "</Unit>\n";
  }
  o << "  </UnitDefinitions>\n";
  o << "  <LogCategories>\n"
    << "    <Category name=\"logEvents\" description=\"State events such as tire lift-off\"/>\n"
    << "    <Category name=\"logStatusWarning\" description=\"Warnings\"/>\n"
    << "    <Category name=\"logStatusError\" description=\"Errors: bad calls and parameters\"/>\n"
    << "  </LogCategories>\n";
  o << "  <DefaultExperiment startTime=\"0\" stopTime=\"1\" tolerance=\"1e-08\" "
       "stepSize=\"0.001\"/>\n";
  o << "  <ModelVariables>\n";
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const Variable& v = vars[i];
    o << "    <!-- index " << i + 1 << " -->\n";
    o << "    <ScalarVariable name=\"" << escape(v.name) << "\" valueReference=\"" << i
      << "\" description=\"" << escape(v.description) << "\" causality=\""
      << causality_name(v.causality) << "\" variability=\"" << variability_name(v.variability)
      << "\"";
    const bool has_start = v.causality == Causality::parameter ||
                           v.causality == Causality::input || v.role == Role::state;
    if (v.causality == Causality::calculated_parameter || v.causality == Causality::output ||
        v.role == Role::derivative) {
      o << " initial=\"calculated\"";
    } else if (v.causality == Causality::parameter || v.role == Role::state) {
      o << " initial=\"exact\"";
    }
    o << ">\n      ";
    switch (v.type) {
      case Type::real:
        o << "<Real unit=\"" << escape(v.unit) << "\"";
        if (v.role == Role::derivative) o << " derivative=\"" << state_index[v.index] << "\"";
        if (has_start) o << " start=\"" << number(v.start) << "\"";
        if (v.min > -std::numeric_limits<double>::infinity()) o << " min=\"" << number(v.min) << "\"";
        if (v.max < std::numeric_limits<double>::infinity()) o << " max=\"" << number(v.max) << "\"";
        o << "/>";
        break;
      case Type::boolean:
        o << "<Boolean start=\"" << (v.boolean_start ? "true" : "false") << "\"/>";
        break;
      case Type::string:
        o << "<String start=\"" << escape(v.string_start) << "\"/>";
        break;
    }
    o << "\n    </ScalarVariable>\n";
  }
  o << "  </ModelVariables>\n";
  o << "  <ModelStructure>\n";
  o << "    <Outputs>\n";
  for (std::size_t k = 0; k < output_index.size(); ++k) {
    o << "      <Unknown index=\"" << output_index[k] << "\" dependencies=\""
      << join(deps[nx + k]) << "\"/>\n";
  }
  o << "    </Outputs>\n    <Derivatives>\n";
  for (int k = 0; k < nx; ++k) {
    o << "      <Unknown index=\"" << derivative_index[k] << "\" dependencies=\"" << join(deps[k])
      << "\"/>\n";
  }
  o << "    </Derivatives>\n    <InitialUnknowns>\n";
  // FMI 2.0 section 2.2.8: outputs, calculated parameters and state derivatives, in index order.
  std::vector<std::pair<int, std::vector<int>>> initial;
  for (std::size_t k = 0; k < output_index.size(); ++k)
    initial.emplace_back(output_index[k], with_parameters(deps[nx + k]));
  for (int k = 0; k < nx; ++k) initial.emplace_back(derivative_index[k], with_parameters(deps[k]));
  for (std::size_t i = 0; i < vars.size(); ++i)
    if (vars[i].causality == Causality::calculated_parameter)
      initial.emplace_back(static_cast<int>(i) + 1, parameter_indices);
  std::sort(initial.begin(), initial.end());
  for (const auto& [index, d] : initial) {
    o << "      <Unknown index=\"" << index << "\" dependencies=\"" << join(d) << "\"/>\n";
  }
  o << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";

  std::string xml = o.str();
  const std::string guid = hash_guid(xml);
  xml.replace(xml.find("@GUID@"), 6, guid);
  return xml;
}

std::string guid_of(const std::string& xml) {
  const std::string key = "guid=\"";
  const auto b = xml.find(key);
  if (b == std::string::npos) return {};
  const auto e = xml.find('"', b + key.size());
  return xml.substr(b + key.size(), e - b - key.size());
}

}  // namespace mowersim::fmu
