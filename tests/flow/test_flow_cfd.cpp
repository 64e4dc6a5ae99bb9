// The Flow FMU with model = cfd through the FMI C API, on its shipped coarse mesh
// (resources/flow_cfd_body.msh, made by gmsh from fmu_flow/resources/flow_cfd_body.geo):
// - at a steady flight state the loads after initialization equal the CFD solver's own steady
//   result, computed here with ff_cfd on the same mesh in its own axes and turned into body
//   axes by hand (an independent check of the FMU's frames: mesh placement, free stream from the
//   atmosphere and v_B, body-axis loads about the centroid);
// - a restored FMU state reproduces the following steps bit for bit;
// - with modal data of two rigid translations (Phi = e_z, e_y in body axes) Q_1 = F_B[3] and
//   Q_2 = F_B[2], at q = 0 (the loads then equal the rigid ones bit for bit) and after steps that
//   deform the mesh (the wall heaves by q_1 inside the fixed far field).
// The forced pitch oscillation (stiffness and damping against steady flow, the strip model and
// slender-body theory) is test_flow_cfd_pitch.cpp, on a finer, converged mesh.
#include "cfd_flow_options.hpp"
#include "flow_test_util.hpp"
#include "fmu_testing.hpp"

#include <flexflight/atmosphere/isa1976.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <flexflight/cfd/forces.hpp>
#include <flexflight/cfd/solver.hpp>

using ff::master::FmuInstance;
using ff::master::ImportedFmu;

namespace {

const ImportedFmu& flow() {
  static const ImportedFmu fmu(ff::testing::fmu_path("Flow"));
  return fmu;
}

void set3(FmuInstance& inst, const std::string& base, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) inst.set_real(base + "[" + std::to_string(i + 1) + "]", v[i]);
}
Eigen::Vector3d get3(FmuInstance& inst, const std::string& base) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = inst.get_real(base + "[" + std::to_string(i + 1) + "]");
  return v;
}

constexpr double kXcg = 0.07;       // m from the nose (the body is 0.10641 m long)
constexpr double kAltitude = 1000;  // m
constexpr int kSteadyIterations = 300;
constexpr double kDRef = 0.010641;               // m, the Flow FMU's default d_ref
const Eigen::Vector3d kVB{1000.0, 5.0, 17.455};  // about Mach 3, alpha 1 deg, beta 0.3 deg

void setup_cfd(FmuInstance& inst, int steady_iterations) {
  inst.set_integer(inst.vr("model"), 3);
  inst.set_real("x_cg", kXcg);
  inst.set_integer(inst.vr("cfd_order"), 1);
  inst.set_real("cfd_cfl", 20.0);
  inst.set_integer(inst.vr("cfd_steady_iterations"), steady_iterations);
  inst.set_real("cfd_steady_drop", 4.0);
  inst.set_integer(inst.vr("cfd_inner_iterations"), 10);
  set3(inst, "r_I", {0.0, 0.0, -kAltitude});
  set3(inst, "v_B", kVB);
}

void initialize(FmuInstance& inst) {
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  inst.exit_initialization_mode();
}

struct SolverLoads {
  Eigen::Vector3d F, M, friction;  ///< body axes
  int iterations = 0;
  double orders = 0.0;
};

// The FMU's steady case with the solver alone, in mesh axes (x aft, z up: body = diag(-1, 1,
// -1)); model: 0 Euler, 1 laminar, 2 Spalart–Allmaras (the last two with no-slip walls).
SolverLoads solver_loads(int model) {
  const bool viscous = model != 0;
  namespace cfd = ff::cfd;
  const std::string msh =
      std::string(std::getenv("FF_BINARY_DIR")) + "/fmu_flow/aero/fmu/flow_cfd_body.msh";
  cfd::MeshOptions mo;
  if (viscous) mo.wall_type = cfd::BcType::NoSlipWall;
  cfd::Mesh mesh = cfd::Mesh::read(msh, mo);
  const auto air = ff::atmosphere::Isa1976().at(kAltitude);
  const Eigen::Matrix3d C = Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();
  const Eigen::Vector3d v_air = C.transpose() * (-kVB);
  cfd::Vec5 w;
  w << air.density, v_air.x(), v_air.y(), v_air.z(), air.pressure;
  const cfd::Gas gas;
  cfd::ThreadPool pool(2);
  cfd::BoundaryConditions bc(mesh, gas, w);
  cfd::SpatialOptions sp = ff::flow::test::cfd_flow_spatial_options(1, kDRef);
  if (viscous)
    sp.viscous = model == 1 ? cfd::ViscousModel::Laminar : cfd::ViscousModel::SpalartAllmaras;
  cfd::SolverOptions so;
  so.cfl = 20.0;
  so.cfl_start = 5.0;
  so.max_iterations = kSteadyIterations;
  so.residual_drop = 4.0;
  cfd::Solver solver(static_cast<const cfd::Mesh&>(mesh), gas, bc, sp, so, pool);
  solver.initialise(w);
  const cfd::SteadyResult r = solver.run_steady();
  cfd::ReferenceValues ref;
  ref.moment_center = Eigen::Vector3d(kXcg, 0, 0);
  const cfd::ForceCoefficients f =
      cfd::integrate_forces(mesh, solver.spatial().boundary_pressure(), air.pressure, 1.0, 0, 0,
                            ref, &solver.spatial().wall_shear());
  return {C * f.force, C * f.moment, C * f.friction, r.iterations, r.orders_dropped};
}

