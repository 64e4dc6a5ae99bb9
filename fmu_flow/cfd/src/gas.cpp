#include <flexflight/cfd/gas.hpp>

#include <cmath>

namespace ff::cfd {

Vec5 Gas::to_conservative(const Vec5& w) const {
  Vec5 u;
  const double rho = w[0];
  u[0] = rho;
  u[1] = rho * w[1];
  u[2] = rho * w[2];
  u[3] = rho * w[3];
  u[4] = w[4] / (gamma - 1.0) + 0.5 * rho * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
  return u;
}

Vec5 Gas::to_primitive(const Vec5& u) const {
  Vec5 w;
  const double rho = u[0];
  const double inv = 1.0 / rho;
  w[0] = rho;
  w[1] = u[1] * inv;
  w[2] = u[2] * inv;
  w[3] = u[3] * inv;
  w[4] = (gamma - 1.0) * (u[4] - 0.5 * (u[1] * w[1] + u[2] * w[2] + u[3] * w[3]));
  return w;
}

double Gas::pressure(const Vec5& u) const {
  return (gamma - 1.0) * (u[4] - 0.5 * (u[1] * u[1] + u[2] * u[2] + u[3] * u[3]) / u[0]);
}

double Gas::sound_speed(const Vec5& w) const { return std::sqrt(gamma * w[4] / w[0]); }

double Gas::total_enthalpy(const Vec5& w) const {
  return gamma / (gamma - 1.0) * w[4] / w[0] + 0.5 * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
}

Vec5 euler_flux_primitive(const Gas& gas, const Vec5& w, const Vec3& n, double vgn) {
  const double vn = w[1] * n[0] + w[2] * n[1] + w[3] * n[2];
  const double rel = vn - vgn;
  const double rho = w[0];
  const double p = w[4];
  const double rho_e =
      p / (gas.gamma - 1.0) + 0.5 * rho * (w[1] * w[1] + w[2] * w[2] + w[3] * w[3]);
  Vec5 f;
  const double m = rho * rel;
  f[0] = m;
  f[1] = m * w[1] + p * n[0];
  f[2] = m * w[2] + p * n[1];
  f[3] = m * w[3] + p * n[2];
  f[4] = rho_e * rel + p * vn;
  return f;
}

Vec5 euler_flux_conservative(const Gas& gas, const Vec5& u, const Vec3& n, double vgn) {
  return euler_flux_primitive(gas, gas.to_primitive(u), n, vgn);
}

Vec5 euler_jacobian_product(const Gas& gas, const Vec5& u, const Vec5& du, const Vec3& n,
                            double vgn) {
  const double rho = u[0], inv = 1.0 / rho;
  const Vec3 m(u[1], u[2], u[3]);
  const Vec3 vel = m * inv;
  const Vec3 dm(du[1], du[2], du[3]);
  const double p = gas.pressure(u);
  const double dp = (gas.gamma - 1.0) * (du[4] - vel.dot(dm) + 0.5 * vel.squaredNorm() * du[0]);
  const double vn = vel.dot(n);
  const double dvn = (dm.dot(n) - vn * du[0]) * inv;  // d(V.n) = (dm - vel drho) . n / rho
  Vec5 f;
  f[0] = dm.dot(n);
  const Vec3 fm = dm * vn + m * dvn + dp * n;
  f[1] = fm[0];
  f[2] = fm[1];
  f[3] = fm[2];
  f[4] = (du[4] + dp) * vn + (u[4] + p) * dvn;
  return f - vgn * du;
}

Vec5 freestream_primitive(const Gas& gas, double mach, double alpha, double beta, double pressure,
                          double temperature) {
  const double rho = pressure / (gas.R * temperature);
  const double speed = mach * std::sqrt(gas.gamma * gas.R * temperature);
  Vec5 w;
  w << rho, speed * std::cos(alpha) * std::cos(beta), speed * std::sin(beta),
      speed * std::sin(alpha) * std::cos(beta), pressure;
  return w;
}

bool is_physical(const Gas& gas, const Vec5& u) {
  if (!u.allFinite() || !(u[0] > 0.0)) return false;
  return gas.pressure(u) > 0.0;
}

}  // namespace ff::cfd
