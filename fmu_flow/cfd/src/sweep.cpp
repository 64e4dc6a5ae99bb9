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

}  // namespace

ModelRow fit_model_row(double mach, const std::vector<SweepPoint>& points) {
  std::vector<const SweepPoint*> pts;
  for (const auto& p : points)
    if (p.mach == mach) pts.push_back(&p);
  const auto n = static_cast<Eigen::Index>(pts.size());
  Eigen::VectorXd s(n), s2(n), cx(n), cn(n), cm(n);
  std::set<double> angles, squares;
  for (Eigen::Index i = 0; i < n; ++i) {
    const SweepPoint& p = *pts[static_cast<std::size_t>(i)];
    s(i) = std::sin(p.alpha_deg * std::numbers::pi / 180.0);
    s2(i) = s(i) * s(i);
    angles.insert(s(i));
    squares.insert(s2(i));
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
  row.cna = fit_line(s, cn)[1];
  row.cma = fit_line(s, cm)[1];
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
  for (double m : machs)
    for (double a : alphas) {
      CaseSetup s = setup;
      s.mach = m;
      s.alpha_deg = a;
      std::ostringstream tag;
      tag << setup.output << "_M" << m << "_a" << a;
      s.output = tag.str();
      log << "sweep point Mach " << m << ", alpha " << a << " deg\n";
      points.push_back({m, a, run_point(s)});
    }
  if (!write_tables) return points;
  std::ostringstream ref;
  const Vec3& mc = setup.reference.moment_center;
  ref << "reference: area S = " << setup.reference.area
      << " m2, length d = ref_length = " << setup.reference.length << " m, moment centre (" << mc[0]
      << ", " << mc[1] << ", " << mc[2]
      << ") in mesh axes (x_ref); body axes x_B = -x, y_B = y, z_B = -z";
  std::ostringstream gas;
  gas << "free stream p = " << setup.pressure << " Pa, T = " << setup.temperature
      << " K, gamma = " << setup.gas.gamma << "; inviscid (Euler), mesh " << setup.mesh.string();
  const std::vector<std::string> comments{
      "Written by a flexflight-cfd sweep: CX0, CX2, CNa, Cma fitted over alpha per Mach.",
      ref.str(), gas.str(), "Cmq, Clp, Cld, CNpa, Cmpa, xcp: not computed by a steady sweep (0)."};
  if (!write_sweep_tables(setup.output, points, comments))
    log << "sweep: fewer than two angles of attack per Mach number, so no " << setup.output
        << "_coefficients.csv\n";
  return points;
}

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
  model << "mach,CX0,CX2,CNa,Cma,Cmq,Clp,Cld,CNpa,Cmpa,xcp\n" << std::setprecision(10);
  for (const ModelRow& r : rows)
    model << r.mach << ',' << r.cx0 << ',' << r.cx2 << ',' << r.cna << ',' << r.cma
          << ",0,0,0,0,0,0\n";
  if (!model) throw std::runtime_error("cannot write " + output + "_coefficients.csv");
  return true;
}

}  // namespace ff::cfd