TEST(FlowCfd, SteadyLoadsEqualTheSolversOwnSteadyResult) {
  FmuInstance inst(flow(), "cfd");
  setup_cfd(inst, kSteadyIterations);
  initialize(inst);
  const Eigen::Vector3d F = get3(inst, "F_B"), M = get3(inst, "M_B");
  const int iterations = inst.get_integer(inst.vr("cfd_inner_used"));
  const SolverLoads ref = solver_loads(0);
  const Eigen::Vector3d &Fref = ref.F, &Mref = ref.M;
  const auto air = ff::atmosphere::Isa1976().at(kAltitude);
  std::printf("FMU: F_B = (%.5f %.5f %.5f) N, M_B = (%.6f %.6f %.6f) N m, %d iterations\n", F.x(),
              F.y(), F.z(), M.x(), M.y(), M.z(), iterations);
  std::printf(
      "ff_cfd: F_B = (%.5f %.5f %.5f) N, M_B = (%.6f %.6f %.6f) N m, %d iterations, "
      "%.2f orders\n",
      Fref.x(), Fref.y(), Fref.z(), Mref.x(), Mref.y(), Mref.z(), ref.iterations, ref.orders);
  std::printf("relative differences: |dF|/|F| = %.2e, |dM|/|M| = %.2e\n",
              (F - Fref).norm() / Fref.norm(), (M - Mref).norm() / Mref.norm());
  // The two runs solve the same discrete problem on geometry that differs by round-off (the
  // FMU's mesh is placed in its frame, rotated and shifted). On this mesh the steady residual
  // stalls near 2 orders (a small limit cycle of the base expansion, CX wandering by ~0.1 %),
  // so the two stop at different points of the cycle: observed 3e-4 (F) and 1e-4 (M) relative;
  // a frame or sign error would be O(1).
  EXPECT_LT((F - Fref).norm(), 2e-3 * Fref.norm());
  EXPECT_LT((M - Mref).norm(), 2e-3 * Mref.norm());
  EXPECT_LT(F.x(), 0.0);  // drag
  EXPECT_LT(F.z(), 0.0);  // alpha > 0: normal force up (-z_B)
  EXPECT_NEAR(inst.get_real("mach"), kVB.norm() / air.speed_of_sound, 1e-12);
}

// The second-order limiter's length: cfd_limiter_length = 0 means d_ref (the length of the CFD's
// grid studies), so the default and d_ref given explicitly are the same scheme, bit for bit; the
// far field's size (0.23 m on this mesh) limits far more and moves the steady loads.
TEST(FlowCfd, LimiterLengthDefaultsToTheReferenceDiameter) {
  auto steady_loads = [](double length) {
    FmuInstance inst(flow(), "cfd");
    setup_cfd(inst, kSteadyIterations);
    inst.set_integer(inst.vr("cfd_order"), 2);
    if (length >= 0) inst.set_real("cfd_limiter_length", length);
    initialize(inst);
    Eigen::Matrix<double, 6, 1> loads;
    loads << get3(inst, "F_B"), get3(inst, "M_B");
    return loads;
  };
  const auto by_default = steady_loads(-1.0), d_ref = steady_loads(kDRef), far = steady_loads(0.23);
  const double moved = (far - by_default).norm() / by_default.norm();
  std::printf("limiter length d_ref vs 0.23 m: loads differ by %.2e (relative)\n", moved);
  EXPECT_EQ(by_default, d_ref);
  EXPECT_GT(moved, 1e-4);
}

// The FMU's loads with cfd_viscous = model against the solver's own (the mesh resolves no
// boundary layer: this checks the path, not the friction's size); returns the solver's.
SolverLoads check_viscous_loads(int model, const char* name) {
  FmuInstance inst(flow(), "cfd");
  setup_cfd(inst, kSteadyIterations);
  inst.set_integer(inst.vr("cfd_viscous"), model);
  initialize(inst);
  const Eigen::Vector3d F = get3(inst, "F_B"), M = get3(inst, "M_B");
  const SolverLoads ref = solver_loads(model);
  std::printf(
      "%s FMU: F_B = (%.5f %.5f %.5f) N; ff_cfd: (%.5f %.5f %.5f) N, friction "
      "(%.5f %.5f %.5f) N, %.2f orders\n",
      name, F.x(), F.y(), F.z(), ref.F.x(), ref.F.y(), ref.F.z(), ref.friction.x(),
      ref.friction.y(), ref.friction.z(), ref.orders);
  EXPECT_LT(ref.friction.x(), 0.0);  // friction drags the body back along -x_B
  EXPECT_LT((F - ref.F).norm(), 2e-3 * ref.F.norm());
  EXPECT_LT((M - ref.M).norm(), 2e-3 * ref.M.norm());
  return ref;
}

