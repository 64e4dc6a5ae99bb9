#include <flexflight/cfd/case_runner.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <ostream>

#include <flexflight/cfd/history_writer.hpp>
#include <flexflight/cfd/vtk_writer.hpp>

namespace ff::cfd {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

BcType bc_type_from_keyword(const std::string& word) {
  if (word == "wall" || word == "slip_wall") return BcType::SlipWall;
  if (word == "no_slip_wall") return BcType::NoSlipWall;
  if (word == "isothermal_wall") return BcType::IsothermalWall;
  return bc_type_from_name(word);
}

// A key that takes one of two words (the first is the default): true for the first.
bool one_of_two(const Config& c, const std::string& key, const std::string& first,
                const std::string& second) {
  const std::string word = c.text(key, first);
  if (word != first && word != second)
    throw std::runtime_error("config: " + key + " must be " + first + " or " + second);
  return word == first;
}
// viscous, prandtl, wall_temperature, reynolds and reynolds_length, and the RANS keys
// turbulent_prandtl, sa_freestream_ratio, sa_cfl; reynolds sets the free stream's pressure (after
// mach and temperature are read).
void read_viscous_keys(const Config& c, CaseSetup& s) {
  s.spatial.viscous = viscous_model_from_name(c.text("viscous", "euler"));
  s.spatial.viscosity.prandtl = c.number("prandtl", s.spatial.viscosity.prandtl);
  if (!(s.spatial.viscosity.prandtl > 0.0)) throw std::runtime_error("config: prandtl must be > 0");
  s.wall_temperature = c.number("wall_temperature", 0.0);
  const bool viscous = s.spatial.viscous != ViscousModel::Euler;
  if (!viscous && (c.has("reynolds") || c.has("wall_temperature")))
    throw std::runtime_error("config: reynolds and wall_temperature need viscous = laminar or sa");
  const bool rans = s.spatial.viscous == ViscousModel::SpalartAllmaras;
  if (!rans && (c.has("turbulent_prandtl") || c.has("sa_freestream_ratio") || c.has("sa_cfl")))
    throw std::runtime_error(
        "config: turbulent_prandtl, sa_freestream_ratio and sa_cfl need viscous = sa");
  TurbulenceOptions& t = s.solver.turbulence;
  s.spatial.viscosity.turbulent_prandtl =
      c.number("turbulent_prandtl", s.spatial.viscosity.turbulent_prandtl);
  t.freestream_ratio = c.number("sa_freestream_ratio", t.freestream_ratio);
  t.cfl = c.number("sa_cfl", t.cfl);
  if (!(s.spatial.viscosity.turbulent_prandtl > 0.0))
    throw std::runtime_error("config: turbulent_prandtl must be > 0");
  if (!(t.freestream_ratio > 0.0))
    throw std::runtime_error("config: sa_freestream_ratio must be > 0 (the TMR's is 3)");
  if (!(t.cfl >= 0.0)) throw std::runtime_error("config: sa_cfl must be >= 0 (0: the mean flow's)");
  const double length = c.number("reynolds_length", s.reference.length);
  if (!(length > 0.0)) throw std::runtime_error("config: reynolds_length must be > 0");
  if (!c.has("reynolds")) return;
  if (c.has("pressure"))
    throw std::runtime_error(
        "config: give pressure or reynolds, not both (reynolds sets the pressure)");
  const double re = c.number("reynolds");
  if (!(re > 0.0)) throw std::runtime_error("config: reynolds must be > 0");
  // Re = rho V L / mu(T) at the given Mach number and temperature: rho, then p = rho R T.
  const double speed = s.mach * std::sqrt(s.gas.gamma * s.gas.R * s.temperature);
  const double rho = re * s.spatial.viscosity(s.temperature) / (speed * length);
  s.pressure = rho * s.gas.R * s.temperature;
}
}  // namespace

