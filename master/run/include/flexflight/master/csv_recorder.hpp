// Results as CSV: a header "time,instance.variable,...", one row per
// recorded communication point. Rows are buffered and written out in
// blocks, at least every flush interval and on flush() (the runner calls it
// on every stop, so a failure keeps all rows so far).
#pragma once

#include <flexflight/master/recorder.hpp>
#include <flexflight/master/system.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace ff::master {

// Glob match with * and ? (the whole name).
bool glob_match(const std::string& pattern, const std::string& name);

class CsvRecorder : public Recorder {
 public:
  // Selects the variables whose "instance.variable" matches any pattern
  // (default: every output of every component) and registers the Real ones
  // as output slots of their components. std::invalid_argument when a
  // pattern matches nothing; std::runtime_error when the file cannot be written.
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
  void append(double x);
  std::filesystem::path file_;
  CoupledSystem& system_;
  std::FILE* out_ = nullptr;
  std::vector<Column> columns_;
  std::vector<std::string> names_;
  std::string buffer_;
  long rows_ = 0;
};

}  // namespace ff::master
