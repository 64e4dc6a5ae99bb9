#pragma once
// Runs one case (steady or unsteady) from a configuration and writes its outputs:
// <output>_history.csv, <output>.vtu, <output>_surface.vtp (<output>_lastgood.vtu on failure).
#include <iosfwd>
#include <map>
#include <string>

#include <flexflight/cfd/config.hpp>
#include <flexflight/cfd/forces.hpp>
#include <flexflight/cfd/solver.hpp>

namespace ff::cfd {

struct CaseSetup {
  std::filesystem::path mesh;
  Gas gas;
  double mach = 0.8;
  double alpha_deg = 0.0;
  double beta_deg = 0.0;
  double pressure = 101325.0;
  double temperature = 288.15;
  /// Isothermal walls at this temperature (K) in viscous runs; <= 0: adiabatic walls.
  double wall_temperature = 0.0;
  SpatialOptions spatial;
  SolverOptions solver;
  ReferenceValues reference;
  int threads = 2;
  bool reorder = true;
  std::map<std::string, BcType> bc_overrides;
  std::string output = "cfd";
  bool write_vtk = true;
  double time_step = 0.0;  ///< > 0: unsteady, dual time stepping
  int time_steps = 0;
  std::vector<double> sweep_mach;
  std::vector<double> sweep_alpha_deg;
  int sweep_retries =
      2;  ///< a point that diverges reruns from free stream at half the CFL, this often
};

/// Reads the keys documented in fmu_flow/cfd/README.md; refuses unknown keys.
[[nodiscard]] CaseSetup read_case_setup(const Config& config);

struct CaseResult {
  SteadyResult steady;
  ForceCoefficients forces;
  double wall_seconds = 0.0;
  double microseconds_per_cell_iteration = 0.0;
  int cells = 0;
};

/// Runs the case on a mesh already read. On a non-physical state it writes
/// <output>_lastgood.vtu and rethrows NonPhysicalStateError.
CaseResult run_case(const CaseSetup& setup, const Mesh& mesh, ThreadPool& pool, std::ostream& log);
/// Reads the mesh, then runs.
CaseResult run_case(const CaseSetup& setup, std::ostream& log);

[[nodiscard]] MeshOptions mesh_options(const CaseSetup& setup);

}  // namespace ff::cfd
