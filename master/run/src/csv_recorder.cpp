#include <flexflight/master/csv_recorder.hpp>

#include <charconv>
#include <stdexcept>
#include <utility>

namespace ff::master {

namespace {
// A block goes to the writer at this many values (64 KiB of doubles).
constexpr std::size_t kBlockValues = 8192;

// CSV field: quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}
}  // namespace

bool glob_match(const std::string& p, const std::string& s) {
  std::size_t pi = 0, si = 0, star = std::string::npos, mark = 0;
  while (si < s.size()) {
    if (pi < p.size() && (p[pi] == '?' || p[pi] == s[si])) {
      ++pi;
      ++si;
    } else if (pi < p.size() && p[pi] == '*') {
      star = pi++;
      mark = si;
    } else if (star != std::string::npos) {
      pi = star + 1;
      si = ++mark;
    } else {
      return false;
    }
  }
  while (pi < p.size() && p[pi] == '*') ++pi;
  return pi == p.size();
}

CsvRecorder::CsvRecorder(const std::filesystem::path& file, CoupledSystem& system,
                         const std::vector<std::string>& patterns)
    : file_(file), system_(system) {
  std::vector<char> used(patterns.size(), 0);
  for (std::size_t ci = 0; ci < system.size(); ++ci) {
    Component& c = system.component(ci);
    for (const auto& v : c.fmu().description().variables) {
      const std::string full = c.name() + "." + v.name;
      bool take = false;
      if (patterns.empty()) {
        take = v.causality == md::Causality::Output;
      } else {
        for (std::size_t k = 0; k < patterns.size(); ++k)
          if (glob_match(patterns[k], full)) {
            take = true;
            used[k] = 1;
          }
      }
      if (!take) continue;
      Column col{ci, v.type, 0, v.value_reference};
      if (v.type == md::VarType::Real) col.slot = c.add_output(v, false);
      columns_.push_back(col);
      names_.push_back(full);
    }
  }
  for (std::size_t k = 0; k < patterns.size(); ++k)
    if (!used[k])
      throw std::invalid_argument("--record '" + patterns[k] +
                                  "' matches no variable (names are instance.variable)");
  if (!file.parent_path().empty()) std::filesystem::create_directories(file.parent_path());
  out_ = std::fopen(file.c_str(), "w");
  if (out_ == nullptr) throw std::runtime_error("cannot write the result file " + file.string());
  std::string header = "time";
  for (const auto& n : names_) header += "," + csv_field(n);
  header += "\n";
  if (std::fwrite(header.data(), 1, header.size(), out_) != header.size() ||
      std::fflush(out_) != 0) {
    std::fclose(out_);
    throw std::runtime_error("cannot write the result file " + file.string());
  }
  writer_ = std::thread([this] { write_loop(); });
}

CsvRecorder::~CsvRecorder() {
  try {
    flush();
  } catch (const std::exception&) {  // a failed write: reported by the flush() of the run
  }
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  work_.notify_all();
  writer_.join();
  std::fclose(out_);
}

void CsvRecorder::record(double t, bool refresh) {
  if (refresh)
    for (std::size_t i = 0; i < system_.size(); ++i)
      system_.read_recorded_outputs(system_.component(i));
  block_.reals.push_back(t);
  for (const Column& col : columns_) {
    Component& c = system_.component(col.component);
    switch (col.type) {
      case md::VarType::Real:
        block_.reals.push_back(c.out[col.slot]);
        break;
      case md::VarType::Integer:
      case md::VarType::Enumeration:
        block_.texts.push_back(std::to_string(c.instance().get_integer(col.vr)));
        break;
      case md::VarType::Boolean:
        block_.texts.emplace_back(c.instance().get_boolean(col.vr) ? "1" : "0");
        break;
      case md::VarType::String:
        block_.texts.push_back(csv_field(c.instance().get_string(col.vr)));
        break;
    }
  }
  ++block_.rows;
  ++rows_;
  if (block_.reals.size() + block_.texts.size() >= kBlockValues) hand_over();
}

void CsvRecorder::hand_over() {
  if (block_.rows == 0) return;
  {
    const std::lock_guard lock(mutex_);
    queue_.push_back(std::move(block_));
    if (!spare_.empty()) {
      block_ = std::move(spare_.back());
      spare_.pop_back();
    } else {
      block_ = Block{};
    }
  }
  block_.reals.clear();
  block_.texts.clear();
  block_.rows = 0;
  work_.notify_one();
}

void CsvRecorder::format(const Block& b, std::string& text) const {
  text.clear();
  std::size_t r = 0, s = 0;
  char tmp[32];
  const auto append = [&](double x) {
    const auto end = std::to_chars(tmp, tmp + sizeof tmp, x).ptr;
    text.append(tmp, end);
  };
  for (std::size_t row = 0; row < b.rows; ++row) {
    append(b.reals[r++]);
    for (const Column& col : columns_) {
      text += ',';
      if (col.type == md::VarType::Real)
        append(b.reals[r++]);
      else
        text += b.texts[s++];
    }
    text += '\n';
  }
}

void CsvRecorder::write_loop() {
  std::string text;
  std::unique_lock lock(mutex_);
  for (;;) {
    work_.wait(lock, [&] { return stop_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stop_, and everything written
    Block b = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr error;
    try {
      format(b, text);
      if (std::fwrite(text.data(), 1, text.size(), out_) != text.size())
        throw std::runtime_error("cannot write the result file " + file_.string());
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !write_error_) write_error_ = error;
    spare_.push_back(std::move(b));
    busy_ = false;
    done_.notify_all();
  }
}

void CsvRecorder::flush() {
  hand_over();
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return queue_.empty() && !busy_; });
  std::fflush(out_);
  if (write_error_) std::rethrow_exception(std::exchange(write_error_, nullptr));
}

}  // namespace ff::master
