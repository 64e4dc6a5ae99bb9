#include "array_recorder.hpp"

#include <flexflight/master/csv_recorder.hpp>

#include <stdexcept>

namespace ff::master {

ArrayRecorder::ArrayRecorder(CoupledSystem& system, const std::vector<std::string>& patterns)
    : system_(system) {
  std::vector<char> used(patterns.size(), 0);
  for (std::size_t ci = 0; ci < system.size(); ++ci) {
    Component& c = system.component(ci);
    for (const auto& v : c.fmu().description().variables) {
      const std::string full = c.name() + "." + v.name;
      bool take = patterns.empty() && v.causality == md::Causality::Output;
      for (std::size_t k = 0; k < patterns.size(); ++k)
        if (glob_match(patterns[k], full)) {
          take = true;
          used[k] = 1;
        }
      if (!take) continue;
      RecordedColumn col;
      col.name = full;
      col.type = v.type;
      col.component = ci;
      col.vr = v.value_reference;
      if (v.type == md::VarType::Real) col.slot = c.add_output(v, false);
      columns_.push_back(std::move(col));
    }
  }
  for (std::size_t k = 0; k < patterns.size(); ++k)
    if (!used[k])
      throw std::invalid_argument("record pattern '" + patterns[k] +
                                  "' matches no variable (names are instance.variable)");
}

void ArrayRecorder::record(double t, bool refresh) {
  if (refresh)
    for (std::size_t i = 0; i < system_.size(); ++i)
      system_.read_recorded_outputs(system_.component(i));
  time_.push_back(t);
  for (RecordedColumn& col : columns_) {
    Component& c = system_.component(col.component);
    switch (col.type) {
      case md::VarType::Real:
        col.reals.push_back(c.out[col.slot]);
        break;
      case md::VarType::Integer:
      case md::VarType::Enumeration:
        col.integers.push_back(c.instance().get_integer(col.vr));
        break;
      case md::VarType::Boolean:
        col.integers.push_back(c.instance().get_boolean(col.vr) ? 1 : 0);
        break;
      case md::VarType::String:
        col.strings.push_back(c.instance().get_string(col.vr));
        break;
    }
  }
}

}  // namespace ff::master
