#pragma once
// Shared by the flexible-missile tests: ctest environment and the master's CSV output.
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "csv_columns.hpp"

namespace ff::aeroelastic_test {

/// The value of an environment variable set by ctest; throws naming it when absent.
inline std::string env(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr) throw std::runtime_error(std::string(name) + " is not set (run through ctest)");
  return v;
}

using Columns = ff::testing::Columns;

/// A CSV written by `flexflight run`: one header line, then numbers.
inline Columns read_csv(const std::string& file) { return ff::testing::read_csv_columns(file); }

}  // namespace ff::aeroelastic_test
