#include <flexflight/modeldesc/file_limits.hpp>
#include <flexflight/modeldesc/xml_reader.hpp>

#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_set>

namespace ff::md {
namespace {

class Parser {
 public:
  Parser(const std::string& text, std::string origin) : text_(text), origin_(std::move(origin)) {
    for (std::size_t i = 0; i < text_.size(); ++i)
      if (text_[i] == '\n') newlines_.push_back(i);
  }

  ModelDescription parse() {
    pugi::xml_document doc;
    const auto result = doc.load_buffer(text_.data(), text_.size(), pugi::parse_default);
    if (!result)
      throw DescriptionError(
          where(static_cast<std::size_t>(std::max<std::ptrdiff_t>(result.offset, 0))) +
          "malformed XML: " + result.description());
    auto root = doc.child("fmiModelDescription");
    if (!root) throw DescriptionError(origin_ + ": the root element is not <fmiModelDescription>");
    ModelDescription md;
    md.fmi_version = root.attribute("fmiVersion").as_string();
    if (md.fmi_version.rfind("2.", 0) != 0)
      fail(root, "fmiVersion is '" + md.fmi_version + "', this reader takes FMI 2.0 only");
    md.model_name = required(root, "modelName");
    md.guid = required(root, "guid");
    md.description = root.attribute("description").as_string();
    md.author = root.attribute("author").as_string();
    md.version = root.attribute("version").as_string();
    md.copyright = root.attribute("copyright").as_string();
    md.license = root.attribute("license").as_string();
    md.generation_tool = root.attribute("generationTool").as_string();
    md.generation_date_and_time = root.attribute("generationDateAndTime").as_string();
    md.variable_naming_convention = root.attribute("variableNamingConvention").as_string("flat");
    md.number_of_event_indicators = root.attribute("numberOfEventIndicators").as_int(0);
    if (auto me = root.child("ModelExchange"))
      md.model_exchange_identifier = required(me, "modelIdentifier");
    if (auto cs = root.child("CoSimulation")) md.co_simulation = co_simulation(cs);
    for (auto u : root.child("UnitDefinitions").children("Unit")) md.units.push_back(unit(u));
    for (auto t : root.child("TypeDefinitions").children("SimpleType"))
      md.types.push_back(simple_type(t));
    for (auto c : root.child("LogCategories").children("Category"))
      md.log_categories.push_back({required(c, "name"), c.attribute("description").as_string()});
    if (auto de = root.child("DefaultExperiment")) {
      md.default_experiment.start_time = opt_real(de, "startTime");
      md.default_experiment.stop_time = opt_real(de, "stopTime");
      md.default_experiment.tolerance = opt_real(de, "tolerance");
      md.default_experiment.step_size = opt_real(de, "stepSize");
    }
    auto vars = root.child("ModelVariables");
    if (!vars) fail(root, "<ModelVariables> is missing");
    std::unordered_set<std::string> names;
    for (auto sv : vars.children("ScalarVariable")) {
      md.variables.push_back(variable(sv));
      const ScalarVariable& v = md.variables.back();
      if (!names.insert(v.name).second)  // FMI 2.0 2.2.7: names are unique
        throw DescriptionError(where_line(v.source_line) + "variable name '" + v.name +
                               "' is used twice");
    }
    auto ms = root.child("ModelStructure");
    if (!ms) fail(root, "<ModelStructure> is missing");
    md.structure.outputs = unknowns(ms.child("Outputs"), md.variables.size());
    md.structure.derivatives = unknowns(ms.child("Derivatives"), md.variables.size());
    md.structure.initial_unknowns = unknowns(ms.child("InitialUnknowns"), md.variables.size());
    for (const auto& v : md.variables)
      if (!v.declared_type.empty() && md.find_type(v.declared_type) == nullptr)
        throw DescriptionError(where_line(v.source_line) + "variable '" + v.name +
                               "': declaredType '" + v.declared_type + "' is not defined");
    return md;
  }

