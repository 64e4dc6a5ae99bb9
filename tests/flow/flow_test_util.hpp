// Helpers of the flow tests: temporary case files and flight conditions.
#pragma once

#include <flexflight/aero/flight_condition.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ff::flow::test {

// A file in the test's temporary folder holding `text`.
inline std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("ff_flow_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                    "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

// Sea-level air at speed V with angles alpha (pitch plane) and beta.
inline aero::FlightCondition condition(double V, double alpha, double beta = 0.0,
                                       const Eigen::Vector3d& omega = Eigen::Vector3d::Zero()) {
  const Eigen::Vector3d v(V * std::cos(alpha) * std::cos(beta), V * std::sin(beta),
                          V * std::sin(alpha) * std::cos(beta));
  return aero::FlightCondition::make(v, omega, 1.225, 340.294);
}

}  // namespace ff::flow::test
