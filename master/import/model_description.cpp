#include "master/import/model_description.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <string_view>

#include "master/import/archive.hpp"

namespace mowersim::import {

namespace {

class Parser {
 public:
  Parser(std::filesystem::path file, std::string text) : file_(std::move(file)), text_(std::move(text)) {
    for (std::size_t i = 0; i < text_.size(); ++i)
      if (text_[i] == '\n') newlines_.push_back(static_cast<std::ptrdiff_t>(i));
  }

  // 1-based line of a character offset (0 when unknown); a search in the newline offsets, since
  // every variable asks (a plate's description has a thousand of them in 800 kB).
  int line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    const auto before = std::lower_bound(newlines_.begin(), newlines_.end(), offset);
    return 1 + static_cast<int>(before - newlines_.begin());
  }
  [[noreturn]] void error(const pugi::xml_node& node, const std::string& what) const {
    throw ImportError(file_.string() + ":" + std::to_string(line_of(node.offset_debug())) + ": " + what);
  }
  std::string required(const pugi::xml_node& node, const char* attr) const {
    const pugi::xml_attribute a = node.attribute(attr);
    if (!a) error(node, std::string("<") + node.name() + "> has no attribute '" + attr + "'");
    return a.value();
  }
  long long integer(const pugi::xml_node& node, const char* attr, const std::string& text) const {
    long long v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size()) {
      error(node, std::string("attribute ") + attr + "=\"" + text + "\" is not an integer");
    }
    return v;
  }
  double real(const pugi::xml_node& node, const char* attr, const std::string& text) const {
    double v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size()) {
      error(node, std::string("attribute ") + attr + "=\"" + text + "\" is not a number");
    }
    return v;
  }
  // A whitespace-separated list of 1-based variable indices. Scanned in place with from_chars
  // (the 48-element beam's ModelStructure lists 3 MB of them).
  std::vector<int> index_list(const pugi::xml_node& node, const char* attr, int count) const {
    std::vector<int> out;
    const std::string_view list = node.attribute(attr).value();
    const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    std::size_t i = 0;
    while (true) {
      while (i < list.size() && is_space(list[i])) ++i;
      if (i == list.size()) break;
      std::size_t end = i;
      while (end < list.size() && !is_space(list[end])) ++end;
      const std::string_view tok = list.substr(i, end - i);
      long long v = 0;
      const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
      if (r.ec != std::errc() || r.ptr != tok.data() + tok.size()) {
        error(node,
              std::string("attribute ") + attr + "=\"" + std::string(tok) + "\" is not an integer");
      }
      if (v < 1 || v > count) {
        error(node, std::string(attr) + " refers to variable index " + std::string(tok) +
                        ", the model has " + std::to_string(count) + " variables");
      }
      out.push_back(static_cast<int>(v));
      i = end;
    }
    return out;
  }

  const std::string& text() const { return text_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::string text_;
  std::vector<std::ptrdiff_t> newlines_;  // offsets of the '\n' characters, ascending
};

bool is_true(const pugi::xml_node& n, const char* attr) {
  const std::string v = n.attribute(attr).value();
  return v == "true" || v == "1";
}

}  // namespace

const ScalarVariable& ModelDescription::variable(const std::string& name) const {
  const auto it = by_name.find(name);
  if (it == by_name.end()) {
    throw std::out_of_range("model '" + model_name + "' has no variable '" + name + "'");
  }
  return variables[it->second];
}

std::vector<int> ModelDescription::states() const {
  std::vector<int> s;
  for (const Unknown& d : derivatives) s.push_back(variables[d.index - 1].derivative_of - 1);
  return s;
}

ModelDescription read_model_description(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ImportError(file.string() + ": cannot open the model description");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_model_description(ss.str(), file);
}

