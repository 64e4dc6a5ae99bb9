#include "xml_source.hpp"

#include <flexflight/modeldesc/file_limits.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace ff::ssp::detail {

XmlSource::XmlSource(const std::filesystem::path& file) : file_(file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw SspError(file.string() + ": cannot read the file (does it exist?)");
  try {
    md::require_regular_file(file);
  } catch (const std::runtime_error& e) {
    throw SspError(e.what());
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SspError(file.string() + ": cannot read the file (does it exist?)");
  std::ostringstream buf;
  buf << in.rdbuf();
  text_ = buf.str();
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  const pugi::xml_parse_result r = doc_.load_buffer(text_.data(), text_.size());
  if (!r) {
    const auto at = static_cast<std::size_t>(std::max<std::ptrdiff_t>(r.offset, 0));
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), at);
    throw SspError(file.string() + ":" + std::to_string(it - line_starts_.begin()) +
                   ": malformed XML: " + r.description());
  }
}

int XmlSource::line(const pugi::xml_node& node) const {
  const std::ptrdiff_t offset = node.offset_debug();
  if (offset < 0) return 0;
  const auto it =
      std::upper_bound(line_starts_.begin(), line_starts_.end(), static_cast<std::size_t>(offset));
  return static_cast<int>(it - line_starts_.begin());
}

void XmlSource::fail(const pugi::xml_node& node, const std::string& message) const {
  throw SspError(where(node).str() + ": " + message);
}

std::string XmlSource::required(const pugi::xml_node& node, const char* attribute) const {
  const pugi::xml_attribute a = node.attribute(attribute);
  if (!a) fail(node, "element " + local_name(node) + " lacks the required attribute " + attribute);
  return a.value();
}

std::optional<double> XmlSource::real(const pugi::xml_node& node, const char* attribute) const {
  const pugi::xml_attribute a = node.attribute(attribute);
  if (!a) return std::nullopt;
  const std::string s = a.value();
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty())
    fail(node, "element " + local_name(node) + ": " + attribute + "=\"" + s + "\" is not a number");
  if (!std::isfinite(v))  // NaN and Inf parse, but no factor, offset or value may be one
    fail(node, "element " + local_name(node) + ": " + attribute + "=\"" + s +
                   "\" is not a finite number");
  return v;
}

std::optional<int> XmlSource::integer(const pugi::xml_node& node, const char* attribute) const {
  const pugi::xml_attribute a = node.attribute(attribute);
  if (!a) return std::nullopt;
  const std::string s = a.value();
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty())
    fail(node,
         "element " + local_name(node) + ": " + attribute + "=\"" + s + "\" is not an integer");
  return v;
}

std::optional<bool> XmlSource::boolean(const pugi::xml_node& node, const char* attribute) const {
  const pugi::xml_attribute a = node.attribute(attribute);
  if (!a) return std::nullopt;
  const std::string s = a.value();
  if (s == "true" || s == "1") return true;
  if (s == "false" || s == "0") return false;
  fail(node, "element " + local_name(node) + ": " + attribute + "=\"" + s + "\" is not a boolean");
}

std::string local_name(const pugi::xml_node& node) {
  const std::string n = node.name();
  const auto colon = n.find(':');
  return colon == std::string::npos ? n : n.substr(colon + 1);
}

std::vector<pugi::xml_node> children(const pugi::xml_node& node, const std::string& name) {
  std::vector<pugi::xml_node> out;
  for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling())
    if (c.type() == pugi::node_element && local_name(c) == name) out.push_back(c);
  return out;
}

pugi::xml_node child(const pugi::xml_node& node, const std::string& name) {
  for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling())
    if (c.type() == pugi::node_element && local_name(c) == name) return c;
  return {};
}

SignalType signal_type(const std::string& local) {
  if (local == "Real") return SignalType::Real;
  if (local == "Integer") return SignalType::Integer;
  if (local == "Boolean") return SignalType::Boolean;
  if (local == "String") return SignalType::String;
  if (local == "Enumeration") return SignalType::Enumeration;
  if (local == "Binary") return SignalType::Binary;
  return SignalType::Unspecified;
}

std::vector<md::Unit> read_units(const XmlSource& xml, const pugi::xml_node& node) {
  std::vector<md::Unit> units;
  for (const auto& u : children(child(node, "Units"), "Unit")) {
    md::Unit unit;
    unit.name = xml.required(u, "name");
    const pugi::xml_node b = child(u, "BaseUnit");
    if (!b) xml.fail(u, "Unit '" + unit.name + "' has no BaseUnit");
    md::BaseUnit base;
    base.kg = xml.integer(b, "kg").value_or(0);
    base.m = xml.integer(b, "m").value_or(0);
    base.s = xml.integer(b, "s").value_or(0);
    base.A = xml.integer(b, "A").value_or(0);
    base.K = xml.integer(b, "K").value_or(0);
    base.mol = xml.integer(b, "mol").value_or(0);
    base.cd = xml.integer(b, "cd").value_or(0);
    base.rad = xml.integer(b, "rad").value_or(0);
    base.factor = xml.real(b, "factor").value_or(1.0);
    base.offset = xml.real(b, "offset").value_or(0.0);
    unit.base_unit = base;
    units.push_back(std::move(unit));
  }
  return units;
}

ParameterSet read_parameter_set(const XmlSource& xml, const pugi::xml_node& set) {
  if (local_name(set) != "ParameterSet")
    xml.fail(set, "expected a ParameterSet element, found " + local_name(set));
  ParameterSet out;
  out.name = xml.required(set, "name");
  out.where = xml.where(set);
  (void)xml.required(set, "version");
  const pugi::xml_node params = child(set, "Parameters");
  if (!params) xml.fail(set, "ParameterSet '" + out.name + "' has no Parameters element");
  for (const auto& p : children(params, "Parameter")) {
    Parameter par;
    par.name = xml.required(p, "name");
    par.where = xml.where(p);
    pugi::xml_node v;
    for (pugi::xml_node c = p.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element && signal_type(local_name(c)) != SignalType::Unspecified)
        v = c;
    if (!v) xml.fail(p, "Parameter '" + par.name + "' has no value element (Real, Integer, ...)");
    par.type = signal_type(local_name(v));
    switch (par.type) {
      case SignalType::Real:
        xml.required(v, "value");
        par.value = *xml.real(v, "value");
        par.unit = v.attribute("unit").value();
        break;
      case SignalType::Integer:
        xml.required(v, "value");
        par.value = *xml.integer(v, "value");
        break;
      case SignalType::Boolean:
        xml.required(v, "value");
        par.value = *xml.boolean(v, "value");
        break;
      case SignalType::String:
      case SignalType::Enumeration:
        par.value = xml.required(v, "value");
        break;
      default:
        xml.fail(v, "Parameter '" + par.name + "': " + local_name(v) + " values are not supported");
    }
    out.parameters.push_back(std::move(par));
  }
  out.units = read_units(xml, set);
  return out;
}

}  // namespace ff::ssp::detail
