#include "ff/cfd/case_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <ostream>

#include "ff/cfd/vtk_writer.hpp"

namespace ff::cfd {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

BcType bcTypeFromKeyword(const std::string& word) {
  if (word == "wall" || word == "slip_wall") return BcType::SlipWall;
  return bcTypeFromName(word);
}
}  // namespace

CaseSetup readCaseSetup(const Config& c) {
  CaseSetup s;
  s.mesh = c.path("mesh");
  s.gas.gamma = c.number("gamma", 1.4);
  s.gas.R = c.number("gas_constant", 287.05);
  s.mach = c.number("mach", s.mach);
  s.alphaDeg = c.number("alpha", 0.0);
  s.betaDeg = c.number("beta", 0.0);
  s.pressure = c.number("pressure", s.pressure);
  s.temperature = c.number("temperature", s.temperature);
  s.spatial.order = c.integer("order", 2);
  s.spatial.gradient = gradientMethodFromName(c.text("gradient", "least_squares"));
  const std::string limiter = c.text("limiter", "venkatakrishnan");
  if (limiter != "venkatakrishnan" && limiter != "none")
    throw std::runtime_error("config: limiter must be venkatakrishnan or none");
  s.spatial.limiter = limiter == "venkatakrishnan";
  s.spatial.venkatK = c.number("venkat_k", 5.0);
  s.spatial.positivity = c.number("positivity", s.spatial.positivity);
  if (!(s.spatial.positivity > 0.0 && s.spatial.positivity < 1.0))
    throw std::runtime_error("config: positivity must lie between 0 and 1 (exclusive)");
  s.reference.length = c.number("ref_length", 1.0);
  s.spatial.refLength = s.reference.length;
  s.reference.area = c.number("ref_area", 1.0);
  const auto mc = c.numbers("moment_center");
  if (!mc.empty()) {
    if (mc.size() != 3) throw std::runtime_error("config: moment_center needs 3 numbers");
    s.reference.momentCenter = Vec3(mc[0], mc[1], mc[2]);
  }
  s.solver.cfl = c.number("cfl", s.solver.cfl);
  s.solver.cflStart = c.number("cfl_start", std::min(s.solver.cflStart, s.solver.cfl));
  s.solver.cflRampIterations = c.integer("cfl_ramp", s.solver.cflRampIterations);
  s.solver.maxIterations = c.integer("max_iterations", s.solver.maxIterations);
  s.solver.residualDrop = c.number("residual_drop", s.solver.residualDrop);
  s.solver.divergenceRise = c.number("divergence_rise", s.solver.divergenceRise);
  s.solver.limiterFreezeDrop = c.number("limiter_freeze", s.solver.limiterFreezeDrop);
  s.solver.blocks = c.integer("blocks", 2);
  s.solver.omega = c.number("omega", 1.0);
  s.solver.updateLimit = c.number("update_limit", s.solver.updateLimit);
  s.solver.localFirstOrderHold = c.integer("local_first_order", s.solver.localFirstOrderHold);
  s.solver.firstOrderIterations = c.integer("first_order_iterations", 0);
  s.solver.firstOrderDrop = c.number("first_order_drop", 0.0);
  s.solver.innerIterations = c.integer("inner_iterations", s.solver.innerIterations);
  s.solver.innerDrop = c.number("inner_drop", s.solver.innerDrop);
  s.threads = c.integer("threads", 2);
  s.reorder = c.flag("reorder", true);
  for (const auto& [name, type] : c.withPrefix("bc."))
    s.bcOverrides[name] = bcTypeFromKeyword(type);
  s.output = c.text("output", "cfd");
  if (!std::filesystem::path(s.output).is_absolute() && c.baseDir() != ".")
    s.output = (c.baseDir() / s.output).string();
  s.writeVtk = c.flag("write_vtk", true);
  s.timeStep = c.number("time_step", 0.0);
  s.timeSteps = c.integer("time_steps", 0);
  s.sweepMach = c.numbers("sweep_mach");
  s.sweepAlphaDeg = c.numbers("sweep_alpha");
  c.checkAllUsed();
  return s;
}

MeshOptions meshOptions(const CaseSetup& setup) {
  MeshOptions o;
  o.reorder = setup.reorder;
  o.bcOverrides = setup.bcOverrides;
  return o;
}

namespace {
// Second order with least-squares gradients on tetrahedra: said before the run, not refused (the
// limiter can hold the growth at a few per cent, and a user may want to see it).
void warnAboutTheGradient(const SpatialOptions& spatial, const Mesh& mesh, std::ostream& log) {
  if (spatial.order < 2 || spatial.gradient != GradientMethod::LeastSquares) return;
  const auto tets = std::count(mesh.cellType.begin(), mesh.cellType.end(), CellType::Tet);
  if (2 * tets <= mesh.numCells()) return;
  log << "warning: second order with least-squares gradients on a mostly tetrahedral mesh (" << tets
      << " of " << mesh.numCells()
      << " cells): the face-neighbour least-squares MUSCL scheme is unstable on tetrahedra (a "
         "perturbed uniform stream grows; fmu_flow/cfd/README.md, Benchmark); set gradient = "
         "green_gauss\n";
}
}  // namespace

