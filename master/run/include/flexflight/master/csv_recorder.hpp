// Results as CSV: a header "time,instance.variable,...", one row per
// recorded communication point. A row's values are copied at record() and
// handed in blocks to a writer thread that formats and writes them, so the
// formatting (shortest round-trip decimal) runs beside the simulation;
// flush() (the runner calls it on every stop, so a failure keeps all rows so
// far) returns when every row recorded so far is in the file.
#pragma once

#include <flexflight/master/recorder.hpp>
#include <flexflight/master/system.hpp>

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace ff::master {

// Glob match with * and ? (the whole name).
bool glob_match(const std::string& pattern, const std::string& name);

class CsvRecorder : public Recorder {
 public:
  // Selects the variables whose "instance.variable" matches any pattern
  // (default: every output of every component) and registers the Real ones
  // as output slots of their components. std::invalid_argument when a
  // pattern matches nothing; std::runtime_error when the file cannot be written
  // (at construction, or from flush() when a write failed).
  CsvRecorder(const std::filesystem::path& file, CoupledSystem& system,
              const std::vector<std::string>& patterns = {});
  ~CsvRecorder() override;
  CsvRecorder(const CsvRecorder&) = delete;
  CsvRecorder& operator=(const CsvRecorder&) = delete;

  using Recorder::record;
  void record(double t, bool refresh) override;
  void flush() override;
  const std::vector<std::string>& columns() const { return names_; }
  long rows() const { return rows_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  struct Column {
    std::size_t component;
    md::VarType type;
    std::size_t slot;  // Real: output slot
    fmi2ValueReference vr;
  };
  // Rows as recorded: the Real values (time first) in column order, the other
  // columns already as text.
  struct Block {
    std::vector<double> reals;
    std::vector<std::string> texts;
    std::size_t rows = 0;
  };
  void hand_over();
  void write_loop();
  void format(const Block& b, std::string& text) const;
  std::filesystem::path file_;
  CoupledSystem& system_;
  std::FILE* out_ = nullptr;
  std::vector<Column> columns_;
  std::vector<std::string> names_;
  Block block_;  // the rows not yet handed to the writer
  long rows_ = 0;
  std::mutex mutex_;
  std::condition_variable work_, done_;
  std::deque<Block> queue_;
  std::vector<Block> spare_;  // written blocks, their storage reused
  bool busy_ = false, stop_ = false;
  std::exception_ptr write_error_;
  std::thread writer_;  // last: started when the rest is ready
};

}  // namespace ff::master