CaseSetup read_case_setup(const Config& c) {
  CaseSetup s;
  s.mesh = c.path("mesh");
  s.gas.gamma = c.number("gamma", 1.4);
  s.gas.R = c.number("gas_constant", 287.05);
  s.mach = c.number("mach", s.mach);
  s.alpha_deg = c.number("alpha", 0.0);
  s.beta_deg = c.number("beta", 0.0);
  s.pressure = c.number("pressure", s.pressure);
  s.temperature = c.number("temperature", s.temperature);
  s.spatial.order = c.integer("order", 2);
  s.spatial.flux = flux_scheme_from_name(c.text("flux", "ausm_plus"));
  s.spatial.mach_cutoff = std::min(1.0, c.number("mach_cutoff", s.mach));
  s.spatial.gradient = gradient_method_from_name(c.text("gradient", "node_green_gauss"));
  s.spatial.limiter = one_of_two(c, "limiter", "venkatakrishnan", "none");
  s.spatial.venkat_k = c.number("venkat_k", s.spatial.venkat_k);
  s.spatial.limiter_node_bounds = c.flag("limiter_node_bounds", s.spatial.limiter_node_bounds);
  s.spatial.positivity = c.number("positivity", s.spatial.positivity);
  if (!(s.spatial.positivity > 0.0 && s.spatial.positivity < 1.0))
    throw std::runtime_error("config: positivity must lie between 0 and 1 (exclusive)");
  s.reference.length = c.number("ref_length", 1.0);
  s.spatial.ref_length = s.reference.length;
  read_viscous_keys(c, s);
  s.reference.area = c.number("ref_area", 1.0);
  const auto mc = c.numbers("moment_center");
  if (!mc.empty()) {
    if (mc.size() != 3) throw std::runtime_error("config: moment_center needs 3 numbers");
    s.reference.moment_center = Vec3(mc[0], mc[1], mc[2]);
  }
  s.solver.cfl = c.number("cfl", s.solver.cfl);
  s.solver.cfl_start = c.number("cfl_start", std::min(s.solver.cfl_start, s.solver.cfl));
  s.solver.cfl_ramp_iterations = c.integer("cfl_ramp", s.solver.cfl_ramp_iterations);
  s.solver.max_iterations = c.integer("max_iterations", s.solver.max_iterations);
  s.solver.residual_drop = c.number("residual_drop", s.solver.residual_drop);
  s.solver.divergence_rise = c.number("divergence_rise", s.solver.divergence_rise);
  s.solver.limiter_freeze_drop = c.number("limiter_freeze", s.solver.limiter_freeze_drop);
  s.solver.blocks = c.integer("blocks", 2);
  s.solver.omega = c.number("omega", 1.0);
  s.solver.line_anisotropy = c.number("implicit_lines", s.solver.line_anisotropy);
  if (s.solver.line_anisotropy != 0.0 && !(s.solver.line_anisotropy > 1.0))
    throw std::runtime_error("config: implicit_lines must be 0 (point sweeps) or > 1");
  s.solver.update_limit = c.number("update_limit", s.solver.update_limit);
  s.solver.local_first_order_hold = c.integer("local_first_order", s.solver.local_first_order_hold);
  s.solver.first_order_iterations = c.integer("first_order_iterations", 0);
  s.solver.first_order_drop = c.number("first_order_drop", s.solver.first_order_drop);
  s.solver.steady_hold_permanent = one_of_two(c, "steady_hold", "permanent", "renewed");
  s.solver.krylov_vectors = c.integer("krylov_vectors", s.solver.krylov_vectors);
  s.solver.krylov_tolerance = c.number("krylov_tolerance", s.solver.krylov_tolerance);
  s.solver.krylov_start_drop = c.number("krylov_start_drop", s.solver.krylov_start_drop);
  s.solver.krylov_cfl = c.number("krylov_cfl", s.solver.krylov_cfl);
  if (!(s.solver.krylov_cfl > 0.0)) throw std::runtime_error("config: krylov_cfl must be > 0");
  if (s.solver.krylov_vectors < 0)
    throw std::runtime_error("config: krylov_vectors must be 0 (LU-SGS alone) or positive");
  if (!(s.solver.krylov_tolerance > 0.0 && s.solver.krylov_tolerance < 1.0))
    throw std::runtime_error("config: krylov_tolerance must lie between 0 and 1 (exclusive)");
  s.solver.inner_iterations = c.integer("inner_iterations", s.solver.inner_iterations);
  s.solver.inner_drop = c.number("inner_drop", s.solver.inner_drop);
  s.solver.predictor = one_of_two(c, "predictor", "previous", "linear") ? 0 : 1;
  s.threads = c.integer("threads", 2);
  s.reorder = c.flag("reorder", true);
  for (const auto& [name, type] : c.with_prefix("bc."))
    s.bc_overrides[name] = bc_type_from_keyword(type);
  s.output = c.text("output", "cfd");
  if (!std::filesystem::path(s.output).is_absolute() && c.base_dir() != ".")
    s.output = (c.base_dir() / s.output).string();
  s.write_vtk = c.flag("write_vtk", true);
  s.time_step = c.number("time_step", 0.0);
  s.time_steps = c.integer("time_steps", 0);
  s.sweep_mach = c.numbers("sweep_mach");
  s.sweep_alpha_deg = c.numbers("sweep_alpha");
  s.sweep_retries = c.integer("sweep_retries", s.sweep_retries);
  if (s.sweep_retries < 0) throw std::runtime_error("config: sweep_retries must be >= 0");
  c.check_all_used();
  return s;
}

