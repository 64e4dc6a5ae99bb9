// Aeroballistic coefficients against Mach number, read from CSV.
//
// Columns (a header line names them; order free):
//   mach   Mach number, strictly increasing                         (required)
//   CX0    axial-force coefficient at zero yaw (> 0 for drag)       (required)
//   CX2    axial-force growth with yaw: CX = CX0 + CX2 sin^2(alpha_t)  [1/rad^2]
//   CNa    normal-force slope                                        (required) [1/rad]
//   Cma    pitching-moment slope about the reference station x_ref   (required) [1/rad]
//   CN2    normal-force growth with yaw: CN = CNa sin(alpha_t) + CN2 sin^2(alpha_t)
//   Cm2    pitching-moment growth about x_ref: Cm = Cma sin(alpha_t) + Cm2 sin^2(alpha_t)
//          (the form of the body's viscous crossflow, Allen & Perkins: large yaw)
//   Cmq    pitch damping sum Cmq + Cmadot, per unit (q d / V)
//   Clp    roll damping, per unit (p d / V)
//   Cld    roll driving per radian of fin cant (or mean deflection)
//   CNpa   Magnus force, per unit (p d / V) per radian of yaw
//   Cmpa   Magnus moment about x_ref, per unit (p d / V) per radian of yaw
//   xcp    centre of pressure, calibers from the nose (informational, not used)
//   CDc    drag tables of the strip model: the body's crossflow drag coefficient
//          eta c_dc (crossflow efficiency times the cylinder's section drag), per
//          unit planform area; 0: no crossflow term (not used by the coefficient model)
// Absent optional columns are 0. Rates are made non-dimensional with d / V
// (McCoy, Modern Exterior Ballistics). Between rows values are linear in
// Mach; outside the table the end rows hold.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ff::aero {

struct AeroCoefficients {
  double mach = 0.0;
  double CX0 = 0.0, CX2 = 0.0;
  double CNa = 0.0, Cma = 0.0;
  double CN2 = 0.0, Cm2 = 0.0;
  double Cmq = 0.0;
  double Clp = 0.0, Cld = 0.0;
  double CNpa = 0.0, Cmpa = 0.0;
  double xcp = 0.0;
  double CDc = 0.0;
};

class CoefficientTable {
 public:
  explicit CoefficientTable(std::vector<AeroCoefficients> rows);  // checks the Mach order
  static CoefficientTable read_csv(const std::filesystem::path& file);
  // A drag table for the strip model: columns mach, CX0 (required), CX2, CDc.
  static CoefficientTable read_drag_csv(const std::filesystem::path& file);
  // Writes the table in the format read_csv reads; `comment` lines go first
  // as '#' comments.
  void write_csv(const std::filesystem::path& file, const std::vector<std::string>& comment) const;

  AeroCoefficients at(double mach) const;
  const std::vector<AeroCoefficients>& rows() const { return rows_; }

 private:
  std::vector<AeroCoefficients> rows_;
};

}  // namespace ff::aero