ModelDescription parse_model_description(const std::string& text, const std::filesystem::path& file) {
  Parser p(file, text);

  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_buffer(p.text().data(), p.text().size());
  if (!res) {
    throw ImportError(file.string() + ":" + std::to_string(p.line_of(res.offset)) +
                      ": malformed XML: " + res.description());
  }
  const pugi::xml_node root = doc.child("fmiModelDescription");
  if (!root) throw ImportError(file.string() + ": no <fmiModelDescription> root element");

  ModelDescription md;
  md.fmi_version = p.required(root, "fmiVersion");
  if (md.fmi_version.rfind("2.", 0) != 0) {
    p.error(root, "fmiVersion \"" + md.fmi_version + "\" is not FMI 2.0");
  }
  md.model_name = p.required(root, "modelName");
  md.guid = p.required(root, "guid");
  if (const auto a = root.attribute("numberOfEventIndicators")) {
    md.number_of_event_indicators = static_cast<int>(p.integer(root, "numberOfEventIndicators", a.value()));
  }
  if (const auto me = root.child("ModelExchange")) {
    md.me_identifier = p.required(me, "modelIdentifier");
    md.provides_directional_derivative |= is_true(me, "providesDirectionalDerivative");
    md.can_get_and_set_fmu_state |= is_true(me, "canGetAndSetFMUstate");
    md.only_once_per_process |= is_true(me, "canBeInstantiatedOnlyOncePerProcess");
  }
  if (const auto cs = root.child("CoSimulation")) {
    md.cs_identifier = p.required(cs, "modelIdentifier");
    md.provides_directional_derivative |= is_true(cs, "providesDirectionalDerivative");
    md.can_get_and_set_fmu_state |= is_true(cs, "canGetAndSetFMUstate");
    md.can_interpolate_inputs = is_true(cs, "canInterpolateInputs");
    md.only_once_per_process |= is_true(cs, "canBeInstantiatedOnlyOncePerProcess");
  }
  if (md.me_identifier.empty() && md.cs_identifier.empty()) {
    p.error(root, "neither <ModelExchange> nor <CoSimulation> is declared");
  }

  const pugi::xml_node vars = root.child("ModelVariables");
  if (!vars) p.error(root, "no <ModelVariables>");
  for (const pugi::xml_node sv : vars.children("ScalarVariable")) {
    ScalarVariable v;
    v.line = p.line_of(sv.offset_debug());
    v.name = p.required(sv, "name");
    v.value_reference = static_cast<fmi2ValueReference>(
        p.integer(sv, "valueReference", p.required(sv, "valueReference")));
    v.description = sv.attribute("description").value();
    if (const auto a = sv.attribute("causality")) v.causality = a.value();
    if (const auto a = sv.attribute("variability")) v.variability = a.value();
    v.initial = sv.attribute("initial").value();
    const pugi::xml_node t = sv.first_child();
    const std::string tn = t.name();
    if (tn == "Real") {
      v.type = VariableType::real;
      v.unit = t.attribute("unit").value();
      if (const auto a = t.attribute("start")) v.start = p.real(t, "start", a.value());
      if (const auto a = t.attribute("derivative")) {
        v.derivative_of = static_cast<int>(p.integer(t, "derivative", a.value()));
      }
    } else if (tn == "Integer" || tn == "Enumeration") {
      v.type = tn == "Integer" ? VariableType::integer : VariableType::enumeration;
      if (const auto a = t.attribute("start")) v.start = static_cast<double>(p.integer(t, "start", a.value()));
    } else if (tn == "Boolean") {
      v.type = VariableType::boolean;
      if (const auto a = t.attribute("start")) {
        const std::string s = a.value();
        if (s != "true" && s != "false" && s != "1" && s != "0") p.error(t, "Boolean start \"" + s + "\"");
        v.start = (s == "true" || s == "1") ? 1.0 : 0.0;
      }
    } else if (tn == "String") {
      v.type = VariableType::string;
      if (const auto a = t.attribute("start")) v.start_string = a.value();
    } else {
      p.error(sv, "variable '" + v.name + "' has no type element (Real, Integer, Boolean, String)");
    }
    if (md.by_name.count(v.name)) p.error(sv, "variable name '" + v.name + "' is used twice");
    md.by_name[v.name] = static_cast<int>(md.variables.size());
    md.variables.push_back(std::move(v));
  }
  const int count = static_cast<int>(md.variables.size());
  for (const ScalarVariable& v : md.variables) {
    if (v.derivative_of < 0 || v.derivative_of > count) {
      throw ImportError(p.file().string() + ":" + std::to_string(v.line) + ": derivative of '" +
                        v.name + "' refers to index " + std::to_string(v.derivative_of));
    }
  }

  const pugi::xml_node ms = root.child("ModelStructure");
  if (!ms) p.error(root, "no <ModelStructure>");
  auto read_list = [&](const char* name, std::vector<Unknown>& out) {
    for (const pugi::xml_node u : ms.child(name).children("Unknown")) {
      Unknown k;
      k.index = static_cast<int>(p.integer(u, "index", p.required(u, "index")));
      if (k.index < 1 || k.index > count) {
        p.error(u, std::string(name) + " lists index " + std::to_string(k.index) +
                       ", the model has " + std::to_string(count) + " variables");
      }
      k.has_dependencies = static_cast<bool>(u.attribute("dependencies"));
      k.dependencies = p.index_list(u, "dependencies", count);
      out.push_back(std::move(k));
    }
  };
  read_list("Outputs", md.outputs);
  read_list("Derivatives", md.derivatives);
  read_list("InitialUnknowns", md.initial_unknowns);
  for (const Unknown& d : md.derivatives) {
    if (md.variables[d.index - 1].derivative_of == 0) {
      throw ImportError(p.file().string() + ":" + std::to_string(md.variables[d.index - 1].line) +
                        ": <Derivatives> lists '" + md.variables[d.index - 1].name +
                        "', which has no derivative attribute");
    }
  }
  return md;
}

}  // namespace mowersim::import
