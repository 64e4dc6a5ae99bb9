#include <flexflight/aero/coefficient_table.hpp>
#include <flexflight/aero/csv_table.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <string>

namespace ff::aero {

namespace {

// Member pointers of the columns, in file order.
struct Column {
  const char* name;
  double AeroCoefficients::*member;
};
constexpr Column columns[] = {{"mach", &AeroCoefficients::mach}, {"CX0", &AeroCoefficients::CX0},
                              {"CX2", &AeroCoefficients::CX2},   {"CNa", &AeroCoefficients::CNa},
                              {"Cma", &AeroCoefficients::Cma},   {"CN2", &AeroCoefficients::CN2},
                              {"Cm2", &AeroCoefficients::Cm2},   {"Cmq", &AeroCoefficients::Cmq},
                              {"Clp", &AeroCoefficients::Clp},   {"Cld", &AeroCoefficients::Cld},
                              {"CNpa", &AeroCoefficients::CNpa}, {"Cmpa", &AeroCoefficients::Cmpa},
                              {"xcp", &AeroCoefficients::xcp},   {"CDc", &AeroCoefficients::CDc}};

AeroCoefficients blend(const AeroCoefficients& a, const AeroCoefficients& b, double f) {
  AeroCoefficients c;
  for (const auto& col : columns)
    c.*col.member = a.*col.member + f * (b.*col.member - a.*col.member);
  return c;
}

}  // namespace

CoefficientTable::CoefficientTable(std::vector<AeroCoefficients> rows) : rows_(std::move(rows)) {
  if (rows_.empty()) throw std::invalid_argument("coefficient table: no rows");
  for (std::size_t i = 1; i < rows_.size(); ++i)
    if (!(rows_[i].mach > rows_[i - 1].mach))
      throw std::invalid_argument("coefficient table: Mach numbers must increase (row " +
                                  std::to_string(i + 1) + ")");
}

namespace {
CoefficientTable read_rows(const std::filesystem::path& file,
                           const std::vector<std::string>& required,
                           const std::vector<std::string>& allowed) {
  const CsvTable t = CsvTable::read(file, required, allowed);
  std::vector<AeroCoefficients> rows(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (const auto& col : columns) rows[r].*col.member = t.value(r, col.name);
    if (rows[r].mach < 0) throw t.error(r, "mach must be >= 0");
    if (r > 0 && !(rows[r].mach > rows[r - 1].mach))
      throw t.error(r, "mach must increase from row to row");
  }
  return CoefficientTable(std::move(rows));
}
}  // namespace

CoefficientTable CoefficientTable::read_csv(const std::filesystem::path& file) {
  std::vector<std::string> allowed;
  for (const auto& col : columns) allowed.emplace_back(col.name);
  return read_rows(file, {"mach", "CX0", "CNa", "Cma"}, allowed);
}

CoefficientTable CoefficientTable::read_drag_csv(const std::filesystem::path& file) {
  return read_rows(file, {"mach", "CX0"}, {"mach", "CX0", "CX2", "CDc"});
}

void CoefficientTable::write_csv(const std::filesystem::path& file,
                                 const std::vector<std::string>& comment) const {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the coefficient table");
  for (const auto& c : comment) out << "# " << c << '\n';
  for (std::size_t i = 0; i < std::size(columns); ++i) out << (i ? "," : "") << columns[i].name;
  out << '\n' << std::setprecision(10);
  for (const auto& r : rows_) {
    for (std::size_t i = 0; i < std::size(columns); ++i)
      out << (i ? "," : "") << r.*columns[i].member;
    out << '\n';
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

AeroCoefficients CoefficientTable::at(double mach) const {
  if (mach <= rows_.front().mach) return rows_.front();
  if (mach >= rows_.back().mach) return rows_.back();
  const auto it = std::upper_bound(rows_.begin(), rows_.end(), mach,
                                   [](double m, const AeroCoefficients& r) { return m < r.mach; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  AeroCoefficients c = blend(a, b, (mach - a.mach) / (b.mach - a.mach));
  c.mach = mach;
  return c;
}

}  // namespace ff::aero
