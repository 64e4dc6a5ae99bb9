#pragma once
// Helpers of the CFD tests: meshes from .geo files by gmsh, and the analytic references
// (oblique shock, Taylor-Maccoll cone flow), computed here.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ff::cfd::test {

inline std::string env(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr)
    throw std::runtime_error(std::string("environment variable ") + name + " unset");
  return v;
}

/// Runs gmsh on tests/cfd/geo/<geo>.geo with -setnumber parameters; returns the .msh path.
inline std::string mesh_from_geo(const std::string& geo,
                                 const std::map<std::string, double>& numbers,
                                 const std::string& tag, bool binary = false) {
  const std::string src = env("FF_SOURCE_DIR") + "/tests/cfd/geo/" + geo + ".geo";
  std::string out = (std::filesystem::current_path() / (geo + "_" + tag + ".msh")).string();
  std::ostringstream cmd;
  cmd << '"' << env("FF_GMSH") << "\" -3 \"" << src << "\" -format msh41";
  if (binary) cmd << " -bin";
  for (const auto& [k, v] : numbers) cmd << " -setnumber " << k << ' ' << v;
  cmd << " -o \"" << out << "\" > \"" << out << ".log\" 2>&1";
  if (std::system(cmd.str().c_str()) != 0) throw std::runtime_error("gmsh failed: " + cmd.str());
  return out;
}

/// Flow deflection of an oblique shock of angle beta at Mach m (theta-beta-M relation).
inline double oblique_deflection(double m, double beta, double g) {
  const double s = std::sin(beta);
  return std::atan(2.0 / std::tan(beta) * (m * m * s * s - 1.0) /
                   (m * m * (g + std::cos(2.0 * beta)) + 2.0));
}

/// Weak-shock angle for deflection theta at Mach m, by bisection between the Mach angle and the
/// angle of largest deflection.
inline double weak_shock_angle(double m, double theta, double g) {
  double lo = std::asin(1.0 / m), hi = std::numbers::pi / 2;
  // Angle of largest deflection by golden-section search.
  for (int i = 0; i < 200; ++i) {
    const double a = lo + (hi - lo) * 0.382, b = lo + (hi - lo) * 0.618;
    if (oblique_deflection(m, a, g) < oblique_deflection(m, b, g))
      lo = a;
    else
      hi = b;
  }
  double bmax = 0.5 * (lo + hi);
  lo = std::asin(1.0 / m);
  hi = bmax;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (oblique_deflection(m, mid, g) < theta ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Static pressure ratio across a shock with normal Mach number mn.
inline double shock_pressure_ratio(double mn, double g) {
  return 1.0 + 2.0 * g / (g + 1.0) * (mn * mn - 1.0);
}

/// Mach number behind a shock with normal Mach mn1 (normal component) -> normal component.
inline double shock_normal_mach_after(double mn1, double g) {
  return std::sqrt((1.0 + 0.5 * (g - 1.0) * mn1 * mn1) / (g * mn1 * mn1 - 0.5 * (g - 1.0)));
}

struct ConeSolution {
  double shock_angle = 0.0;     ///< rad
  double surface_pressure = 0;  ///< p_cone / p_inf
  double surface_mach = 0;
};

/// Taylor-Maccoll conical flow for cone half-angle theta_c at Mach m: integrates the ODE by RK4
/// from the shock to the surface (V_theta = 0), shooting on the shock angle by bisection.
inline ConeSolution taylor_maccoll(double m, double theta_c, double g) {
  // Cone angle reached from shock angle beta, and the surface radial velocity (V / V_max).
  auto integrate = [&](double beta, double& vr_surface) {
    const double mn1 = m * std::sin(beta);
    const double mn2 = shock_normal_mach_after(mn1, g);
    const double delta = oblique_deflection(m, beta, g);
    const double m2 = mn2 / std::sin(beta - delta);
    const double v = 1.0 / std::sqrt(2.0 / ((g - 1.0) * m2 * m2) + 1.0);  // V / V_max
    double vr = v * std::cos(beta - delta);
    double vt = -v * std::sin(beta - delta);
    double th = beta;
    const double h = -1e-5;
    auto rhs = [&](double t, double r, double dr) {
      const double a = 0.5 * (g - 1.0) * (1.0 - r * r - dr * dr);
      return (r * dr * dr - a * (2.0 * r + dr / std::tan(t))) / (a - dr * dr);
    };
    while (vt < 0.0 && th > 1e-4) {
      // RK4 on (vr, vt) with vr' = vt, vt' = rhs.
      const double k1r = vt, k1t = rhs(th, vr, vt);
      const double k2r = vt + 0.5 * h * k1t,
                   k2t = rhs(th + 0.5 * h, vr + 0.5 * h * k1r, vt + 0.5 * h * k1t);
      const double k3r = vt + 0.5 * h * k2t,
                   k3t = rhs(th + 0.5 * h, vr + 0.5 * h * k2r, vt + 0.5 * h * k2t);
      const double k4r = vt + h * k3t, k4t = rhs(th + h, vr + h * k3r, vt + h * k3t);
      const double vr_n = vr + h / 6.0 * (k1r + 2 * k2r + 2 * k3r + k4r);
      const double vt_n = vt + h / 6.0 * (k1t + 2 * k2t + 2 * k3t + k4t);
      if (vt_n >= 0.0) {  // linear interpolation to V_theta = 0
        const double f = vt / (vt - vt_n);
        vr_surface = vr + f * (vr_n - vr);
        return th + f * h;
      }
      vr = vr_n;
      vt = vt_n;
      th += h;
    }
    vr_surface = vr;
    return th;
  };
  double lo = std::asin(1.0 / m) + 1e-6, hi = std::asin(1.0 / m) + 0.6;
  double vr = 0.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (integrate(mid, vr) < theta_c ? lo : hi) = mid;
  }
  ConeSolution s;
  s.shock_angle = 0.5 * (lo + hi);
  integrate(s.shock_angle, vr);
  const double mn1 = m * std::sin(s.shock_angle);
  const double mn2 = shock_normal_mach_after(mn1, g);
  const double delta = oblique_deflection(m, s.shock_angle, g);
  const double m2 = mn2 / std::sin(s.shock_angle - delta);
  const double p2 = shock_pressure_ratio(mn1, g);
  const double e = g / (g - 1.0);
  const double p02 = p2 * std::pow(1.0 + 0.5 * (g - 1.0) * m2 * m2, e);
  s.surface_mach = std::sqrt(2.0 / (g - 1.0) * vr * vr / (1.0 - vr * vr));
  s.surface_pressure = p02 * std::pow(1.0 + 0.5 * (g - 1.0) * s.surface_mach * s.surface_mach, -e);
  return s;
}

}  // namespace ff::cfd::test
