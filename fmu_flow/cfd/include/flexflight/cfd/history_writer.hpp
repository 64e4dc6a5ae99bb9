#pragma once
// The convergence history of a run: <output>_history.csv (one row per iteration) and the
// progress lines of the log.
#include <fstream>
#include <iosfwd>
#include <string>

#include <flexflight/cfd/forces.hpp>
#include <flexflight/cfd/solver.hpp>

namespace ff::cfd {

class HistoryWriter {
 public:
  /// Opens the file and writes the header; throws std::runtime_error naming the file.
  explicit HistoryWriter(const std::string& path);
  /// One row: iteration, time step, physical time, wall seconds, residuals, CFL, forces.
  void write(const IterationRecord& record, double time, double seconds,
             const ForceCoefficients& forces);

 private:
  std::ofstream out_;
};

/// Every 100th iteration: the residual drop and CD, CL.
void log_progress(std::ostream& log, const IterationRecord& record,
                  const ForceCoefficients& forces);

}  // namespace ff::cfd
