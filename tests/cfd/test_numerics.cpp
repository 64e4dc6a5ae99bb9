// Flux, gradients, limiter, boundary states, configuration and coefficient fits.
#include <gtest/gtest.h>

#include <flexflight/cfd/boundary.hpp>
#include <flexflight/cfd/config.hpp>
#include <flexflight/cfd/flux_ausm_plus.hpp>
#include <flexflight/cfd/flux_ausm_plus_up.hpp>
#include <flexflight/cfd/gradient.hpp>
#include <flexflight/cfd/limiter.hpp>
#include <flexflight/cfd/node_average.hpp>
#include <flexflight/cfd/sweep.hpp>
#include "cfd_test_util.hpp"

namespace ff::cfd {
namespace {

Vec5 state(double rho, double u, double v, double w, double p) {
  Vec5 s;
  s << rho, u, v, w, p;
  return s;
}

template <class Flux>
void check_consistency(const Flux& flux) {
  Gas gas;
  const Vec3 n = Vec3(0.3, -0.5, 0.8).normalized();
  for (double mach : {0.0, 0.3, 0.9, 1.0, 1.5, 3.0, -0.7, -2.0}) {
    const double c = std::sqrt(1.4 * 1e5 / 1.2);
    const Vec5 w = state(1.2, mach * c * n[0] + 10.0, mach * c * n[1], mach * c * n[2] - 5.0, 1e5);
    const Vec5 exact = euler_flux_primitive(gas, w, n, 0.0);
    const Vec5 got = flux(w, w, n, 0.0);
    EXPECT_LT((got - exact).norm(), 1e-12 * exact.norm()) << "Mach " << mach;
    // With a moving face the flux is the Euler flux relative to it.
    const Vec5 moving = flux(w, w, n, 17.0);
    EXPECT_LT((moving - euler_flux_primitive(gas, w, n, 17.0)).norm(), 1e-12 * exact.norm());
  }
}

template <class Flux>
void check_supersonic_upwind(const Flux& flux) {
  Gas gas;
  const Vec3 n(1.0, 0.0, 0.0);
  const Vec5 l = state(1.0, 800.0, 10.0, 0.0, 1e5), r = state(2.0, 700.0, 0.0, 0.0, 3e5);
  EXPECT_LT((flux(l, r, n, 0.0) - euler_flux_primitive(gas, l, n, 0.0)).norm(), 1e-9);
  EXPECT_LT((flux(r, l, -n, 0.0) - euler_flux_primitive(gas, l, -n, 0.0)).norm(), 1e-9 * 1e6);
}

template <class Flux>
void check_mirrored_state(const Flux& flux) {
  Gas gas;
  const Vec3 n = Vec3(1.0, 2.0, 2.0) / 3.0;
  const Vec5 w = state(1.1, 120.0, -40.0, 35.0, 9e4);
  Vec5 g = w;
  const double vn = w.segment<3>(1).dot(n);
  g.segment<3>(1) -= 2.0 * vn * n;
  double p = 0.0;
  const Vec5 f = flux(w, g, n, 0.0, &p);
  EXPECT_NEAR(f[0], 0.0, 1e-12);
  EXPECT_NEAR(f[4], 0.0, 1e-6);
  EXPECT_LT((f.segment<3>(1) - p * n).norm(), 1e-9);
  EXPECT_GT(p, w[4]);  // flow into the wall raises its pressure
}

// AUSM+ and AUSM+-up (with the cutoff of a subsonic and of a supersonic free stream): the same
// exact properties.
TEST(CfdFlux, AusmPlusIsConsistentWithTheEulerFlux) { check_consistency(AusmPlusFlux(Gas{})); }
TEST(CfdFlux, AusmPlusUpIsConsistentWithTheEulerFlux) {
  check_consistency(AusmPlusUpFlux(Gas{}, 0.2));
  check_consistency(AusmPlusUpFlux(Gas{}, 1.0));
}
TEST(CfdFlux, SupersonicFluxIsUpwind) {
  check_supersonic_upwind(AusmPlusFlux(Gas{}));
  check_supersonic_upwind(AusmPlusUpFlux(Gas{}, 1.0));
}
TEST(CfdFlux, MirroredStateCarriesNoMass) {
  check_mirrored_state(AusmPlusFlux(Gas{}));
  check_mirrored_state(AusmPlusUpFlux(Gas{}, 0.5));
}
TEST(CfdFlux, AusmPlusUpPressureDiffusionActsAtLowMachOnly) {
  // Equal velocities, a pressure jump: AUSM+-up's interface Mach number gets -K_p/f_a (1 - M^2)
  // dp/(rho c^2) on top of AUSM+'s, so at rest it carries mass from high to low pressure, and in
  // supersonic flow (M > 1 both sides) the two fluxes agree.
  Gas gas;
  const Vec3 n(1.0, 0.0, 0.0);
  const Vec5 l = state(1.2, 0.0, 0.0, 0.0, 1.1e5), r = state(1.2, 0.0, 0.0, 0.0, 1e5);
  EXPECT_NEAR(AusmPlusFlux(gas)(l, r, n, 0.0)[0], 0.0, 1e-12);
  EXPECT_GT(AusmPlusUpFlux(gas, 1.0)(l, r, n, 0.0)[0], 0.0);
  const Vec5 fl = state(1.2, 900.0, 0.0, 0.0, 1.1e5), fr = state(1.2, 900.0, 0.0, 0.0, 1e5);
  EXPECT_LT((AusmPlusUpFlux(gas, 1.0)(fl, fr, n, 0.0) - AusmPlusFlux(gas)(fl, fr, n, 0.0)).norm(),
            1e-9 * AusmPlusFlux(gas)(fl, fr, n, 0.0).norm());
}

TEST(CfdGradient, ExactForLinearFieldsInInteriorCells) {
  const Mesh mesh = Mesh::read(test::mesh_from_geo("hybrid", {}, "grad"));
  ThreadPool pool(2);
  Grad5 slope;
  slope << 1, 2, 3, -1, 0.5, 0.25, 2, 0, -2, 0.1, 0.2, 0.3, 4, 5, 6;
  StateField w(static_cast<std::size_t>(mesh.num_cells())),
      wb(static_cast<std::size_t>(mesh.num_boundary_faces()));
  const Vec5 base = state(1, 2, 3, 4, 5);
  for (int c = 0; c < mesh.num_cells(); ++c) w[c] = base + slope * mesh.centroid[c];
  for (int b = 0; b < mesh.num_boundary_faces(); ++b)
    wb[b] = base + slope * mesh.face_centroid[mesh.num_interior_faces() + b];
  for (GradientMethod method :
       {GradientMethod::NodeGreenGauss, GradientMethod::LeastSquares, GradientMethod::GreenGauss}) {
    std::vector<Grad5> g;
    make_gradient(method, mesh)->compute(w, wb, g, pool);
    double worst = 0.0, worst_regular = 0.0;
    for (int c = 0; c < mesh.num_cells(); ++c) {
      const double e = (g[c] - slope).norm();
      worst = std::max(worst, e);
      // Hexahedra of the structured block whose neighbours are all hexahedra (uniform spacing).
      bool regular = mesh.cell_type[c] == CellType::Hex;
      for (int k = mesh.cell_face_start[c]; k < mesh.cell_face_start[c + 1] && regular; ++k) {
        const int f = mesh.cell_faces[k];
        const int o = mesh.face_owner[f] == c ? mesh.face_neighbour[f] : mesh.face_owner[f];
        regular = o >= 0 && mesh.cell_type[o] == CellType::Hex;
      }
      if (regular) worst_regular = std::max(worst_regular, e);
    }
    if (method == GradientMethod::NodeGreenGauss) {
      // Exact wherever the node weights are (every node of the cell linearity-preserving).
      const NodeAverage average(mesh);
      const auto& exact = average.linear_exact();
      double worst_exact = 0.0;
      int cells_exact = 0;
      for (int c = 0; c < mesh.num_cells(); ++c) {
        bool all = true;
        for (int k = mesh.cell_node_start[c]; k < mesh.cell_node_start[c + 1]; ++k)
          all = all && exact[mesh.cell_nodes[k]] != 0;
        if (!all) continue;
        ++cells_exact;
        worst_exact = std::max(worst_exact, (g[c] - slope).norm());
      }
      const auto nodes = std::count(exact.begin(), exact.end(), 1);
      std::cout << "node Green-Gauss: " << nodes << " of " << exact.size()
                << " nodes linearity-preserving, " << cells_exact << " of " << mesh.num_cells()
                << " cells with only such nodes, worst error there " << worst_exact << '\n';
      EXPECT_LT(worst_exact, 1e-10);
      EXPECT_GT(cells_exact, mesh.num_cells() * 9 / 10);
    }
    const char* name = method == GradientMethod::LeastSquares ? "least squares"
                       : method == GradientMethod::GreenGauss ? "Green-Gauss"
                                                              : "node Green-Gauss";
    std::cout << name << " gradient error on a linear field: worst " << worst
              << ", worst on regular hexahedra " << worst_regular << '\n';
    if (method == GradientMethod::LeastSquares) {
      EXPECT_LT(worst, 1e-10);
    }
    EXPECT_LT(worst_regular, 1e-10);  // Green-Gauss with face averages: exact on regular cells
  }
}

TEST(CfdLimiter, VenkatakrishnanStaysInRangeAndLimitsAJump) {
  const Mesh mesh = Mesh::read(test::mesh_from_geo("hybrid", {}, "limiter"));
  ThreadPool pool(1);
  StateField w(static_cast<std::size_t>(mesh.num_cells())),
      wb(static_cast<std::size_t>(mesh.num_boundary_faces()));
  for (int c = 0; c < mesh.num_cells(); ++c)
    w[c] = mesh.centroid[c][0] < 1.0 ? state(1, 0, 0, 0, 1) : state(2, 0, 0, 0, 3);
  for (int b = 0; b < mesh.num_boundary_faces(); ++b)
    wb[b] = w[mesh.face_owner[mesh.num_interior_faces() + b]];
  std::vector<Grad5> g;
  LeastSquaresGradient(mesh).compute(w, wb, g, pool);
  StateField phi;
  VenkatakrishnanLimiter(mesh, 0.5, state(1, 1, 1, 1, 1), 1.0)
      .compute(w, wb, g, nullptr, nullptr, phi, pool);
  for (int c = 0; c < mesh.num_cells(); ++c) {
    EXPECT_GE(phi[c].minCoeff(), 0.0);
    EXPECT_LE(phi[c].maxCoeff(), 1.0 + 1e-12);
    // No new extrema: the limited reconstruction stays within the neighbours' range.
    for (int k = mesh.cell_face_start[c]; k < mesh.cell_face_start[c + 1]; ++k) {
      const int f = mesh.cell_faces[k];
      const double rho =
          w[c][0] + phi[c][0] * g[c].row(0).dot(mesh.face_centroid[f] - mesh.centroid[c]);
      EXPECT_GE(rho, 1.0 - 0.02);
      EXPECT_LE(rho, 2.0 + 0.02);
    }
  }
}

TEST(CfdBoundary, FarfieldKeepsTheFreeStreamAndWallsReflect) {
  const Mesh mesh = Mesh::read(test::mesh_from_geo("hybrid", {}, "bc"));
  Gas gas;
  for (double mach : {0.5, 2.5}) {
    const Vec5 inf = freestream_primitive(gas, mach, 0.1, 0.05, 1e5, 300.0);
    BoundaryConditions bc(mesh, gas, inf);
    for (int b = 0; b < mesh.num_boundary_faces(); ++b)
      EXPECT_LT((bc.ghost(b, inf) - inf).norm(), 1e-9 * inf.norm());
  }
}

TEST(CfdConfig, ParsesAndRefusesUnknownKeys) {
  Config c = Config::from_string(
      "mesh = a.msh  # comment\nmach = 3\nsweep_alpha = 0, 2 4\nbc.top = farfield\n");
  EXPECT_EQ(c.text("mesh"), "a.msh");
  EXPECT_DOUBLE_EQ(c.number("mach"), 3.0);
  EXPECT_EQ(c.numbers("sweep_alpha"), (std::vector<double>{0, 2, 4}));
  EXPECT_EQ(c.with_prefix("bc.").at("top"), "farfield");
  EXPECT_NO_THROW(c.check_all_used());
  Config d = Config::from_string("mesh = a.msh\nmahc = 3\n");
  EXPECT_THROW((void)read_case_setup(d), std::runtime_error);
  EXPECT_THROW((void)Config::from_string("no equals sign\n"), std::runtime_error);
}

TEST(CfdConfig, ViscousKeys) {
  // reynolds sets the pressure: Re = rho V L / mu(T), p = rho R T (air, Sutherland at 288.15 K).
  const CaseSetup s = read_case_setup(Config::from_string(
      "mesh = a.msh\nmach = 0.2\nviscous = laminar\nreynolds = 1e6\nreynolds_length = 2\n"
      "wall_temperature = 300\nbc.plate = no_slip_wall\n"));
  EXPECT_EQ(s.spatial.viscous, ViscousModel::Laminar);
  const double t = 288.15, speed = 0.2 * std::sqrt(1.4 * 287.05 * t);
  const double mu = 1.716e-5 * std::pow(t / 273.15, 1.5) * (273.15 + 110.4) / (t + 110.4);
  EXPECT_NEAR(s.pressure, 1e6 * mu / (speed * 2.0) * 287.05 * t, 1e-9 * s.pressure);
  EXPECT_DOUBLE_EQ(s.wall_temperature, 300.0);
  EXPECT_EQ(s.bc_overrides.at("plate"), BcType::NoSlipWall);
  EXPECT_EQ(mesh_options(s).wall_type, BcType::IsothermalWall);
  auto refused = [](const std::string& text, const std::string& says) {
    try {
      (void)read_case_setup(Config::from_string("mesh = a.msh\n" + text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused("viscous = turbulent\n", "unknown model");
  refused("reynolds = 1e6\n", "need viscous = laminar or sa");
  refused("viscous = laminar\nsa_cfl = 10\n", "need viscous = sa");
  refused("viscous = sa\nsa_freestream_ratio = 0\n", "sa_freestream_ratio must be > 0");
  refused("viscous = sa\nturbulent_prandtl = -1\n", "turbulent_prandtl must be > 0");
  refused("viscous = laminar\nreynolds = 1e6\npressure = 1e5\n", "not both");
  refused("viscous = laminar\nreynolds = -1\n", "reynolds must be > 0");
  refused("implicit_lines = 0.5\n", "implicit_lines");
  // RANS: the Spalart–Allmaras keys.
  const CaseSetup r =
      read_case_setup(Config::from_string("mesh = a.msh\nviscous = sa\nturbulent_prandtl = 0.85\n"
                                          "sa_freestream_ratio = 5\nsa_cfl = 50\n"));
  EXPECT_EQ(r.spatial.viscous, ViscousModel::SpalartAllmaras);
  EXPECT_DOUBLE_EQ(r.spatial.viscosity.turbulent_prandtl, 0.85);
  EXPECT_DOUBLE_EQ(r.solver.turbulence.freestream_ratio, 5.0);
  EXPECT_DOUBLE_EQ(r.solver.turbulence.cfl, 50.0);
  EXPECT_EQ(mesh_options(r).wall_type, BcType::NoSlipWall);
}

TEST(CfdSweep, FitsTheCoefficientModelColumns) {
  std::vector<SweepPoint> pts;
  for (double a : {-4.0, 0.0, 2.0, 6.0}) {
    SweepPoint p;
    p.mach = 2.0;
    p.alpha_deg = a;
    const double s = std::sin(a * std::numbers::pi / 180.0);  // the model's form
    p.result.forces.cf = Vec3(0.3 + 2.5 * s * s, 0.0, 4.0 * s + 9.0 * s * std::abs(s));
    p.result.forces.cm = Vec3(0.0, -7.0 * s + 6.0 * s * std::abs(s), 0.0);
    pts.push_back(p);
  }
  const ModelRow row = fit_model_row(2.0, pts);
  EXPECT_NEAR(row.cx0, 0.3, 1e-12);
  EXPECT_NEAR(row.cx2, 2.5, 1e-10);
  EXPECT_NEAR(row.cna, 4.0, 1e-10);
  EXPECT_NEAR(row.cma, -7.0, 1e-10);
  EXPECT_NEAR(row.cn2, 9.0, 1e-9);
  EXPECT_NEAR(row.cm2, 6.0, 1e-9);
}

TEST(CfdSweep, SlopesFitTheRelativeNormalForceOverTheNonzeroAngles) {
  // Not in the model's form (a cubic term), with an asymmetry CN0 at alpha = 0: the fit is the
  // least-squares line of y = (CN - CN0)/s against |s| over 2, 5 and 10 deg, written out here.
  std::vector<SweepPoint> pts;
  std::vector<double> x, y;
  for (double a : {0.0, 2.0, 5.0, 10.0}) {
    SweepPoint p;
    p.mach = 3.0;
    p.alpha_deg = a;
    const double s = std::sin(a * std::numbers::pi / 180.0);
    const double cn = 0.01 + 8.0 * s + 60.0 * s * s * s;
    p.result.forces.cf = Vec3(0.25, 0.0, cn);
    p.result.forces.cm = Vec3(0.0, 0.002 - 13.0 * s, 0.0);
    pts.push_back(p);
    if (a != 0.0) x.push_back(s), y.push_back((cn - 0.01) / s);
  }
  const double mx = (x[0] + x[1] + x[2]) / 3, my = (y[0] + y[1] + y[2]) / 3;
  double sxy = 0, sxx = 0;
  for (int i = 0; i < 3; ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  const ModelRow row = fit_model_row(3.0, pts);
  EXPECT_NEAR(row.cn2, sxy / sxx, 1e-9);
  EXPECT_NEAR(row.cna, my - sxy / sxx * mx, 1e-9);
  EXPECT_NEAR(row.cma, -13.0, 1e-9);  // Cm0 = 0.002 removed, no s|s| part
  EXPECT_NEAR(row.cm2, 0.0, 1e-9);
  // The smallest angle keeps its slope: CN/s at 2 deg within 1.5 %.
  EXPECT_NEAR((row.cna + row.cn2 * x[0]) / y[0], 1.0, 0.015);
}

TEST(CfdSweep, SymmetricAnglesGiveALinearFit) {
  // -2, 0, 2 deg: one size of alpha, so s and s|s| are not separable and CN2 = Cm2 = 0; the
  // slope is the least-squares line's.
  std::vector<SweepPoint> pts;
  for (double a : {-2.0, 0.0, 2.0}) {
    SweepPoint p;
    p.mach = 2.0;
    p.alpha_deg = a;
    const double s = std::sin(a * std::numbers::pi / 180.0);
    p.result.forces.cf = Vec3(0.3, 0.0, 4.0 * s);
    p.result.forces.cm = Vec3(0.0, -7.0 * s, 0.0);
    pts.push_back(p);
  }
  const ModelRow row = fit_model_row(2.0, pts);
  EXPECT_NEAR(row.cna, 4.0, 1e-12);
  EXPECT_NEAR(row.cma, -7.0, 1e-12);
  EXPECT_EQ(row.cn2, 0.0);
  EXPECT_EQ(row.cm2, 0.0);
}

}  // namespace
}  // namespace ff::cfd
