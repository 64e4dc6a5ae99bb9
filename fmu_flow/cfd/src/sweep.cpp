#include <flexflight/cfd/sweep.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <ostream>
#include <set>
#include <sstream>

namespace ff::cfd {
namespace {

/// Slope and intercept of the least-squares line y = a + b x.
/// The columns of <output>_sweep.csv, written and read.
const std::vector<std::string>& sweep_columns() {
  static const std::vector<std::string> columns{
      "mach", "alpha_deg", "iterations", "orders", "converged", "CD", "CL",
      "CFx",  "CFy",       "CFz",        "CMx",    "CMy",       "CMz"};
  return columns;
}

Eigen::Vector2d fit_line(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  Eigen::MatrixXd a(x.size(), 2);
  a.col(0).setOnes();
  a.col(1) = x;
  return a.colPivHouseholderQr().solve(y);
}

/// (a, b) of the model's C = C0 + a s + b s|s| (normal force, moment; s = sin alpha): C0 is C at
/// alpha = 0 when the points have it (the mesh's asymmetry), else the intercept of the
/// least-squares line; then (C - C0)/s = a + b|s| by least squares over the nonzero angles, so
/// that every angle's relative error counts alike and the small angles keep the slope a (a fit
/// of C itself would trade them for the largest). One size of |s|: b = 0, a the mean.
Eigen::Vector2d fit_slope(const Eigen::VectorXd& s, const Eigen::VectorXd& c, bool two_sizes) {
  double c0 = 0.0;
  int zeros = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) == 0.0) c0 += c(i), ++zeros;
  c0 = zeros > 0 ? c0 / zeros : fit_line(s, c)[0];
  Eigen::VectorXd x(s.size() - zeros), y(s.size() - zeros);
  for (Eigen::Index i = 0, k = 0; i < s.size(); ++i)
    if (s(i) != 0.0) {
      x(k) = std::abs(s(i));
      y(k++) = (c(i) - c0) / s(i);
    }
  if (!two_sizes) return {y.mean(), 0.0};
  return fit_line(x, y);
}

/// Writes the sweep's tables, naming the points rerun at a lower CFL and those that failed.
void write_tables_of(const CaseSetup& setup, const std::vector<SweepPoint>& points,
                     const std::vector<std::string>& failed,
                     const std::vector<std::string>& retried, std::ostream& log) {
  std::ostringstream ref;
  const Vec3& mc = setup.reference.moment_center;
  ref << "reference: area S = " << setup.reference.area
      << " m2, length d = ref_length = " << setup.reference.length << " m, moment centre (" << mc[0]
      << ", " << mc[1] << ", " << mc[2]
      << ") in mesh axes (x_ref); body axes x_B = -x, y_B = y, z_B = -z";
  std::ostringstream gas;
  gas << "free stream p = " << setup.pressure << " Pa, T = " << setup.temperature
      << " K, gamma = " << setup.gas.gamma << "; inviscid (Euler), mesh " << setup.mesh.string();
  std::vector<std::string> comments{
      "Written by a flexflight-cfd sweep: CX0, CX2, CNa, Cma, CN2, Cm2 fitted over alpha per "
      "Mach (CN2, Cm2 only with two sizes of alpha besides 0).",
      ref.str(), gas.str(), "Cmq, Clp, Cld, CNpa, Cmpa, xcp: not computed by a steady sweep (0)."};
  for (const auto& r : retried) comments.push_back("rerun after a divergence: " + r);
  for (const auto& f : failed) comments.push_back("FAILED, not in the table: " + f);
  if (!write_sweep_tables(setup.output, points, comments))
    log << "sweep: fewer than two angles of attack per Mach number, so no " << setup.output
        << "_coefficients.csv\n";
}

}  // namespace