 private:
  // Line numbers by binary search in the newline offsets: reading stays
  // linear in the file's size (counting from the start each time did not).
  int line_at(std::size_t offset) const {
    const auto before = std::lower_bound(newlines_.begin(), newlines_.end(), offset);
    return static_cast<int>(1 + (before - newlines_.begin()));
  }
  std::string where(std::size_t offset) const { return where_line(line_at(offset)); }
  std::string where_line(int line) const { return origin_ + ":" + std::to_string(line) + ": "; }
  int line_of(pugi::xml_node n) const {
    const auto off = n.offset_debug();
    return off < 0 ? 0 : line_at(static_cast<std::size_t>(off));
  }
  [[noreturn]] void fail(pugi::xml_node n, const std::string& msg) const {
    throw DescriptionError(where_line(line_of(n)) + "<" + n.name() + ">: " + msg);
  }
  std::string required(pugi::xml_node n, const char* name) const {
    auto a = n.attribute(name);
    if (!a) fail(n, std::string("attribute '") + name + "' is missing");
    return a.as_string();
  }
  double to_real(pugi::xml_node n, const char* name, const char* text) const {
    double x = 0;
    const char* end = text + std::strlen(text);
    while (text < end && *text == ' ') ++text;
    if (*text == '+') ++text;
    auto [p, ec] = std::from_chars(text, end, x);
    while (p < end && *p == ' ') ++p;
    if (ec != std::errc() || p != end)
      fail(n, std::string("attribute '") + name + "' is not a number: '" + text + "'");
    return x;
  }
  long long to_int(pugi::xml_node n, const char* name, const char* text) const {
    long long x = 0;
    const char* end = text + std::strlen(text);
    if (*text == '+') ++text;
    auto [p, ec] = std::from_chars(text, end, x);
    if (ec != std::errc() || p != end)
      fail(n, std::string("attribute '") + name + "' is not an integer: '" + text + "'");
    return x;
  }
  bool to_bool(pugi::xml_node n, const char* name, const char* text) const {
    const std::string s = text;
    if (s == "true" || s == "1") return true;
    if (s == "false" || s == "0") return false;
    fail(n, std::string("attribute '") + name + "' is not a boolean: '" + s + "'");
  }
  std::optional<double> opt_real(pugi::xml_node n, const char* name) const {
    auto a = n.attribute(name);
    if (!a) return std::nullopt;
    return to_real(n, name, a.value());
  }
  bool flag(pugi::xml_node n, const char* name, bool fallback = false) const {
    auto a = n.attribute(name);
    return a ? to_bool(n, name, a.value()) : fallback;
  }

  CoSimulationCapabilities co_simulation(pugi::xml_node n) const {
    CoSimulationCapabilities cs;
    cs.model_identifier = required(n, "modelIdentifier");
    cs.needs_execution_tool = flag(n, "needsExecutionTool");
    cs.can_handle_variable_communication_step_size =
        flag(n, "canHandleVariableCommunicationStepSize");
    cs.can_interpolate_inputs = flag(n, "canInterpolateInputs");
    cs.max_output_derivative_order = static_cast<int>(
        n.attribute("maxOutputDerivativeOrder")
            ? to_int(n, "maxOutputDerivativeOrder", n.attribute("maxOutputDerivativeOrder").value())
            : 0);
    cs.can_run_asynchronuously = flag(n, "canRunAsynchronuously");
    cs.can_be_instantiated_only_once_per_process = flag(n, "canBeInstantiatedOnlyOncePerProcess");
    cs.can_not_use_memory_management_functions = flag(n, "canNotUseMemoryManagementFunctions");
    cs.can_get_and_set_fmu_state = flag(n, "canGetAndSetFMUstate");
    cs.can_serialize_fmu_state = flag(n, "canSerializeFMUstate");
    cs.provides_directional_derivative = flag(n, "providesDirectionalDerivative");
    return cs;
  }

