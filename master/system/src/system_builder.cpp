#include "parameters.hpp"
#include "units.hpp"

#include <flexflight/master/system.hpp>

#include <map>

namespace ff::master {

using ssp::SspError;

namespace {

md::VarType var_type(ssp::SignalType t) {
  switch (t) {
    case ssp::SignalType::Integer:
      return md::VarType::Integer;
    case ssp::SignalType::Boolean:
      return md::VarType::Boolean;
    case ssp::SignalType::String:
      return md::VarType::String;
    case ssp::SignalType::Enumeration:
      return md::VarType::Enumeration;
    default:
      return md::VarType::Real;
  }
}

bool kind_matches(ssp::ConnectorKind k, md::Causality c) {
  using K = ssp::ConnectorKind;
  using C = md::Causality;
  switch (k) {
    case K::Input:
      return c == C::Input;
    case K::Output:
      return c == C::Output;
    case K::Parameter:
      return c == C::Parameter;
    case K::CalculatedParameter:
      return c == C::CalculatedParameter;
    case K::InOut:
      return c == C::Input || c == C::Output;
  }
  return false;
}

std::string fmu_label(const Component& c) {
  return "FMU '" + c.fmu().description().model_name + "' (" + c.fmu().source().filename().string() +
         ")";
}

// Checks the declared connectors of a component against its FMU.
void check_connectors(const ssp::Component& sc, const Component& c) {
  for (const auto& con : sc.connectors) {
    const md::ScalarVariable* v = c.fmu().description().find(con.name);
    const std::string who = "Connector '" + sc.name + "." + con.name + "'";
    if (v == nullptr)
      throw SspError(con.where.str() + ": " + who + " names no variable of " + fmu_label(c));
    if (!kind_matches(con.kind, v->causality))
      throw SspError(con.where.str() + ": " + who + " is declared kind=\"" + to_string(con.kind) +
                     "\" but the FMU variable is a " + md::to_string(v->causality));
    if (con.type != ssp::SignalType::Unspecified && var_type(con.type) != v->type)
      throw SspError(con.where.str() + ": " + who + " is declared " + to_string(con.type) +
                     " but the FMU variable is " + md::to_string(v->type));
  }
}

struct End {
  std::size_t index;
  Component* component;
  const md::ScalarVariable* var;
  std::string unit;
};

End resolve_end(const ssp::SystemStructure& s, CoupledSystem& sys, const ssp::Connection& con,
                bool start) {
  const std::string& element = start ? con.start_element : con.end_element;
  const std::string& connector = start ? con.start_connector : con.end_connector;
  const char* which = start ? "start" : "end";
  const std::string head = con.where.str() + ": Connection " + con.str() + ": ";
  const ssp::Component* sc = s.component(element);
  if (sc == nullptr)
    throw SspError(head + which + "Element '" + element + "' is not a component of system '" +
                   s.name + "'");
  End e{sys.index(element), nullptr, nullptr, {}};
  e.component = &sys.component(e.index);
  const ssp::Connector* declared = sc->connector(connector);
  e.var = e.component->fmu().description().find(connector);
  if (e.var == nullptr)
    throw SspError(
        head + "the " + which + " connector '" + element + "." + connector + "' does not exist (" +
        (declared ? "declared in the .ssd but not a variable of " + fmu_label(*e.component)
                  : "neither a Connector of the component nor a variable of " +
                        fmu_label(*e.component)) +
        ")");
  e.unit = declared && !declared->unit.empty() ? declared->unit : e.var->unit;
  return e;
}

double parse_setting_value(const std::string& text, const std::string& what) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::logic_error&) {
  }
  throw std::invalid_argument(what + ": '" + text + "' is not a number");
}

}  // namespace

void apply_parameters(const ssp::SystemStructure& s, CoupledSystem& sys,
                      const std::vector<std::string>& settings, std::vector<std::string>* notes) {
  detail::apply_bindings(s, sys, notes);
  for (const auto& setting : settings) {
    const auto eq = setting.find('=');
    const auto dot = setting.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq)
      throw std::invalid_argument("--set expects INSTANCE.VARIABLE=VALUE, got '" + setting + "'");
    const std::string comp = setting.substr(0, dot);
    const std::string var = setting.substr(dot + 1, eq - dot - 1);
    const std::string text = setting.substr(eq + 1);
    std::size_t i = 0;
    try {
      i = sys.index(comp);
    } catch (const std::out_of_range& e) {
      throw std::invalid_argument("--set " + setting + ": " + e.what());
    }
    Component& c = sys.component(i);
    const md::ScalarVariable* v = c.fmu().description().find(var);
    if (v == nullptr)
      throw std::invalid_argument("--set " + setting + ": " + fmu_label(c) + " of '" + comp +
                                  "' has no variable '" + var + "'");
    ssp::ParameterValue value;
    switch (v->type) {
      case md::VarType::Real:
        value = parse_setting_value(text, "--set " + setting);
        break;
      case md::VarType::Integer:
        value = static_cast<int>(parse_setting_value(text, "--set " + setting));
        break;
      case md::VarType::Boolean:
        if (text != "true" && text != "false" && text != "1" && text != "0")
          throw std::invalid_argument("--set " + setting + ": '" + text + "' is not a Boolean");
        value = text == "true" || text == "1";
        break;
      case md::VarType::String:
      case md::VarType::Enumeration:
        value = text;
        break;
    }
    try {
      detail::set_start_value(c, *v, value, "");
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument("--set " + setting + ": " + e.what());
    }
  }
}

