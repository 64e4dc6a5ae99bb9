#include <flexflight/master/csv_recorder.hpp>

#include <charconv>
#include <stdexcept>

namespace ff::master {

namespace {
constexpr std::size_t kBlock = 1 << 16;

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
  buffer_.reserve(2 * kBlock);
  buffer_ += "time";
  for (const auto& n : names_) buffer_ += "," + csv_field(n);
  buffer_ += "\n";
  flush();
}

CsvRecorder::~CsvRecorder() {
  if (out_ == nullptr) return;
  flush();
  std::fclose(out_);
}

void CsvRecorder::append(double x) {
  char tmp[32];
  const auto r = std::to_chars(tmp, tmp + sizeof tmp, x);
  buffer_.append(tmp, r.ptr);
}

void CsvRecorder::record(double t, bool refresh) {
  if (refresh)
    for (std::size_t i = 0; i < system_.size(); ++i)
      system_.read_recorded_outputs(system_.component(i));
  append(t);
  for (const Column& col : columns_) {
    buffer_ += ',';
    Component& c = system_.component(col.component);
    switch (col.type) {
      case md::VarType::Real:
        append(c.out[col.slot]);
        break;
      case md::VarType::Integer:
      case md::VarType::Enumeration:
        buffer_ += std::to_string(c.instance().get_integer(col.vr));
        break;
      case md::VarType::Boolean:
        buffer_ += c.instance().get_boolean(col.vr) ? '1' : '0';
        break;
      case md::VarType::String:
        buffer_ += csv_field(c.instance().get_string(col.vr));
        break;
    }
  }
  buffer_ += '\n';
  ++rows_;
  if (buffer_.size() >= kBlock) flush();
}

void CsvRecorder::flush() {
  if (out_ == nullptr || buffer_.empty()) return;
  std::fwrite(buffer_.data(), 1, buffer_.size(), out_);
  std::fflush(out_);
  buffer_.clear();
}

}  // namespace ff::master