TEST(FlowCfd, LaminarLoadsIncludeTheSolversFriction) {
  // cfd_viscous = laminar: the FMU's loads equal the laminar solver's own, friction included.
  const SolverLoads ref = check_viscous_loads(1, "laminar");
  EXPECT_GT(ref.friction.norm(), 1e-3 * ref.F.norm());
}

// cfd_viscous = sa: the same with the RANS solver.
TEST(FlowCfd, RansLoadsEqualTheSolversOwn) { (void)check_viscous_loads(2, "SA"); }

void check_restored_state(int viscous) {
  FmuInstance inst(flow(), "cfd");
  setup_cfd(inst, 100);
  inst.set_integer(inst.vr("cfd_viscous"), viscous);
  set3(inst, "omega_B", {20.0, 3.0, -2.0});
  initialize(inst);
  const double h = 2e-5;
  double t = 0.0;
  ASSERT_EQ(inst.do_step(t, h), fmi2OK);
  t += h;
  fmi2FMUstate s = inst.get_state();
  const std::vector<char> bytes = inst.serialize_state(s);
  std::vector<Eigen::Vector3d> first;
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(inst.do_step(t + k * h, h), fmi2OK);
    first.push_back(get3(inst, "F_B"));
    first.push_back(get3(inst, "M_B"));
  }
  auto replay = [&](const char* what) {
    for (int k = 0; k < 2; ++k) {
      ASSERT_EQ(inst.do_step(t + k * h, h), fmi2OK);
      const Eigen::Vector3d F = get3(inst, "F_B"), M = get3(inst, "M_B");
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(F[i], first[2 * k][i]) << what << " step " << k;
        EXPECT_EQ(M[i], first[2 * k + 1][i]) << what << " step " << k;
      }
    }
  };
  inst.set_state(s);
  replay("set_state");
  fmi2FMUstate d = inst.deserialize_state(bytes);
  inst.set_state(d);
  replay("deserialized");
  std::printf("F_B after 3 steps (%.6f %.6f %.6f) N, state %zu bytes\n", first[2].x(), first[2].y(),
              first[2].z(), bytes.size());
  inst.free_state(s);
  inst.free_state(d);
}

TEST(FlowCfd, RestoredStateReproducesTheStepsBitForBit) { check_restored_state(0); }

// RANS: the state carries nu~ and its time levels.
TEST(FlowCfd, RestoredRansStateReproducesTheStepsBitForBit) { check_restored_state(2); }

// Two rigid translations (z, then y) on nodes at the nose and beyond the base.
std::string translation_modes() {
  return "flexflight-modal 1\ntitle rigid translations\nnodes 2\nmodes 2\nnode 1 0\n"
         "node 2 0.2\nmode 1 frequency 1 kind other\n1 0 0 1 0 0 0\n2 0 0 1 0 0 0\n"
         "mode 2 frequency 1 kind other\n1 0 1 0 0 0 0\n2 0 1 0 0 0 0\n";
}

TEST(FlowCfd, TranslationModesGiveTheForceComponents) {
  const auto file = ff::flow::test::write_file("translations.modal", translation_modes());
  FmuInstance rigid(flow(), "rigid");
  setup_cfd(rigid, 100);
  initialize(rigid);
  FmuInstance inst(flow(), "cfd");
  setup_cfd(inst, 100);
  inst.set_string(inst.vr("modal_file"), file.string());
  inst.set_integer(inst.vr("n_modes"), 2);
  initialize(inst);
  for (int i = 0; i < 3; ++i) {
    const std::string n = "F_B[" + std::to_string(i + 1) + "]";
    EXPECT_EQ(inst.get_real(n), rigid.get_real(n)) << n;
  }
  auto check = [&](const char* when) {
    const Eigen::Vector3d F = get3(inst, "F_B");
    std::printf("%s: F_B = (%.6f %.6f %.6f) N, Q = (%.6f %.6f)\n", when, F.x(), F.y(), F.z(),
                inst.get_real("modal.Q[1]"), inst.get_real("modal.Q[2]"));
    EXPECT_NEAR(inst.get_real("modal.Q[1]"), F.z(), 1e-12 * F.norm()) << when;
    EXPECT_NEAR(inst.get_real("modal.Q[2]"), F.y(), 1e-12 * F.norm()) << when;
    EXPECT_EQ(inst.get_real("modal.Q[3]"), 0.0);
  };
  check("q = 0");
  // Heave the wall by 0.2 mm over the steps, with the matching rate.
  const double h = 2e-5, rate = 2.0;
  for (int k = 0; k < 5; ++k) {
    inst.set_real("modal.q[1]", rate * h * k);
    inst.set_real("modal.qdot[1]", rate);
    ASSERT_EQ(inst.do_step(k * h, h), fmi2OK);
  }
  check("after 5 deforming steps");
}

}  // namespace