  Unit unit(pugi::xml_node n) const {
    Unit u;
    u.name = required(n, "name");
    if (auto b = n.child("BaseUnit")) {
      BaseUnit bu;
      auto e = [&](const char* k) {
        auto a = b.attribute(k);
        return a ? static_cast<int>(to_int(b, k, a.value())) : 0;
      };
      bu.kg = e("kg"), bu.m = e("m"), bu.s = e("s"), bu.A = e("A"), bu.K = e("K");
      bu.mol = e("mol"), bu.cd = e("cd"), bu.rad = e("rad");
      bu.factor = opt_real(b, "factor").value_or(1.0);
      bu.offset = opt_real(b, "offset").value_or(0.0);
      u.base_unit = bu;
    }
    for (auto d : n.children("DisplayUnit"))
      u.display_units.push_back({required(d, "name"), opt_real(d, "factor").value_or(1.0),
                                 opt_real(d, "offset").value_or(0.0)});
    return u;
  }

  static std::optional<VarType> type_of(const char* element) {
    const std::string e = element;
    if (e == "Real") return VarType::Real;
    if (e == "Integer") return VarType::Integer;
    if (e == "Boolean") return VarType::Boolean;
    if (e == "String") return VarType::String;
    if (e == "Enumeration") return VarType::Enumeration;
    return std::nullopt;
  }

  pugi::xml_node type_element(pugi::xml_node n, VarType& type) const {
    for (auto c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      if (auto t = type_of(c.name())) {
        type = *t;
        return c;
      }
    }
    fail(n, "no Real, Integer, Boolean, String or Enumeration element");
  }

  SimpleType simple_type(pugi::xml_node n) const {
    SimpleType t;
    t.name = required(n, "name");
    t.description = n.attribute("description").as_string();
    auto e = type_element(n, t.type);
    t.quantity = e.attribute("quantity").as_string();
    t.unit = e.attribute("unit").as_string();
    t.min = opt_real(e, "min");
    t.max = opt_real(e, "max");
    for (auto i : e.children("Item"))
      t.items.push_back({required(i, "name"),
                         static_cast<int>(to_int(i, "value", required(i, "value").c_str())),
                         i.attribute("description").as_string()});
    return t;
  }

  template <class E>
  E enum_attr(pugi::xml_node n, const char* name, E fallback,
              std::initializer_list<std::pair<const char*, E>> options) const {
    auto a = n.attribute(name);
    if (!a) return fallback;
    for (const auto& [text, value] : options)
      if (std::strcmp(a.value(), text) == 0) return value;
    fail(n, std::string("attribute ") + name + "=\"" + a.value() + "\" is not allowed");
  }