MeshOptions mesh_options(const CaseSetup& setup) {
  MeshOptions o;
  o.reorder = setup.reorder;
  o.bc_overrides = setup.bc_overrides;
  if (setup.spatial.viscous != ViscousModel::Euler)
    o.wall_type = setup.wall_temperature > 0.0 ? BcType::IsothermalWall : BcType::NoSlipWall;
  return o;
}

namespace {
// Second order with least-squares gradients on tetrahedra: said before the run, not refused (the
// limiter can hold the growth at a few per cent, and a user may want to see it).
void warn_about_the_gradient(const SpatialOptions& spatial, const Mesh& mesh, std::ostream& log) {
  if (spatial.order < 2 || spatial.gradient != GradientMethod::LeastSquares) return;
  const auto tets = std::count(mesh.cell_type.begin(), mesh.cell_type.end(), CellType::Tet);
  if (2 * tets <= mesh.num_cells()) return;
  log << "warning: second order with least-squares gradients on a mostly tetrahedral mesh (" << tets
      << " of " << mesh.num_cells()
      << " cells): the face-neighbour least-squares MUSCL scheme is unstable on tetrahedra (a "
         "perturbed uniform stream grows; fmu_flow/cfd/README.md, Benchmark); set gradient = "
         "node_green_gauss (the default)\n";
}
// y+ of the wall cells and the friction part of the force coefficients.
void log_wall_summary(std::ostream& log, const Mesh& mesh, const SpatialOperator& spatial,
                      const ForceCoefficients& forces, double q_inf, const ReferenceValues& ref) {
  double largest = 0.0, sum = 0.0;
  int faces = 0;
  const int ni = mesh.num_interior_faces();
  for (const Patch& p : mesh.patches) {
    if (!is_viscous_wall(p.type)) continue;
    for (int f = p.first_face; f < p.first_face + p.num_faces; ++f) {
      const double y = spatial.wall_y_plus()[static_cast<std::size_t>(f - ni)];
      largest = std::max(largest, y);
      sum += y;
      ++faces;
    }
  }
  const Vec3 cf = forces.friction / (q_inf * ref.area);
  log << "walls: y+ of the wall cells mean " << (faces > 0 ? sum / faces : 0.0) << ", largest "
      << largest << " (" << faces << " faces); friction force coefficients " << cf.transpose()
      << '\n';
}

// The drag coefficient's parts: the forebody's pressure, the base's, the friction.
void log_drag_split(std::ostream& log, const ForceCoefficients& f, double q_inf, double alpha,
                    double beta, const ReferenceValues& ref) {
  const Vec3 drag = drag_direction(alpha, beta);
  const double s = q_inf * ref.area;
  const double friction = f.friction.dot(drag) / s, base = f.base.dot(drag) / s;
  log << "drag split: CD " << f.cd << " = forebody pressure " << f.cd - friction - base
      << " + base pressure " << base << " + friction " << friction << '\n';
}
}  // namespace

CaseResult run_case(const CaseSetup& setup, std::ostream& log) {
  const Mesh mesh = Mesh::read(setup.mesh.string(), mesh_options(setup));
  ThreadPool pool(setup.threads);
  return run_case(setup, mesh, pool, log);
}

