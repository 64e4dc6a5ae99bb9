// Results in memory, one column of values per recorded variable: what the
// Python module hands back as numpy arrays. Selects variables like
// CsvRecorder (globs over "instance.variable", default every output) and
// keeps each value exactly as read (no text round trip).
#pragma once

#include <flexflight/master/recorder.hpp>
#include <flexflight/master/system.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace ff::master {

struct RecordedColumn {
  std::string name;  // instance.variable
  md::VarType type = md::VarType::Real;
  std::size_t component = 0;
  std::size_t slot = 0;  // Real: the component's output slot
  fmi2ValueReference vr = 0;
  std::vector<double> reals;           // Real
  std::vector<std::int64_t> integers;  // Integer, Enumeration, Boolean (0/1)
  std::vector<std::string> strings;    // String
};

class ArrayRecorder final : public Recorder {
 public:
  // std::invalid_argument naming the pattern when one matches no variable.
  ArrayRecorder(CoupledSystem& system, const std::vector<std::string>& patterns = {});
  using Recorder::record;
  void record(double t, bool refresh) override;
  const std::vector<double>& time() const { return time_; }
  std::vector<RecordedColumn>& columns() { return columns_; }

 private:
  CoupledSystem& system_;
  std::vector<double> time_;
  std::vector<RecordedColumn> columns_;
};

}  // namespace ff::master