  ScalarVariable variable(pugi::xml_node n) const {
    ScalarVariable v;
    v.source_line = line_of(n);
    v.name = required(n, "name");
    v.value_reference = static_cast<ValueReference>(
        to_int(n, "valueReference", required(n, "valueReference").c_str()));
    v.description = n.attribute("description").as_string();
    v.causality = enum_attr(n, "causality", Causality::Local,
                            {{"parameter", Causality::Parameter},
                             {"calculatedParameter", Causality::CalculatedParameter},
                             {"input", Causality::Input},
                             {"output", Causality::Output},
                             {"local", Causality::Local},
                             {"independent", Causality::Independent}});
    v.variability = enum_attr(n, "variability", Variability::Continuous,
                              {{"constant", Variability::Constant},
                               {"fixed", Variability::Fixed},
                               {"tunable", Variability::Tunable},
                               {"discrete", Variability::Discrete},
                               {"continuous", Variability::Continuous}});
    v.initial = enum_attr(n, "initial", Initial::Unset,
                          {{"exact", Initial::Exact},
                           {"approx", Initial::Approx},
                           {"calculated", Initial::Calculated}});
    v.can_handle_multiple_set_per_time_instant =
        flag(n, "canHandleMultipleSetPerTimeInstant", true);
    auto t = type_element(n, v.type);
    v.declared_type = t.attribute("declaredType").as_string();
    v.quantity = t.attribute("quantity").as_string();
    v.unit = t.attribute("unit").as_string();
    v.display_unit = t.attribute("displayUnit").as_string();
    v.min = opt_real(t, "min");
    v.max = opt_real(t, "max");
    v.nominal = opt_real(t, "nominal");
    v.reinit = flag(t, "reinit");
    if (auto d = t.attribute("derivative"))
      v.derivative = static_cast<std::size_t>(to_int(t, "derivative", d.value()));
    if (v.type == VarType::Enumeration && v.declared_type.empty())
      fail(t, "variable '" + v.name + "': an Enumeration needs a declaredType");
    if (auto s = t.attribute("start")) {
      switch (v.type) {
        case VarType::Real:
          v.start = to_real(t, "start", s.value());
          break;
        case VarType::Integer:
        case VarType::Enumeration:
          v.start = static_cast<int>(to_int(t, "start", s.value()));
          break;
        case VarType::Boolean:
          v.start = to_bool(t, "start", s.value());
          break;
        case VarType::String:
          v.start = std::string(s.value());
          break;
      }
    }
    return v;
  }

  std::vector<Unknown> unknowns(pugi::xml_node section, std::size_t n_vars) const {
    std::vector<Unknown> out;
    for (auto u : section.children("Unknown")) {
      Unknown k;
      const auto index = to_int(u, "index", required(u, "index").c_str());
      if (index < 1 || static_cast<std::size_t>(index) > n_vars)
        fail(u, "index " + std::to_string(index) + " is not a ScalarVariable (1.." +
                    std::to_string(n_vars) + ")");
      k.index = static_cast<std::size_t>(index);
      if (auto d = u.attribute("dependencies")) {
        std::vector<std::size_t> deps;
        std::istringstream in(d.value());
        std::string tok;
        while (in >> tok) {
          const auto i = to_int(u, "dependencies", tok.c_str());
          if (i < 1 || static_cast<std::size_t>(i) > n_vars)
            fail(u, "dependency " + tok + " is not a ScalarVariable index");
          deps.push_back(static_cast<std::size_t>(i));
        }
        k.dependencies = deps;
      }
      if (auto d = u.attribute("dependenciesKind")) {
        std::istringstream in(d.value());
        std::string tok;
        while (in >> tok) k.dependencies_kind.push_back(tok);
      }
      out.push_back(std::move(k));
    }
    return out;
  }

  const std::string& text_;
  std::string origin_;
  std::vector<std::size_t> newlines_;  // offset of every '\n' in text_
};

}  // namespace

ModelDescription parse_model_description(const std::string& xml, const std::string& origin) {
  return Parser(xml, origin).parse();
}

ModelDescription read_model_description(const std::filesystem::path& file) {
  try {
    require_regular_file(file);
  } catch (const std::runtime_error& e) {
    throw DescriptionError(std::string(e.what()) + " (the model description)");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DescriptionError(file.string() + ": cannot open the model description");
  std::ostringstream buf;
  buf << in.rdbuf();
  auto md = parse_model_description(buf.str(), file.string());
  md.source_file = file;
  return md;
}

Initial effective_initial(const ScalarVariable& v) {
  if (v.initial != Initial::Unset) return v.initial;
  switch (v.causality) {
    case Causality::Parameter:
      return Initial::Exact;
    case Causality::CalculatedParameter:
      return Initial::Calculated;
    case Causality::Input:
    case Causality::Independent:
      return Initial::Unset;
    case Causality::Output:
    case Causality::Local:
      return v.variability == Variability::Constant ? Initial::Exact : Initial::Calculated;
  }
  return Initial::Unset;
}

}  // namespace ff::md
