#pragma once
// Case configuration: "key = value" lines, '#' starts a comment. Unknown keys are refused.
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace ff::cfd {

class Config {
 public:
  static Config from_file(const std::filesystem::path& path);
  /// base_dir: where relative file names resolve.
  static Config from_string(const std::string& text, const std::filesystem::path& base_dir = ".");

  void set(const std::string& key, const std::string& value) { values_[key] = value; }
  [[nodiscard]] bool has(const std::string& key) const { return values_.count(key) != 0; }
  [[nodiscard]] std::string text(const std::string& key, const std::string& fallback) const;
  [[nodiscard]] std::string text(const std::string& key) const;  ///< required
  [[nodiscard]] double number(const std::string& key, double fallback) const;
  [[nodiscard]] double number(const std::string& key) const;  ///< required
  [[nodiscard]] int integer(const std::string& key, int fallback) const;
  [[nodiscard]] bool flag(const std::string& key, bool fallback) const;
  [[nodiscard]] std::vector<double> numbers(const std::string& key) const;  ///< empty if absent
  /// Keys starting with prefix, without it.
  [[nodiscard]] std::map<std::string, std::string> with_prefix(const std::string& prefix) const;
  /// A file name resolved against the config file's folder.
  [[nodiscard]] std::filesystem::path path(const std::string& key) const;
  [[nodiscard]] const std::filesystem::path& base_dir() const { return base_dir_; }
  /// Throws for keys that no getter asked for (typos).
  void check_all_used() const;

 private:
  std::map<std::string, std::string> values_;
  std::filesystem::path base_dir_ = ".";
  mutable std::set<std::string> used_;
};

}  // namespace ff::cfd