CaseResult runCase(const CaseSetup& setup, std::ostream& log) {
  const Mesh mesh = Mesh::read(setup.mesh.string(), meshOptions(setup));
  ThreadPool pool(setup.threads);
  return runCase(setup, mesh, pool, log);
}

CaseResult runCase(const CaseSetup& s, const Mesh& mesh, ThreadPool& pool, std::ostream& log) {
  const double alpha = s.alphaDeg * kDeg, beta = s.betaDeg * kDeg;
  const Vec5 inf = freestreamPrimitive(s.gas, s.mach, alpha, beta, s.pressure, s.temperature);
  const double qInf = 0.5 * inf[0] * inf.segment<3>(1).squaredNorm();
  BoundaryConditions bc(mesh, s.gas, inf);
  Solver solver(mesh, s.gas, bc, s.spatial, s.solver, pool);
  solver.initialise(inf);
  warnAboutTheGradient(s.spatial, mesh, log);

  std::ofstream hist(s.output + "_history.csv");
  if (!hist) throw std::runtime_error("cannot write " + s.output + "_history.csv");
  hist << "iteration,time_step,time,seconds,res_rho,res_rhou,res_rhov,res_rhow,res_rhoE,relative,"
          "cfl,CD,CL,CFx,CFy,CFz,CMx,CMy,CMz,first_order_cells\n"
       << std::setprecision(10);
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  CaseResult result;
  result.cells = mesh.numCells();
  auto monitor = [&](const IterationRecord& r) {
    const ForceCoefficients f = integrateForces(mesh, solver.spatial().boundaryPressure(), inf[4],
                                                qInf, alpha, beta, s.reference);
    result.forces = f;
    hist << r.iteration << ',' << r.timeStep << ',' << solver.time() << ',' << seconds();
    for (int k = 0; k < 5; ++k) hist << ',' << r.residual[k];
    hist << ',' << r.relative << ',' << r.cfl << ',' << f.cd << ',' << f.cl;
    for (int k = 0; k < 3; ++k) hist << ',' << f.cf[k];
    for (int k = 0; k < 3; ++k) hist << ',' << f.cm[k];
    hist << ',' << r.firstOrderCells << '\n';
    if (r.iteration % 100 == 0) {
      log << "iteration " << r.iteration << "  residual drop " << std::fixed << std::setprecision(2)
          << -std::log10(r.relative) << "  CD " << std::setprecision(6) << f.cd << " CL " << f.cl
          << std::defaultfloat << '\n';
    }
  };
  int iterations = 0;
  try {
    if (s.timeStep > 0.0) {
      for (int n = 0; n < s.timeSteps; ++n) iterations += solver.advance(s.timeStep, monitor);
      result.steady.iterations = iterations;
    } else {
      result.steady = solver.runSteady(monitor);
      iterations = result.steady.iterations;
    }
  } catch (const NonPhysicalStateError& e) {
    log << "stopped: " << e.what() << "\nwriting the last good solution to " << s.output
        << "_lastgood.vtu\n";
    writeVolumeVtu(s.output + "_lastgood.vtu", mesh, s.gas, solver.primitive());
    throw;
  } catch (const DivergedError& e) {
    log << "stopped: " << e.what() << "\nwriting the diverged solution to " << s.output
        << "_diverged.vtu\n";
    writeVolumeVtu(s.output + "_diverged.vtu", mesh, s.gas, solver.primitive());
    throw;
  }
  result.wallSeconds = seconds();
  result.microsecondsPerCellIteration =
      iterations > 0
          ? 1e6 * result.wallSeconds / (static_cast<double>(iterations) * mesh.numCells())
          : 0.0;
  // Forces of the final state.
  StateField r;
  solver.spatial().evaluate(solver.state(), r);
  result.forces = integrateForces(mesh, solver.spatial().boundaryPressure(), inf[4], qInf, alpha,
                                  beta, s.reference);
  if (s.writeVtk) {
    writeVolumeVtu(s.output + ".vtu", mesh, s.gas, solver.primitive());
    writeSurfaceVtp(s.output + "_surface.vtp", mesh, solver.spatial().boundaryPressure(), inf[4],
                    qInf);
  }
  log << "done: " << iterations << " iterations, residual drop " << result.steady.ordersDropped
      << " orders" << (result.steady.converged ? " (converged)" : "") << ", " << result.wallSeconds
      << " s, " << result.microsecondsPerCellIteration << " us/cell/iteration, CD "
      << result.forces.cd << ", CL " << result.forces.cl << '\n';
  return result;
}

}  // namespace ff::cfd
