#pragma once
// AUSM+ convective flux (M.-S. Liou, J. Comput. Phys. 129, 1996).
#include <flexflight/cfd/gas.hpp>

namespace ff::cfd {

class AusmPlusFlux {
 public:
  explicit AusmPlusFlux(const Gas& gas) : gas_(gas) {}

  /// Numerical flux per unit area through the unit normal n (pointing from left to right) of a
  /// face moving with normal speed vgn (zero on a fixed mesh), from primitive states.
  /// If pressure_out is given, the interface pressure is stored there. On a moving mesh,
  /// grid_velocity (the face's whole grid velocity, normal part vgn) makes the interface speed of
  /// sound use the total enthalpy of the velocity relative to the face, so that the flux is
  /// Galilean invariant; null (fixed mesh) uses the absolute velocity.
  [[nodiscard]] Vec5 operator()(const Vec5& w_l, const Vec5& w_r, const Vec3& n, double vgn,
                                double* pressure_out = nullptr,
                                const Vec3* grid_velocity = nullptr) const;

  static constexpr double kAlpha = 3.0 / 16.0;
  static constexpr double kBeta = 1.0 / 8.0;

 private:
  Gas gas_;
};

}  // namespace ff::cfd
