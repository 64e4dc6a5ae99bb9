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
Eigen::Vector2d fit_line(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  Eigen::MatrixXd a(x.size(), 2);
  a.col(0).setOnes();
  a.col(1) = x;
  return a.colPivHouseholderQr().solve(y);
}

/// Least-squares y = a + b s + c s|s| (the model's normal force and moment, odd in alpha).
Eigen::Vector3d fit_odd_quadratic(const Eigen::VectorXd& s, const Eigen::VectorXd& y) {
  Eigen::MatrixXd a(s.size(), 3);
  a.col(0).setOnes();
  a.col(1) = s;
  a.col(2) = s.cwiseProduct(s.cwiseAbs());
  return a.colPivHouseholderQr().solve(y);
}

/// Writes the sweep's tables, naming the points rerun at a lower CFL and those that failed.
void write_tables_of(const CaseSetup& setup, const std::vector<SweepPoint>& points,
                     const std::vector<std::string>& failed,
                     const std::vector<std::string>& retried, std::ostream& log);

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
  if (magnitudes.size() >= 2) {  // two sizes of incidence: the sin|sin| terms are separable
    const Eigen::Vector3d fn = fit_odd_quadratic(s, cn), fm = fit_odd_quadratic(s, cm);
    row.cna = fn[1];
    row.cn2 = fn[2];
    row.cma = fm[1];
    row.cm2 = fm[2];
  } else {
    row.cna = fit_line(s, cn)[1];
    row.cma = fit_line(s, cm)[1];
  }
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
        } catch (const DivergedError& e) {
          any_diverged = true;
          if (attempt >= setup.sweep_retries) {
            failed.push_back(name.str() + " (" + e.what() + ")");
            break;
          }
        } catch (const NonPhysicalStateError& e) {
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

namespace {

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

bool write_sweep_tables(const std::string& output, const std::vector<SweepPoint>& points,
                        const std::vector<std::string>& comments) {
  std::ofstream sweep(output + "_sweep.csv");
  sweep << std::setprecision(10)
        << "mach,alpha_deg,iterations,orders,converged,CD,CL,CFx,CFy,CFz,CMx,CMy,CMz\n";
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

}  // namespace ff::cfd