CaseResult run_case(const CaseSetup& s, const Mesh& mesh, ThreadPool& pool, std::ostream& log) {
  const double alpha = s.alpha_deg * kDeg, beta = s.beta_deg * kDeg;
  const Vec5 inf = freestream_primitive(s.gas, s.mach, alpha, beta, s.pressure, s.temperature);
  const double q_inf = 0.5 * inf[0] * inf.segment<3>(1).squaredNorm();
  BoundaryConditions bc(mesh, s.gas, inf);
  if (s.wall_temperature > 0.0) bc.set_wall_temperature(s.wall_temperature);
  Solver solver(mesh, s.gas, bc, s.spatial, s.solver, pool);
  solver.initialise(inf);
  log << "mesh " << s.mesh.string() << ": " << mesh.num_cells() << " cells, " << mesh.num_faces()
      << " faces\n";
  if (const ImplicitLines* lines = solver.implicit_lines())
    log << "implicit lines: " << lines->long_lines() << " lines of " << lines->cells_in_lines()
        << " cells\n";
  warn_about_the_gradient(s.spatial, mesh, log);

  HistoryWriter hist(s.output + "_history.csv");
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  CaseResult result;
  result.cells = mesh.num_cells();
  auto monitor = [&](const IterationRecord& r) {
    const ForceCoefficients f =
        integrate_forces(mesh, solver.spatial().boundary_pressure(), inf[4], q_inf, alpha, beta,
                         s.reference, &solver.spatial().wall_shear());
    result.forces = f;
    hist.write(r, solver.time(), seconds(), f);
    log_progress(log, r, f);
  };
  int iterations = 0;
  try {
    if (s.time_step > 0.0) {
      for (int n = 0; n < s.time_steps; ++n) iterations += solver.advance(s.time_step, monitor);
      result.steady.iterations = iterations;
    } else {
      result.steady = solver.run_steady(monitor);
      iterations = result.steady.iterations;
    }
  } catch (const NonPhysicalStateError& e) {
    log << "stopped: " << e.what() << "\nwriting the last good solution to " << s.output
        << "_lastgood.vtu\n";
    write_volume_vtu(s.output + "_lastgood.vtu", mesh, s.gas, solver.primitive());
    throw;
  } catch (const DivergedError& e) {
    log << "stopped: " << e.what() << "\nwriting the diverged solution to " << s.output
        << "_diverged.vtu\n";
    write_volume_vtu(s.output + "_diverged.vtu", mesh, s.gas, solver.primitive());
    throw;
  }
  result.wall_seconds = seconds();
  result.microseconds_per_cell_iteration =
      iterations > 0
          ? 1e6 * result.wall_seconds / (static_cast<double>(iterations) * mesh.num_cells())
          : 0.0;
  // Forces of the final state.
  StateField r;
  solver.spatial().evaluate(solver.state(), r);
  result.forces = integrate_forces(mesh, solver.spatial().boundary_pressure(), inf[4], q_inf, alpha,
                                   beta, s.reference, &solver.spatial().wall_shear());
  if (s.write_vtk) {
    const TurbulenceTransport* t = solver.turbulence();
    write_volume_vtu(s.output + ".vtu", mesh, s.gas, solver.primitive(), -1,
                     t != nullptr ? &t->nu_tilde() : nullptr,
                     t != nullptr ? &t->eddy_viscosity() : nullptr);
    write_surface_vtp(s.output + "_surface.vtp", mesh, solver.spatial().boundary_pressure(), inf[4],
                      q_inf, -1, &solver.spatial().wall_shear(), &solver.spatial().wall_y_plus());
  }
  if (solver.spatial().viscous())
    log_wall_summary(log, mesh, solver.spatial(), result.forces, q_inf, s.reference);
  log_drag_split(log, result.forces, q_inf, alpha, beta, s.reference);
  log << "done: " << iterations << " iterations, residual drop " << result.steady.orders_dropped
      << " orders" << (result.steady.converged ? " (converged)" : "") << ", " << result.wall_seconds
      << " s, " << result.microseconds_per_cell_iteration << " us/cell/iteration, CD "
      << result.forces.cd << ", CL " << result.forces.cl << '\n';
  return result;
}

}  // namespace ff::cfd
