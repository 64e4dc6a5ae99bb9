#pragma once
// A numeric CSV as written by `flexflight run` (one header line, then numbers; empty and '#'
// lines skipped), read by column.
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ff::testing {

using Columns = std::map<std::string, std::vector<double>>;

/// Columns by header name; throws naming the file when it cannot be read.
inline Columns read_csv_columns(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  std::string line, cell;
  auto next = [&] {  // the next line that is neither empty nor a '#' comment
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#') return true;
    return false;
  };
  next();
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) names.push_back(cell);
  Columns cols;
  while (next()) {
    std::stringstream ss(line);
    for (const auto& n : names) {
      std::getline(ss, cell, ',');
      cols[n].push_back(std::stod(cell));
    }
  }
  return cols;
}

}  // namespace ff::testing
