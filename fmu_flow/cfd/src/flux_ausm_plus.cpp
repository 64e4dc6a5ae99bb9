#include <flexflight/cfd/flux_ausm_plus.hpp>

#include <algorithm>
#include <cmath>

namespace ff::cfd {
namespace {

// Fourth-degree split Mach numbers M+- and fifth-degree split pressures P+-.
inline double mach_plus(double m) {
  if (std::abs(m) >= 1.0) return 0.5 * (m + std::abs(m));
  const double a = m + 1.0, b = m * m - 1.0;
  return 0.25 * a * a + AusmPlusFlux::kBeta * b * b;
}
inline double mach_minus(double m) {
  if (std::abs(m) >= 1.0) return 0.5 * (m - std::abs(m));
  const double a = m - 1.0, b = m * m - 1.0;
  return -0.25 * a * a - AusmPlusFlux::kBeta * b * b;
}
inline double pressure_plus(double m) {
  if (std::abs(m) >= 1.0) return m > 0.0 ? 1.0 : 0.0;
  const double a = m + 1.0, b = m * m - 1.0;
  return 0.25 * a * a * (2.0 - m) + AusmPlusFlux::kAlpha * m * b * b;
}
inline double pressure_minus(double m) {
  if (std::abs(m) >= 1.0) return m < 0.0 ? 1.0 : 0.0;
  const double a = m - 1.0, b = m * m - 1.0;
  return 0.25 * a * a * (2.0 + m) - AusmPlusFlux::kAlpha * m * b * b;
}

}  // namespace

Vec5 AusmPlusFlux::operator()(const Vec5& w_l, const Vec5& w_r, const Vec3& n, double vgn,
                              double* pressure_out, const Vec3* grid_velocity) const {
  const double g = gas_.gamma;
  const double rho_l = w_l[0], p_l = w_l[4];
  const double rho_r = w_r[0], p_r = w_r[4];
  const double vn_l = w_l[1] * n[0] + w_l[2] * n[1] + w_l[3] * n[2];
  const double vn_r = w_r[1] * n[0] + w_r[2] * n[1] + w_r[3] * n[2];
  const double u_l = vn_l - vgn, u_r = vn_r - vgn;  // velocities relative to the face
  const double h_l =
      g / (g - 1.0) * p_l / rho_l + 0.5 * (w_l[1] * w_l[1] + w_l[2] * w_l[2] + w_l[3] * w_l[3]);
  const double h_r =
      g / (g - 1.0) * p_r / rho_r + 0.5 * (w_r[1] * w_r[1] + w_r[2] * w_r[2] + w_r[3] * w_r[3]);
  // Interface speed of sound from the critical speeds of sound (Liou 1996, Eq. 40); on a moving
  // face from the total enthalpy relative to the face (energy is still carried as absolute H).
  double hc_l = h_l, hc_r = h_r;
  if (grid_velocity != nullptr) {
    const Vec3& s = *grid_velocity;
    const Vec3 rl(w_l[1] - s[0], w_l[2] - s[1], w_l[3] - s[2]);
    const Vec3 rr(w_r[1] - s[0], w_r[2] - s[1], w_r[3] - s[2]);
    hc_l = g / (g - 1.0) * p_l / rho_l + 0.5 * rl.squaredNorm();
    hc_r = g / (g - 1.0) * p_r / rho_r + 0.5 * rr.squaredNorm();
  }
  const double k = 2.0 * (g - 1.0) / (g + 1.0);
  const double cs_l = std::sqrt(k * hc_l), cs_r = std::sqrt(k * hc_r);
  const double c_l = cs_l * cs_l / std::max(cs_l, u_l);
  const double c_r = cs_r * cs_r / std::max(cs_r, -u_r);
  const double c = std::min(c_l, c_r);
  const double m_l = u_l / c, m_r = u_r / c;
  const double m = mach_plus(m_l) + mach_minus(m_r);
  const double p = pressure_plus(m_l) * p_l + pressure_minus(m_r) * p_r;
  const double mass_l = c * 0.5 * (m + std::abs(m)) * rho_l;
  const double mass_r = c * 0.5 * (m - std::abs(m)) * rho_r;
  Vec5 f;
  f[0] = mass_l + mass_r;
  f[1] = mass_l * w_l[1] + mass_r * w_r[1] + p * n[0];
  f[2] = mass_l * w_l[2] + mass_r * w_r[2] + p * n[1];
  f[3] = mass_l * w_l[3] + mass_r * w_r[3] + p * n[2];
  f[4] = mass_l * h_l + mass_r * h_r + p * vgn;
  if (pressure_out != nullptr) *pressure_out = p;
  return f;
}

}  // namespace ff::cfd
