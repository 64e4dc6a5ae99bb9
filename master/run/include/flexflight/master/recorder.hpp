// What a run records at its communication points: CSV (CsvRecorder) or, for
// the Python module, arrays in memory. run_simulation calls record(t) at the
// recorded points and flush() on every stop.
#pragma once

namespace ff::master {

class Recorder {
 public:
  virtual ~Recorder() = default;
  // Appends the row for time t from the components' current values; with
  // `refresh` the recorded-only (unconnected) Real outputs are read first
  // (the couplings read only the connected ones after a step).
  virtual void record(double t, bool refresh) = 0;
  void record(double t) { record(t, true); }
  virtual void flush() {}
};

}  // namespace ff::master
