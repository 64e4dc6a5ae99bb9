#pragma once
// Steady sweeps over Mach number and angle of attack, written as coefficient tables.
//
// <output>_sweep.csv: one row per (Mach, alpha) with the force and moment coefficients in mesh
// axes. <output>_coefficients.csv: the table of the Flow FMU's coefficient model
// (ff::aero::CoefficientTable::read_csv; '#' comment lines, then the header
// mach,CX0,CX2,CNa,Cma,CN2,Cm2,Cmq,Clp,Cld,CNpa,Cmpa,xcp, Mach increasing), fitted over alpha
// per Mach by least squares in the model's own form (body axes: x_B = -x, y_B = y, z_B = -z of
// the mesh; free stream along +x at alpha = 0; so CX = CFx, CN = CFz, Cm = CMy; s = sin(alpha)):
//   CX = CX0 + CX2 s^2,  CN = CN0 + CNa s + CN2 s|s|,  Cm = Cm0 + Cma s + Cm2 s|s|.
// CN0 (Cm0) is the value at alpha = 0 when the sweep has it (the mesh's asymmetry), and the
// slopes are fitted to (CN - CN0)/s = CNa + CN2 |s| over the nonzero angles, each angle's
// relative error weighted alike. CN2 and Cm2 (the model's large-yaw terms) are fitted only when
// the angles hold two values of |s| besides 0 (e.g. 0, 2, 5 deg); with one (e.g. -2, 0, 2 deg)
// they are 0 and CNa is the mean of (CN - CN0)/s.
// The moment reference length of Cm is ref_length (the model's d), about moment_center. A steady
// sweep gives no rate derivatives: Cmq, Clp, Cld, CNpa, Cmpa and xcp are written as 0.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <flexflight/cfd/case_runner.hpp>

namespace ff::cfd {

struct SweepPoint {
  double mach = 0.0;
  double alpha_deg = 0.0;
  CaseResult result;
};

struct ModelRow {
  double mach = 0.0;
  double cx0 = 0.0, cx2 = 0.0, cna = 0.0, cma = 0.0;
  double cn2 = 0.0, cm2 = 0.0;  ///< large-yaw terms (0 unless two sizes of alpha besides 0)
};

/// Fits the model columns of one Mach number from its points (alpha in degrees in the points).
/// Throws std::runtime_error unless the points hold at least two angles of attack; CX2 is 0 when
/// they hold only one value of sin^2(alpha) (CX0 is then the mean); CN2 and Cm2 as above.
[[nodiscard]] ModelRow fit_model_row(double mach, const std::vector<SweepPoint>& points);

/// Runs every (sweep_mach x sweep_alpha) point on one mesh, each from free stream. A point that
/// diverges (DivergedError) or reaches a non-physical state reruns from free stream at half the
/// CFL, up to setup.sweep_retries times; one that still fails is left out, the others run and
/// the tables are written from them (their comments name the reruns and the failures), and then
/// a DivergedError (or NonPhysicalStateError) naming every failed point is thrown.
std::vector<SweepPoint> run_sweep(const CaseSetup& setup, std::ostream& log);
/// The same with each point's case (setup with its Mach number, angle and output name
/// <output>_M<mach>_a<alpha>) run by run_point, e.g. on a partitioned mesh; the tables are
/// written only when write_tables (one rank of a distributed run).
std::vector<SweepPoint> run_sweep(const CaseSetup& setup, std::ostream& log,
                                  const std::function<CaseResult(const CaseSetup&)>& run_point,
                                  bool write_tables);

/// The points of a <output>_sweep.csv (as write_sweep_tables writes it; '#' lines skipped).
/// Throws std::runtime_error naming the file and line of a malformed row.
[[nodiscard]] std::vector<SweepPoint> read_sweep_table(const std::string& path);

/// Writes <output>_sweep.csv and, when every Mach number has two angles or more,
/// <output>_coefficients.csv (returns false when it did not), with `comments` as '#' lines.
bool write_sweep_tables(const std::string& output, const std::vector<SweepPoint>& points,
                        const std::vector<std::string>& comments = {});

}  // namespace ff::cfd
