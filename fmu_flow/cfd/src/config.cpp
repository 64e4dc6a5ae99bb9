#include <flexflight/cfd/config.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ff::cfd {
namespace {
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}
}  // namespace

Config Config::from_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("config: cannot open " + path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return from_string(ss.str(),
                     path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path());
}

Config Config::from_string(const std::string& text, const std::filesystem::path& base_dir) {
  Config c;
  c.base_dir_ = base_dir;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    line = trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw std::runtime_error("config: line " + std::to_string(number) + ": expected key = value");
    c.values_[trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
  }
  return c;
}

std::string Config::text(const std::string& key, const std::string& fallback) const {
  used_.insert(key);
  auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second;
}

std::string Config::text(const std::string& key) const {
  used_.insert(key);
  auto it = values_.find(key);
  if (it == values_.end()) throw std::runtime_error("config: missing key '" + key + "'");
  return it->second;
}

double Config::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : (used_.insert(key), fallback);
}

double Config::number(const std::string& key) const {
  const std::string v = text(key);
  try {
    std::size_t used = 0;
    const double d = std::stod(v, &used);
    if (used != v.size()) throw std::invalid_argument(v);
    return d;
  } catch (const std::exception&) {
    throw std::runtime_error("config: '" + key + "' is not a number: " + v);
  }
}

int Config::integer(const std::string& key, int fallback) const {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  const double d = number(key);
  if (d != static_cast<double>(static_cast<int>(d)))
    throw std::runtime_error("config: '" + key + "' must be an integer");
  return static_cast<int>(d);
}

bool Config::flag(const std::string& key, bool fallback) const {
  const std::string v = text(key, fallback ? "true" : "false");
  if (v == "true" || v == "yes" || v == "1" || v == "on") return true;
  if (v == "false" || v == "no" || v == "0" || v == "off") return false;
  throw std::runtime_error("config: '" + key + "' must be true or false");
}

std::vector<double> Config::numbers(const std::string& key) const {
  std::vector<double> out;
  std::istringstream in(text(key, ""));
  std::string tok;
  while (in >> tok) {
    for (char& ch : tok)
      if (ch == ',') ch = ' ';
    std::istringstream inner(tok);
    double d = 0.0;
    while (inner >> d) out.push_back(d);
  }
  return out;
}

std::map<std::string, std::string> Config::with_prefix(const std::string& prefix) const {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : values_)
    if (k.compare(0, prefix.size(), prefix) == 0) {
      used_.insert(k);
      out[k.substr(prefix.size())] = v;
    }
  return out;
}

std::filesystem::path Config::path(const std::string& key) const {
  std::filesystem::path p = text(key);
  return p.is_absolute() ? p : base_dir_ / p;
}

void Config::check_all_used() const {
  for (const auto& [k, v] : values_)
    if (used_.count(k) == 0) throw std::runtime_error("config: unknown key '" + k + "'");
}

}  // namespace ff::cfd
