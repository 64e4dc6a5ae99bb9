#pragma once
// Calorically perfect gas: state conversions and the Euler flux through a face.
#include <flexflight/cfd/types.hpp>

namespace ff::cfd {

struct Gas {
  double gamma = 1.4;
  double R = 287.05;  ///< specific gas constant, J/(kg K)

  [[nodiscard]] Vec5 to_conservative(const Vec5& w) const;
  [[nodiscard]] Vec5 to_primitive(const Vec5& u) const;
  [[nodiscard]] double pressure(const Vec5& u) const;     ///< from a conservative state
  [[nodiscard]] double sound_speed(const Vec5& w) const;  ///< from a primitive state
  [[nodiscard]] double total_enthalpy(const Vec5& w) const;
};

/// Physical Euler flux per unit area through unit normal n of a face moving with normal speed vgn,
/// from a primitive state: F.n - vgn U.
[[nodiscard]] Vec5 euler_flux_primitive(const Gas& gas, const Vec5& w, const Vec3& n, double vgn);
/// Same from a conservative state.
[[nodiscard]] Vec5 euler_flux_conservative(const Gas& gas, const Vec5& u, const Vec3& n,
                                           double vgn);

/// Product of the flux Jacobian d(F.n - vgn U)/dU at conservative state u with du (exact,
/// linear in du).
[[nodiscard]] Vec5 euler_jacobian_product(const Gas& gas, const Vec5& u, const Vec5& du,
                                          const Vec3& n, double vgn);

/// Free stream from Mach number, angles of attack and sideslip (rad), pressure and temperature.
/// Velocity = V (cos a cos b, sin b, sin a cos b).
[[nodiscard]] Vec5 freestream_primitive(const Gas& gas, double mach, double alpha, double beta,
                                        double pressure, double temperature);

/// True when density and pressure are finite and positive.
[[nodiscard]] bool is_physical(const Gas& gas, const Vec5& conservative);

}  // namespace ff::cfd