CoupledSystem build_system(const ssp::SystemStructure& s, const BuildOptions& options) {
  CoupledSystem sys;
  sys.name = s.name;
  std::map<std::filesystem::path, std::pair<std::shared_ptr<const ImportedFmu>, std::string>> fmus;
  for (const auto& sc : s.components) {
    const std::string head = sc.where.str() + ": Component '" + sc.name + "': ";
    auto& slot = fmus[sc.source];
    if (!slot.first) {
      std::shared_ptr<const ImportedFmu>* cached =
          options.imported != nullptr ? &(*options.imported)[sc.source] : nullptr;
      try {
        slot = {
            cached != nullptr && *cached ? *cached : std::make_shared<const ImportedFmu>(sc.source),
            sc.name};
      } catch (const ImportError& e) {
        if (cached != nullptr) options.imported->erase(sc.source);
        throw ImportError(head + e.what());
      }
      if (cached != nullptr) *cached = slot.first;
    } else if (slot.first->capabilities().can_be_instantiated_only_once_per_process) {
      throw ImportError(head + "FMU " + sc.source.string() +
                        " declares canBeInstantiatedOnlyOncePerProcess and component '" +
                        slot.second + "' already instantiates it");
    }
    try {
      sys.components.push_back(std::make_unique<Component>(sc.name, slot.first, options.sink,
                                                           options.fmu_debug_logging));
      if (options.fmu_info_logging && !options.fmu_debug_logging) {
        std::vector<std::string> categories;
        for (const auto& c : slot.first->description().log_categories)
          if (c.name != "logCalls") categories.push_back(c.name);
        sys.components.back()->instance().enable_log_categories(categories);
      }
    } catch (const std::runtime_error& e) {
      throw ImportError(head + e.what());
    }
    check_connectors(sc, *sys.components.back());
  }

  std::map<std::pair<std::size_t, fmi2ValueReference>, const ssp::Connection*> inputs_taken;
  for (const auto& con : s.connections) {
    const std::string head = con.where.str() + ": Connection " + con.str() + ": ";
    const End a = resolve_end(s, sys, con, true);
    const End b = resolve_end(s, sys, con, false);
    if (a.var->causality != md::Causality::Output)
      throw SspError(head + "the start connector " + con.start_element + "." + con.start_connector +
                     " is a" + (a.var->causality == md::Causality::Input ? "n " : " ") +
                     md::to_string(a.var->causality) +
                     "; a connection goes from an output to an input");
    if (b.var->causality != md::Causality::Input)
      throw SspError(head + "the end connector " + con.end_element + "." + con.end_connector +
                     " is a" + (b.var->causality == md::Causality::Output ? "n " : " ") +
                     md::to_string(b.var->causality) +
                     "; a connection goes from an output to an input");
    if (a.var->type != b.var->type)
      throw SspError(head + "type mismatch: " + con.start_element + "." + con.start_connector +
                     " is " + md::to_string(a.var->type) + ", " + con.end_element + "." +
                     con.end_connector + " is " + md::to_string(b.var->type));
    const auto key = std::make_pair(b.index, b.var->value_reference);
    if (const auto it = inputs_taken.find(key); it != inputs_taken.end())
      throw SspError(head + "the input " + con.end_element + "." + con.end_connector +
                     " is already the end of the connection at line " +
                     std::to_string(it->second->where.line));
    inputs_taken[key] = &con;
    using TK = ssp::Transformation::Kind;
    const TK tk = con.transformation.kind;
    if (a.var->type == md::VarType::Real) {
      if (tk != TK::None && tk != TK::Linear)
        throw SspError(head + "a mapping transformation on a Real connection");
      detail::UnitConversion u;
      if (!con.suppress_unit_conversion) {
        try {
          u = detail::convert_units(
              a.unit, detail::find_unit(s.units, a.component->fmu().description(), a.unit), b.unit,
              detail::find_unit(s.units, b.component->fmu().description(), b.unit));
        } catch (const std::invalid_argument& e) {
          throw SspError(head + e.what() +
                         " (give suppressUnitConversion=\"true\" to connect anyway)");
        }
      }
      RealLink link;
      link.src = a.index;
      link.dst = b.index;
      link.src_slot = a.component->add_output(*a.var, true);
      link.dst_slot = b.component->add_input(*b.var);
      link.factor = con.transformation.factor * u.factor;
      link.offset = con.transformation.factor * u.offset + con.transformation.offset;
      link.name = con.str();
      b.component->real_links.push_back(sys.real_links.size());
      sys.real_links.push_back(link);
    } else {
      if (tk == TK::Linear)
        throw SspError(head + "a LinearTransformation on a non-Real connection");
      DiscreteLink link{a.index,
                        b.index,
                        a.var->type,
                        a.var->value_reference,
                        b.var->value_reference,
                        con.transformation,
                        con.str(),
                        {}};
      b.component->discrete_links.push_back(sys.discrete_links.size());
      sys.discrete_links.push_back(link);
    }
  }

  apply_parameters(s, sys, options.settings, options.notes);
  return sys;
}

ssp::SystemStructure single_fmu_structure(const std::filesystem::path& fmu) {
  ssp::SystemStructure s;
  const ImportedFmu probe(fmu);
  s.name = probe.description().model_name;
  s.file = fmu;
  ssp::Component c;
  c.name = s.name;
  c.source = std::filesystem::absolute(fmu);
  c.where = {fmu, 0};
  s.components.push_back(std::move(c));
  const auto& de = probe.description().default_experiment;
  s.experiment.start_time = de.start_time;
  s.experiment.stop_time = de.stop_time;
  s.experiment.step_size = de.step_size;
  return s;
}

}  // namespace ff::master
