// What a run records at its communication points: CSV (CsvRecorder) or, for
// the Python module, arrays in memory. run_simulation calls record(t) at the
// recorded points and flush() on every stop.
#pragma once

namespace ff::master {

class Recorder {
 public:
  virtual ~Recorder() = default;
  // Appends the row for time t from the components' current values.
  virtual void record(double t) = 0;
  virtual void flush() {}
};

}  // namespace ff::master
