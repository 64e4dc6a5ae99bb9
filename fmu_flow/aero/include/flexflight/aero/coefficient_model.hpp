// The coefficient model: forces and moments from a CoefficientTable in the
// aeroballistic (total angle of attack) formulation of an axisymmetric body,
// which holds for any attitude and roll rate because it never resolves the
// roll angle. With (u, v, w) = v_B, V = |v_B|, P = p d / V, sin alpha_t = |(v, w)| / V:
//   F_x = -qbar S (CX0 + CX2 sin^2 alpha_t)
//   (F_y, F_z) = -qbar S (CNa + CN2 sin alpha_t) (v, w) / V + qbar S P CNpa (w, -v) / V
//   M_ref = qbar S d [(Cma + Cm2 sin alpha_t) (0, w, -v) / V + P Cmpa (0, v, w) / V]  (x_ref)
//   M_cg  = M_ref + (x_cg - x_ref) e_x x F                              (transfer)
//         + qbar S d [ (Cld delta + Clp P) e_x + Cmq (d / V) (0, q, r) ]
// Cmq (= Cmq + Cmadot) and Clp act about the centroid.
#pragma once

#include <flexflight/aero/coefficient_table.hpp>
#include <flexflight/aero/flight_condition.hpp>

namespace ff::aero {

class CoefficientModel {
 public:
  CoefficientModel(CoefficientTable table, const ReferenceGeometry& ref);

  // `roll_deflection`: fin cant plus mean fin deflection [rad] for Cld.
  AeroLoads loads(const FlightCondition& fc, double roll_deflection = 0.0) const;
  AeroCoefficients coefficients(double mach) const { return table_.at(mach); }
  const ReferenceGeometry& reference() const { return ref_; }
  const CoefficientTable& table() const { return table_; }

 private:
  CoefficientTable table_;
  ReferenceGeometry ref_;
};

}  // namespace ff::aero