ModelRow fit_model_row(double mach, const std::vector<SweepPoint>& points) {
  std::vector<const SweepPoint*> pts;
  for (const auto& p : points)
    if (p.mach == mach) pts.push_back(&p);
  const auto n = static_cast<Eigen::Index>(pts.size());
  Eigen::VectorXd s(n), s2(n), cx(n), cn(n), cm(n);
  std::set<double> angles, squares, magnitudes;
  for (Eigen::Index i = 0; i < n; ++i) {
    const SweepPoint& p = *pts[static_cast<std::size_t>(i)];
    s(i) = std::sin(p.alpha_deg * std::numbers::pi / 180.0);
    s2(i) = s(i) * s(i);
    angles.insert(s(i));
    squares.insert(s2(i));
    if (s(i) != 0.0) magnitudes.insert(std::abs(s(i)));
    cx(i) = p.result.forces.cf[0];
    cn(i) = p.result.forces.cf[2];
    cm(i) = p.result.forces.cm[1];
  }
  if (angles.size() < 2) {
    std::ostringstream msg;
    msg << "sweep: Mach " << mach
        << " needs two angles of attack or more for the coefficient-model table";
    throw std::runtime_error(msg.str());
  }
  ModelRow row;
  row.mach = mach;
  if (squares.size() >= 2) {
    const Eigen::Vector2d fx = fit_line(s2, cx);
    row.cx0 = fx[0];
    row.cx2 = fx[1];
  } else {
    row.cx0 = cx.mean();
    row.cx2 = 0.0;
  }
  const bool two_sizes = magnitudes.size() >= 2;  // then the s|s| terms are separable
  const Eigen::Vector2d fn = fit_slope(s, cn, two_sizes), fm = fit_slope(s, cm, two_sizes);
  row.cna = fn[0];
  row.cn2 = fn[1];
  row.cma = fm[0];
  row.cm2 = fm[1];
  return row;
}

std::vector<SweepPoint> run_sweep(const CaseSetup& setup, std::ostream& log) {
  const Mesh mesh = Mesh::read(setup.mesh.string(), mesh_options(setup));
  ThreadPool pool(setup.threads);
  return run_sweep(
      setup, log, [&](const CaseSetup& s) { return run_case(s, mesh, pool, log); }, true);
}

std::vector<SweepPoint> run_sweep(const CaseSetup& setup, std::ostream& log,
                                  const std::function<CaseResult(const CaseSetup&)>& run_point,
                                  bool write_tables) {
  std::vector<double> machs =
      setup.sweep_mach.empty() ? std::vector<double>{setup.mach} : setup.sweep_mach;
  std::vector<double> alphas =
      setup.sweep_alpha_deg.empty() ? std::vector<double>{setup.alpha_deg} : setup.sweep_alpha_deg;
  std::vector<SweepPoint> points;
  std::vector<std::string> failed, retried;
  bool any_diverged = false;
  for (double m : machs)
    for (double a : alphas) {
      CaseSetup s = setup;
      s.mach = m;
      s.alpha_deg = a;
      std::ostringstream tag;
      tag << setup.output << "_M" << m << "_a" << a;
      s.output = tag.str();
      std::ostringstream name;
      name << "Mach " << m << ", alpha " << a << " deg";
      log << "sweep point " << name.str() << '\n';
      // A point whose pseudo-time iteration diverges or reaches a non-physical state reruns
      // from free stream at half the CFL; one that still fails is left out of the tables (and
      // named), and the others go on.
      for (int attempt = 0;; ++attempt) {
        try {
          points.push_back({m, a, run_point(s)});
          if (attempt > 0) {
            std::ostringstream note;
            note << name.str() << " at CFL " << s.solver.cfl;
            retried.push_back(note.str());
          }
          break;
        } catch (const std::runtime_error& e) {
          const bool diverged = dynamic_cast<const DivergedError*>(&e) != nullptr;
          if (!diverged && dynamic_cast<const NonPhysicalStateError*>(&e) == nullptr) throw;
          any_diverged = any_diverged || diverged;
          if (attempt >= setup.sweep_retries) {
            failed.push_back(name.str() + " (" + e.what() + ")");
            break;
          }
        }
        s.solver.cfl *= 0.5;
        s.solver.cfl_start = std::min(s.solver.cfl_start, s.solver.cfl);
        log << "sweep point " << name.str() << ": rerun from free stream at CFL " << s.solver.cfl
            << '\n';
      }
    }
  std::string summary;
  for (const auto& f : failed) summary += (summary.empty() ? "" : "; ") + f;
  if (points.empty()) throw DivergedError("sweep: every point failed: " + summary, 0);
  if (write_tables) write_tables_of(setup, points, failed, retried, log);
  if (!failed.empty()) {
    std::ostringstream msg;
    msg << "sweep: " << failed.size() << " of " << failed.size() + points.size()
        << " points failed and are not in the tables: " << summary;
    if (any_diverged) throw DivergedError(msg.str(), 0);
    throw NonPhysicalStateError(msg.str(), -1, -1, 0);
  }
  return points;
}

