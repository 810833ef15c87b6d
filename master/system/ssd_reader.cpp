// SSP 1.0 reader: the System Structure Description (.ssd), its parameter sets (.ssv, inline or
// external) and mowersim's mechanics annotation, checked against the FMUs' model descriptions.
// Element and attribute names are those of the SSP 1.0 standard (Modelica Association, 2019);
// the annotation schema is mowersim's own (docs/ssd.md).
#include "master/system/ssd_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <pugixml.hpp>
#include <sstream>
#include <string_view>

#include "master/import/fmu.hpp"
#include "master/import/model_description.hpp"

namespace mowersim::system {

namespace fs = std::filesystem;

SystemError::SystemError(const fs::path& file, int line, const std::string& message)
    : std::runtime_error(file.string() + ":" + std::to_string(line) + ": " + message),
      file_(file),
      line_(line),
      message_(message) {}

namespace {

// Namespaces of SSP 1.0 (section 1.4 of the standard) and of our annotation.
constexpr const char* kSsdNs = "http://ssp-standard.org/SSP1/SystemStructureDescription";
constexpr const char* kSscNs = "http://ssp-standard.org/SSP1/SystemStructureCommon";
constexpr const char* kSsvNs = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
constexpr const char* kMechanicsNs = "urn:mowersim:mechanics:1";
constexpr const char* kMechanicsType = "org.mowersim.mechanics";
constexpr const char* kFmuType = "application/x-fmu-sharedlibrary";
constexpr const char* kParameterSetType = "application/x-ssp-parameter-set";
constexpr const char* kGround = "ground";

// A hand-typed unit vector such as "0.7071 0.7071 0" has |e| - 1 of about 1e-5; anything
// further from 1 than this (dimensionless) is a mistake, not rounding. Accepted vectors are
// normalized exactly.
constexpr double kUnitTolerance = 1e-4;
// A Real parameter whose magnitude is above this, or nonzero below 1e-20, is refused as a typo
// (a lost exponent sign, a value in the wrong unit): steel's Young's modulus is 2.1e11 Pa, and a
// thin section's second moment of area about 1e-12 m^4 (docs/hardening.md, "Bad input").
constexpr double kAbsurdMagnitude = 1e15, kTinyMagnitude = 1e-20;

// A parsed XML file that knows the line of every element (pugixml gives byte offsets).
class XmlFile {
 public:
  explicit XmlFile(const fs::path& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SystemError(path, 0, "cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    const std::string content = text.str();
    for (std::size_t i = 0; i < content.size(); ++i)
      if (content[i] == '\n') newlines_.push_back(static_cast<std::ptrdiff_t>(i));
    const pugi::xml_parse_result result = doc_.load_buffer(content.data(), content.size());
    if (!result)
      throw SystemError(path, line_of(result.offset),
                        std::string("malformed XML: ") + result.description());
  }
  XmlFile(const XmlFile&) = delete;
  XmlFile& operator=(const XmlFile&) = delete;

  const fs::path& path() const { return path_; }
  pugi::xml_node root() const { return doc_.document_element(); }
  int line(pugi::xml_node node) const { return line_of(node.offset_debug()); }
  [[noreturn]] void fail(pugi::xml_node node, const std::string& message) const {
    throw SystemError(path_, line(node), message);
  }

 private:
  // 1-based line of a byte offset: one more than the number of newlines before it.
  int line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) -
                                newlines_.begin());
  }

  fs::path path_;
  std::vector<std::ptrdiff_t> newlines_;
  pugi::xml_document doc_;
};

// --- Namespace-aware names (pugixml keeps "prefix:local" as one string). ----------------------