bool write_sweep_tables(const std::string& output, const std::vector<SweepPoint>& points,
                        const std::vector<std::string>& comments) {
  std::ofstream sweep(output + "_sweep.csv");
  for (std::size_t k = 0; k < sweep_columns().size(); ++k)
    sweep << (k > 0 ? "," : "") << sweep_columns()[k];
  sweep << '\n' << std::setprecision(10);
  std::set<double> machs;
  for (const auto& p : points) {
    const auto& f = p.result.forces;
    sweep << p.mach << ',' << p.alpha_deg << ',' << p.result.steady.iterations << ','
          << p.result.steady.orders_dropped << ',' << (p.result.steady.converged ? 1 : 0) << ','
          << f.cd << ',' << f.cl << ',' << f.cf[0] << ',' << f.cf[1] << ',' << f.cf[2] << ','
          << f.cm[0] << ',' << f.cm[1] << ',' << f.cm[2] << '\n';
    machs.insert(p.mach);
  }
  if (!sweep) throw std::runtime_error("cannot write " + output + "_sweep.csv");
  std::vector<ModelRow> rows;
  try {
    for (double m : machs) rows.push_back(fit_model_row(m, points));  // Mach increasing
  } catch (const std::runtime_error&) {
    return false;
  }
  std::ofstream model(output + "_coefficients.csv");
  for (const auto& c : comments) model << "# " << c << '\n';
  model << "mach,CX0,CX2,CNa,Cma,CN2,Cm2,Cmq,Clp,Cld,CNpa,Cmpa,xcp\n" << std::setprecision(10);
  for (const ModelRow& r : rows)
    model << r.mach << ',' << r.cx0 << ',' << r.cx2 << ',' << r.cna << ',' << r.cma << ',' << r.cn2
          << ',' << r.cm2 << ",0,0,0,0,0,0\n";
  if (!model) throw std::runtime_error("cannot write " + output + "_coefficients.csv");
  return true;
}

std::vector<SweepPoint> read_sweep_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  const std::vector<std::string>& columns = sweep_columns();
  std::vector<SweepPoint> points;
  std::string line;
  bool header = false;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::istringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (!header) {
      if (fields != columns)
        throw std::runtime_error(where +
                                 "expected the header of a sweep table (mach,alpha_deg,...)");
      header = true;
      continue;
    }
    if (fields.size() != columns.size())
      throw std::runtime_error(where + "expected " + std::to_string(columns.size()) + " fields");
    std::vector<double> v;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      std::size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(fields[k], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != fields[k].size() || fields[k].empty())
        throw std::runtime_error(where + columns[k] + " '" + fields[k] + "' is not a number");
      v.push_back(x);
    }
    SweepPoint p;
    p.mach = v[0];
    p.alpha_deg = v[1];
    p.result.steady.iterations = static_cast<int>(v[2]);
    p.result.steady.orders_dropped = v[3];
    p.result.steady.converged = v[4] != 0.0;
    p.result.forces.cd = v[5];
    p.result.forces.cl = v[6];
    p.result.forces.cf = Vec3(v[7], v[8], v[9]);
    p.result.forces.cm = Vec3(v[10], v[11], v[12]);
    points.push_back(p);
  }
  if (points.empty()) throw std::runtime_error(path + ": no sweep points");
  return points;
}

}  // namespace ff::cfd