std::string_view local_name(pugi::xml_node node) {
  std::string_view name = node.name();
  const auto colon = name.find(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

std::string namespace_uri(pugi::xml_node node) {
  std::string_view name = node.name();
  const auto colon = name.find(':');
  const std::string attribute =
      colon == std::string_view::npos ? "xmlns" : "xmlns:" + std::string(name.substr(0, colon));
  for (pugi::xml_node n = node; n; n = n.parent())
    if (pugi::xml_attribute a = n.attribute(attribute.c_str())) return a.value();
  return "";
}

bool is(pugi::xml_node node, const char* ns, std::string_view local) {
  return node.type() == pugi::node_element && local_name(node) == local &&
         namespace_uri(node) == ns;
}

// Element children of `node` in namespace `ns` with local name `local`.
std::vector<pugi::xml_node> children(pugi::xml_node node, const char* ns, std::string_view local) {
  std::vector<pugi::xml_node> out;
  for (pugi::xml_node c : node.children())
    if (is(c, ns, local)) out.push_back(c);
  return out;
}

pugi::xml_node child(pugi::xml_node node, const char* ns, std::string_view local) {
  for (pugi::xml_node c : node.children())
    if (is(c, ns, local)) return c;
  return {};
}

std::string required(const XmlFile& file, pugi::xml_node node, const char* attribute) {
  pugi::xml_attribute a = node.attribute(attribute);
  if (!a || a.value()[0] == '\0')
    file.fail(node, std::string(node.name()) + " has no attribute '" + attribute + "'");
  return a.value();
}

// --- Values. ---------------------------------------------------------------------------------

std::optional<double> to_double(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
    text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
    text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

double real_attribute(const XmlFile& file, pugi::xml_node node, const char* attribute) {
  const std::string text = required(file, node, attribute);
  const auto value = to_double(text);
  if (!value) file.fail(node, std::string(attribute) + "=\"" + text + "\" is not a finite number");
  return *value;
}

// xs:boolean: true, false, 1, 0.
bool boolean_attribute(const XmlFile& file, pugi::xml_node node, const char* attribute) {
  const std::string text = required(file, node, attribute);
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  file.fail(node, std::string(attribute) + "=\"" + text + "\" is not a boolean (true or false)");
}

// A whitespace-separated list of finite numbers of length `count`.
std::vector<double> number_list(const XmlFile& file, pugi::xml_node node, const char* attribute,
                                std::size_t count) {
  const std::string text = required(file, node, attribute);
  std::istringstream words(text);
  std::vector<double> values;
  for (std::string word; words >> word;) {
    const auto value = to_double(word);
    if (!value)
      file.fail(node, std::string(attribute) + "=\"" + text + "\": '" + word +
                          "' is not a finite number");
    values.push_back(*value);
  }
  if (values.size() != count)
    file.fail(node, std::string(attribute) + "=\"" + text + "\" has " +
                        std::to_string(values.size()) + " numbers, expected " +
                        std::to_string(count));
  return values;
}

Eigen::Vector3d unit_vector(const XmlFile& file, pugi::xml_node node, const char* attribute) {
  const std::vector<double> v = number_list(file, node, attribute, 3);
  const Eigen::Vector3d e(v[0], v[1], v[2]);
  const double norm = e.norm();
  if (norm == 0.0) file.fail(node, std::string(attribute) + " is the zero vector");
  if (std::abs(norm - 1.0) > kUnitTolerance)
    file.fail(node, std::string(attribute) + "=\"" + node.attribute(attribute).value() +
                        "\" is not a unit vector (length " + std::to_string(norm) + ")");
  return e / norm;
}

const char* kind_name(ParameterValue::Kind kind) {
  switch (kind) {
    case ParameterValue::Kind::real:
      return "Real";
    case ParameterValue::Kind::boolean:
      return "Boolean";
    case ParameterValue::Kind::string:
      return "String";
  }
  return "?";
}

const char* type_name(import::VariableType type) {
  switch (type) {
    case import::VariableType::real:
      return "Real";
    case import::VariableType::integer:
      return "Integer";
    case import::VariableType::boolean:
      return "Boolean";
    case import::VariableType::string:
      return "String";
    case import::VariableType::enumeration:
      return "Enumeration";
  }
  return "?";
}

bool same_type(ParameterValue::Kind kind, import::VariableType type) {
  return (kind == ParameterValue::Kind::real && type == import::VariableType::real) ||
         (kind == ParameterValue::Kind::boolean && type == import::VariableType::boolean) ||
         (kind == ParameterValue::Kind::string && type == import::VariableType::string);
}

std::string unit_text(const std::string& unit) {
  return unit.empty() ? "no unit" : "'" + unit + "'";
}

// A parameter value as written in a parameter set, before it is matched to a component.
struct RawParameter {
  std::string name;  // with the binding's prefix
  ParameterValue value;
  std::string unit;  // empty if none given
  const XmlFile* file = nullptr;
  pugi::xml_node node;
};

struct Component {
  ComponentSpec spec;
  std::shared_ptr<const import::ModelDescription> description;
  bool declares_connectors = false;
  std::map<std::string, int> connectors;   // declared connector -> line
  std::map<std::string, std::size_t> set;  // parameter -> index in spec.parameters
};

class Reader {
 public:
  explicit Reader(const fs::path& ssd) : ssd_(ssd) {}

  SystemSpec read() {
    const pugi::xml_node root = ssd_.root();
    if (!is(root, kSsdNs, "SystemStructureDescription"))
      ssd_.fail(root, std::string("the root element is <") + root.name() +
                          ">, not ssd:SystemStructureDescription (namespace " + kSsdNs + ")");
    if (pugi::xml_attribute version = root.attribute("version");
        version && std::string_view(version.value()) != "1.0")
      ssd_.fail(root, std::string("SSP version ") + version.value() + " is not supported (1.0)");
    const pugi::xml_node system = child(root, kSsdNs, "System");
    if (!system) ssd_.fail(root, "no ssd:System");
    spec_.name = required(ssd_, system, "name");
    spec_.file = fs::absolute(ssd_.path()).lexically_normal();

    if (pugi::xml_node elements = child(system, kSsdNs, "Elements")) read_elements(elements);
    // Bindings of the system itself address "component.variable" and apply after the
    // components' own bindings, so the system's values override them (docs/ssd.md).
    if (pugi::xml_node bindings = child(system, kSsdNs, "ParameterBindings"))
      for (const RawParameter& p : read_bindings(bindings)) apply_system_parameter(p);
    if (pugi::xml_node connectors = child(system, kSsdNs, "Connectors"))
      ssd_.fail(connectors,
                "connectors of the system itself are not supported (only of its "
                "components)");
    if (pugi::xml_node connections = child(system, kSsdNs, "Connections"))
      read_connections(connections);
    if (pugi::xml_node annotations = child(system, kSsdNs, "Annotations"))
      read_annotations(annotations);

    for (Component& c : components_) spec_.components.push_back(std::move(c.spec));
    return std::move(spec_);
  }

 private:
  // --- Components. ---------------------------------------------------------------------------

  void read_elements(pugi::xml_node elements) {
    for (pugi::xml_node e : elements.children()) {
      if (e.type() != pugi::node_element) continue;
      if (is(e, kSsdNs, "Component")) {
        read_component(e);
      } else if (is(e, kSsdNs, "System")) {
        ssd_.fail(e, "nested systems are not supported");
      } else if (is(e, kSsdNs, "SignalDictionaryReference")) {
        ssd_.fail(e, "signal dictionaries are not supported");
      } else {
        ssd_.fail(e, std::string("unexpected element <") + e.name() + "> in ssd:Elements");
      }
    }
  }

  void read_component(pugi::xml_node node) {
    Component c;
    c.spec.name = required(ssd_, node, "name");
    c.spec.line = ssd_.line(node);
    const std::string& name = c.spec.name;
    if (name.find('.') != std::string::npos)
      ssd_.fail(node, "component name '" + name +
                          "' contains '.', which separates component and port or variable");
    if (name == kGround)
      ssd_.fail(node, "component name 'ground' is reserved for joints to the ground");
    if (auto it = index_.find(name); it != index_.end())
      ssd_.fail(node, "duplicate component name '" + name + "' (first at line " +
                          std::to_string(components_[it->second].spec.line) + ")");
    if (pugi::xml_attribute type = node.attribute("type");
        type && std::string_view(type.value()) != kFmuType)
      ssd_.fail(node, "component '" + name + "' has type '" + type.value() + "'; only " + kFmuType +
                          " is supported");

    // Sources are resolved relative to the folder of the .ssd (SSP 1.0 resolves relative URIs
    // against the SSD's own location).
    const std::string source = required(ssd_, node, "source");
    fs::path fmu = source;
    if (source.rfind("file:", 0) == 0)
      ssd_.fail(node, "source '" + source + "': give a path relative to the .ssd, not a URI");
    if (fmu.is_relative()) fmu = ssd_.path().parent_path() / fmu;
    fmu = fs::absolute(fmu).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(fmu, ec))
      ssd_.fail(node, "FMU file '" + fmu.string() + "' of component '" + name +
                          "' does not exist (source=\"" + source +
                          "\", resolved relative to the .ssd)");
    c.spec.fmu = fmu;
    c.description = description_of(fmu, node);

    if (pugi::xml_node connectors = child(node, kSsdNs, "Connectors")) {
      c.declares_connectors = true;
      for (pugi::xml_node k : children(connectors, kSsdNs, "Connector")) read_connector(c, k);
    }
    index_[name] = components_.size();
    components_.push_back(std::move(c));
    Component& added = components_.back();
    if (pugi::xml_node bindings = child(node, kSsdNs, "ParameterBindings"))
      for (const RawParameter& p : read_bindings(bindings)) apply(added, p.name, p);
  }

  // The model description of an FMU, read once per file (several tires share one FMU; a
  // system read again finds it parsed: import::archive_model_description). Only
  // modelDescription.xml is needed: it is read from the checked archive into memory, nothing
  // is unpacked and the library not loaded.
  std::shared_ptr<const import::ModelDescription> description_of(const fs::path& fmu,
                                                                 pugi::xml_node node) {
    if (auto it = descriptions_.find(fmu); it != descriptions_.end()) return it->second;
    try {
      auto md = import::archive_model_description(fmu);
      descriptions_[fmu] = md;
      return md;
    } catch (const SystemError&) {
      throw;
    } catch (const std::exception& e) {
      ssd_.fail(node, "cannot read FMU '" + fmu.string() + "': " + e.what());
    }
  }

  static std::string describe(const Component& c) {
    return "component '" + c.spec.name + "' (" + c.spec.fmu.filename().string() + ")";
  }

  const import::ScalarVariable* find_variable(const Component& c, const std::string& name) const {
    const auto it = c.description->by_name.find(name);
    return it == c.description->by_name.end() ? nullptr : &c.description->variables[it->second];
  }

  // An ssd:Connector of a component: it must exist in the FMU with the same kind, type and unit.
  void read_connector(Component& c, pugi::xml_node node) {
    const std::string name = required(ssd_, node, "name");
    const std::string kind = required(ssd_, node, "kind");
    if (auto it = c.connectors.find(name); it != c.connectors.end())
      ssd_.fail(node, "duplicate connector '" + name + "' of component '" + c.spec.name +
                          "' (first at line " + std::to_string(it->second) + ")");
    const import::ScalarVariable* v = find_variable(c, name);
    if (!v)
      ssd_.fail(node, "unknown connector '" + name + "': " + describe(c) + " has no such variable");
    if (kind != v->causality)
      ssd_.fail(node, "connector '" + c.spec.name + "." + name + "' has kind '" + kind +
                          "' but the FMU variable's causality is '" + v->causality + "'");
    for (pugi::xml_node t : node.children()) {
      if (t.type() != pugi::node_element || namespace_uri(t) != kSscNs) continue;
      const std::string_view type = local_name(t);
      if (type != type_name(v->type))
        ssd_.fail(t, "connector '" + c.spec.name + "." + name + "' is declared " +
                         std::string(type) + " but the FMU variable is " + type_name(v->type));
      if (pugi::xml_attribute unit = t.attribute("unit"); unit && unit.value() != v->unit)
        ssd_.fail(t, "unit mismatch on connector '" + c.spec.name + "." + name + "': declared '" +
                         unit.value() + "', FMU variable in " + unit_text(v->unit));
    }
    c.connectors[name] = ssd_.line(node);
  }

  // --- Parameters. ---------------------------------------------------------------------------

  std::vector<RawParameter> read_bindings(pugi::xml_node bindings) {
    std::vector<RawParameter> out;
    for (pugi::xml_node b : children(bindings, kSsdNs, "ParameterBinding")) {
      if (pugi::xml_attribute type = b.attribute("type");
          type && std::string_view(type.value()) != kParameterSetType)
        ssd_.fail(b, std::string("parameter binding of type '") + type.value() +
                         "' is not supported (" + kParameterSetType + ")");
      if (child(b, kSsdNs, "ParameterMapping"))
        ssd_.fail(b, "parameter mappings (ssd:ParameterMapping) are not supported");
      const std::string prefix = b.attribute("prefix").value();
      const pugi::xml_node values = child(b, kSsdNs, "ParameterValues");
      std::vector<RawParameter> set;
      if (pugi::xml_attribute source = b.attribute("source")) {
        if (values)
          ssd_.fail(b, "parameter binding has both a source and inline ssd:ParameterValues");
        if (pugi::xml_attribute base = b.attribute("sourceBase");
            base && std::string_view(base.value()) != "SSD")
          ssd_.fail(b, std::string("sourceBase='") + base.value() +
                           "' is not supported; sources are relative to the .ssd");
        fs::path ssv = source.value();
        if (ssv.is_relative()) ssv = ssd_.path().parent_path() / ssv;
        std::error_code ec;
        if (fs::exists(ssv, ec) && !fs::is_regular_file(ssv, ec))
          ssd_.fail(b, "parameter file '" + ssv.string() +
                           "' is not a regular file (a folder, FIFO or device; source=\"" +
                           source.value() + "\")");
        if (!fs::is_regular_file(ssv, ec))
          ssd_.fail(b, "parameter file '" + ssv.string() + "' does not exist (source=\"" +
                           source.value() + "\", resolved relative to the .ssd)");
        ssv_files_.push_back(std::make_unique<XmlFile>(ssv));
        const XmlFile& file = *ssv_files_.back();
        read_parameter_set(file, file.root(), set);
      } else {
        if (!values) ssd_.fail(b, "parameter binding has neither a source nor ssd:ParameterValues");
        const pugi::xml_node set_node = child(values, kSsvNs, "ParameterSet");
        if (!set_node) ssd_.fail(values, "ssd:ParameterValues holds no ssv:ParameterSet");
        read_parameter_set(ssd_, set_node, set);
      }
      for (RawParameter& p : set) {
        p.name = prefix + p.name;
        out.push_back(std::move(p));
      }
    }
    return out;
  }

  static void read_parameter_set(const XmlFile& file, pugi::xml_node set,
                                 std::vector<RawParameter>& out) {
    if (!is(set, kSsvNs, "ParameterSet"))
      file.fail(set, std::string("expected ssv:ParameterSet (namespace ") + kSsvNs + "), found <" +
                         set.name() + ">");
    std::map<std::string, int> seen;
    const pugi::xml_node parameters = child(set, kSsvNs, "Parameters");
    for (pugi::xml_node p : children(parameters, kSsvNs, "Parameter")) {
      RawParameter raw;
      raw.file = &file;
      raw.node = p;
      raw.name = required(file, p, "name");
      raw.value.name = raw.name;
      raw.value.file = file.path();
      raw.value.line = file.line(p);
      if (auto [it, added] = seen.emplace(raw.name, raw.value.line); !added)
        file.fail(p, "duplicate parameter '" + raw.name + "' (first at line " +
                         std::to_string(it->second) + ")");
      pugi::xml_node value;
      for (pugi::xml_node c : p.children())
        if (c.type() == pugi::node_element && namespace_uri(c) == kSsvNs) {
          value = c;
          break;
        }
      if (!value) file.fail(p, "parameter '" + raw.name + "' has no value");
      const std::string_view type = local_name(value);
      if (type == "Real") {
        raw.value.kind = ParameterValue::Kind::real;
        raw.value.real = real_attribute(file, value, "value");
        if (const double m = std::abs(raw.value.real);
            m > kAbsurdMagnitude || (m > 0.0 && m < kTinyMagnitude))
          file.fail(value, "parameter '" + raw.name + "' = " + value.attribute("value").value() +
                               " is absurd: SI values of a vehicle model lie between 1e-20 and "
                               "1e15 in magnitude (or are 0)");
        raw.unit = value.attribute("unit").value();
      } else if (type == "Boolean") {
        raw.value.kind = ParameterValue::Kind::boolean;
        raw.value.boolean = boolean_attribute(file, value, "value");
      } else if (type == "String") {
        raw.value.kind = ParameterValue::Kind::string;
        if (!value.attribute("value")) file.fail(value, "ssv:String has no attribute 'value'");
        raw.value.string = value.attribute("value").value();
      } else {
        file.fail(value, "parameter '" + raw.name + "': ssv:" + std::string(type) +
                             " values are not supported (Real, Boolean, String)");
      }
      out.push_back(std::move(raw));
    }
  }

  // A system-level parameter "component.variable".
  void apply_system_parameter(const RawParameter& p) {
    const auto dot = p.name.find('.');
    if (dot == std::string::npos || dot == 0)
      p.file->fail(p.node,
                   "parameter '" + p.name + "' of the system must be named 'component.variable'");
    const std::string component = p.name.substr(0, dot);
    const auto it = index_.find(component);
    if (it == index_.end())
      p.file->fail(p.node, "unknown component '" + component + "' in parameter '" + p.name + "'");
    apply(components_[it->second], p.name.substr(dot + 1), p);
  }

  void apply(Component& c, const std::string& variable, const RawParameter& p) {
    const std::string full = c.spec.name + "." + variable;
    if (variable == "gravity")
      p.file->fail(p.node, "parameter '" + full +
                               "': gravity is set for the whole system by the mechanics "
                               "annotation (gravity=\"true|false\"), not per component");
    const import::ScalarVariable* v = find_variable(c, variable);
    if (!v)
      p.file->fail(p.node, "unknown parameter '" + full + "': " + describe(c) +
                               " has no variable '" + variable + "'");
    if (v->causality != "parameter")
      p.file->fail(p.node, "'" + full + "' is not a parameter of " + describe(c) + " (causality '" +
                               v->causality + "')");
    if (!same_type(p.value.kind, v->type))
      p.file->fail(p.node, "parameter '" + full + "' is " + type_name(v->type) +
                               " in the FMU, but the value is " + kind_name(p.value.kind));
    if (!p.unit.empty() && p.unit != v->unit)
      p.file->fail(p.node, "unit mismatch for parameter '" + full + "': value in '" + p.unit +
                               "', FMU variable in " + unit_text(v->unit));
    ParameterValue value = p.value;
    value.name = variable;
    if (auto it = c.set.find(variable); it != c.set.end()) {
      c.spec.parameters[it->second] = value;  // a later binding overrides an earlier one
    } else {
      c.set[variable] = c.spec.parameters.size();
      c.spec.parameters.push_back(value);
    }
  }

  // --- Signal connections. -------------------------------------------------------------------

  Component& component_at(pugi::xml_node node, const std::string& name, const std::string& what) {
    const auto it = index_.find(name);
    if (it == index_.end()) ssd_.fail(node, "unknown component '" + name + "' in " + what);
    return components_[it->second];
  }

  const import::ScalarVariable& connector_of(pugi::xml_node node, const Component& c,
                                             const std::string& name) {
    const import::ScalarVariable* v = find_variable(c, name);
    if (!v)
      ssd_.fail(node, "unknown connector '" + c.spec.name + "." + name + "': " + describe(c) +
                          " has no variable '" + name + "'");
    if (c.declares_connectors && !c.connectors.count(name))
      ssd_.fail(node, "unknown connector '" + c.spec.name + "." + name +
                          "': not among the component's ssd:Connectors");
    return *v;
  }

  void read_connections(pugi::xml_node connections) {
    std::map<std::string, int> driven;  // "component.input" -> line of its connection
    for (pugi::xml_node n : children(connections, kSsdNs, "Connection")) {
      SignalConnection s;
      s.line = ssd_.line(n);
      if (!n.attribute("startElement") || !n.attribute("endElement"))
        ssd_.fail(n,
                  "connections to connectors of the system itself are not supported; give "
                  "startElement and endElement");
      s.from_component = required(ssd_, n, "startElement");
      s.from_variable = required(ssd_, n, "startConnector");
      s.to_component = required(ssd_, n, "endElement");
      s.to_variable = required(ssd_, n, "endConnector");
      for (pugi::xml_node t : n.children())
        if (t.type() == pugi::node_element && namespace_uri(t) == kSscNs)
          ssd_.fail(t,
                    std::string("connection transformations (") + t.name() + ") are not supported");
      const Component& from = component_at(n, s.from_component, "connection");
      const Component& to = component_at(n, s.to_component, "connection");
      const import::ScalarVariable& out = connector_of(n, from, s.from_variable);
      const import::ScalarVariable& in = connector_of(n, to, s.to_variable);
      const std::string a = s.from_component + "." + s.from_variable;
      const std::string b = s.to_component + "." + s.to_variable;
      if (out.causality != "output")
        ssd_.fail(n, "connection starts at '" + a + "', which is not an output (causality '" +
                         out.causality + "')");
      if (in.causality != "input")
        ssd_.fail(n, "connection ends at '" + b + "', which is not an input (causality '" +
                         in.causality + "')");
      if (out.type != in.type)
        ssd_.fail(n, "connection '" + a + "' -> '" + b + "' joins " + type_name(out.type) + " to " +
                         type_name(in.type));
      if (out.unit != in.unit)
        ssd_.fail(n, "unit mismatch in connection '" + a + "' (" + unit_text(out.unit) + ") -> '" +
                         b + "' (" + unit_text(in.unit) + ")");
      if (auto [it, added] = driven.emplace(b, s.line); !added)
        ssd_.fail(
            n, "input '" + b + "' is already connected (line " + std::to_string(it->second) + ")");
      spec_.connections.push_back(std::move(s));
    }
  }

  // --- Mechanics annotation. -----------------------------------------------------------------

  void read_annotations(pugi::xml_node annotations) {
    pugi::xml_node found;
    for (pugi::xml_node a : children(annotations, kSscNs, "Annotation")) {
      if (std::string_view(a.attribute("type").value()) != kMechanicsType) continue;
      if (found)
        ssd_.fail(a, std::string("second ") + kMechanicsType + " annotation (first at line " +
                         std::to_string(ssd_.line(found)) + ")");
      found = a;
    }
    if (!found) return;
    const std::vector<pugi::xml_node> mechanics = children(found, kMechanicsNs, "Mechanics");
    if (mechanics.size() != 1)
      ssd_.fail(found, std::string("the ") + kMechanicsType +
                           " annotation must hold exactly one <Mechanics> element in namespace " +
                           kMechanicsNs);
    read_mechanics(mechanics.front());
  }

  void read_mechanics(pugi::xml_node mechanics) {
    if (mechanics.attribute("gravity"))
      spec_.gravity = boolean_attribute(ssd_, mechanics, "gravity");
    std::map<std::string, int> joints, probes;
    for (pugi::xml_node e : mechanics.children()) {
      if (e.type() != pugi::node_element) continue;
      if (is(e, kMechanicsNs, "Joint")) {
        read_joint(e, joints);
      } else if (is(e, kMechanicsNs, "Probe")) {
        read_probe(e, probes);
      } else {
        ssd_.fail(e, std::string("unexpected element <") + e.name() +
                         "> in Mechanics (Joint or Probe, namespace " + kMechanicsNs + ")");
      }
    }
  }

  // "component.port" with a port p that exists (the FMU has p.x0), or "ground" if allowed.
  PortRef port_at(pugi::xml_node node, const char* attribute, const std::string& what,
                  bool ground_allowed) {
    const std::string text = required(ssd_, node, attribute);
    if (text == kGround) {
      if (!ground_allowed) ssd_.fail(node, what + ": " + attribute + " may not be the ground");
      return {};
    }
    const auto dot = text.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == text.size())
      ssd_.fail(node, what + ": " + attribute + "=\"" + text + "\" is not 'component.port'" +
                          (ground_allowed ? " or 'ground'" : ""));
    PortRef ref{text.substr(0, dot), text.substr(dot + 1)};
    const Component& c = component_at(node, ref.component, what);
    if (!find_variable(c, ref.port + ".x0"))
      ssd_.fail(node, what + ": " + describe(c) + " has no port '" + ref.port + "' (no variable '" +
                          ref.port + ".x0')");
    return ref;
  }

  static std::optional<JointType> joint_type(std::string_view text) {
    if (text == "fixed") return JointType::fixed;
    if (text == "spherical") return JointType::spherical;
    if (text == "revolute") return JointType::revolute;
    if (text == "rod") return JointType::rod;
    if (text == "bushing") return JointType::bushing;
    return std::nullopt;
  }

  void read_joint(pugi::xml_node node, std::map<std::string, int>& names) {
    JointSpec j;
    j.line = ssd_.line(node);
    j.name = required(ssd_, node, "name");
    if (auto [it, added] = names.emplace(j.name, j.line); !added)
      ssd_.fail(node, "duplicate joint name '" + j.name + "' (first at line " +
                          std::to_string(it->second) + ")");
    const std::string what = "joint '" + j.name + "'";
    const std::string type = required(ssd_, node, "type");
    const auto t = joint_type(type);
    if (!t)
      ssd_.fail(node, what + ": unknown joint type '" + type +
                          "' (fixed, spherical, revolute, rod, bushing)");
    j.type = *t;
    j.a = port_at(node, "a", what, false);
    j.b = port_at(node, "b", what, true);
    if (!j.b.is_ground() && j.a.component == j.b.component && j.a.port == j.b.port)
      ssd_.fail(node, what + " joins port '" + j.a.component + "." + j.a.port + "' to itself");
    if (j.type == JointType::revolute) {
      if (!node.attribute("axis")) ssd_.fail(node, what + ": a revolute joint needs an axis");
      j.axis = unit_vector(ssd_, node, "axis");
    } else if (node.attribute("axis")) {
      ssd_.fail(node, what + ": axis applies only to revolute joints");
    }
    const pugi::xml_node stiffness = child(node, kMechanicsNs, "Stiffness");
    const pugi::xml_node damping = child(node, kMechanicsNs, "Damping");
    for (pugi::xml_node c : node.children())
      if (c.type() == pugi::node_element && !is(c, kMechanicsNs, "Stiffness") &&
          !is(c, kMechanicsNs, "Damping"))
        ssd_.fail(c, what + ": unexpected element <" + c.name() + ">");
    if (j.type == JointType::bushing) {
      if (!stiffness) ssd_.fail(node, what + ": a bushing needs a <Stiffness>");
      j.stiffness = matrix6(stiffness, what + " stiffness");
      if (damping) j.damping = matrix6(damping, what + " damping");
    } else if (stiffness || damping) {
      ssd_.fail(stiffness ? stiffness : damping,
                what + ": stiffness and damping apply only to bushings");
    }
    spec_.joints.push_back(std::move(j));
  }

  // A 6x6 matrix in the order x y z rx ry rz: diagonal="6 numbers" or matrix="36 numbers"
  // (row-major), SI units (docs/ssd.md). Diagonal entries may not be negative.
  Eigen::Matrix<double, 6, 6> matrix6(pugi::xml_node node, const std::string& what) {
    const bool has_diagonal = node.attribute("diagonal");
    const bool has_matrix = node.attribute("matrix");
    if (has_diagonal == has_matrix)
      ssd_.fail(node, what +
                          ": give exactly one of diagonal=\"6 numbers\" or "
                          "matrix=\"36 numbers\"");
    Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
    if (has_diagonal) {
      const std::vector<double> d = number_list(ssd_, node, "diagonal", 6);
      for (int i = 0; i < 6; ++i) m(i, i) = d[i];
    } else {
      const std::vector<double> v = number_list(ssd_, node, "matrix", 36);
      for (int i = 0; i < 6; ++i)
        for (int k = 0; k < 6; ++k) m(i, k) = v[6 * i + k];
    }
    for (int i = 0; i < 6; ++i)
      if (m(i, i) < 0.0)
        ssd_.fail(node, what + ": diagonal entry " + std::to_string(i + 1) + " is negative");
    return m;
  }

  void read_probe(pugi::xml_node node, std::map<std::string, int>& names) {
    ProbeSpec p;
    p.line = ssd_.line(node);
    p.name = required(ssd_, node, "name");
    if (auto [it, added] = names.emplace(p.name, p.line); !added)
      ssd_.fail(node, "duplicate probe name '" + p.name + "' (first at line " +
                          std::to_string(it->second) + ")");
    const std::string what = "probe '" + p.name + "'";
    p.at = port_at(node, "at", what, false);
    if (node.attribute("direction")) p.direction = unit_vector(ssd_, node, "direction");
    if (node.attribute("gain")) {
      p.gain = real_attribute(ssd_, node, "gain");
      if (!(p.gain > 0.0)) ssd_.fail(node, what + ": gain must be positive");
    }
    spec_.probes.push_back(std::move(p));
  }

  XmlFile ssd_;
  SystemSpec spec_;
  std::vector<Component> components_;
  std::map<std::string, std::size_t> index_;
  std::map<fs::path, std::shared_ptr<const import::ModelDescription>> descriptions_;
  std::vector<std::unique_ptr<XmlFile>> ssv_files_;  // kept for the lines of their parameters
};

}  // namespace

SystemSpec read_ssd(const fs::path& ssd) { return Reader(ssd).read(); }

}  // namespace mowersim::system
