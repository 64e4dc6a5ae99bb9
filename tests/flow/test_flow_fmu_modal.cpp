// The packed Flow.fmu's modal inputs and outputs through the FMI C API alone,
// on the AIM-7-like case it ships (aim7_*.csv, aim7.modal):
//   - modal.Q[i] with modal.q, modal.qdot set equals the aero library's
//     generalised forces (StripModel + ModalStrips) for the same elastic state;
//   - with a hand-written modal file whose modes are rigid translations
//     (Phi = e_z, e_y at every node), Q_1 = F_B[3] and Q_2 = F_B[2]: the
//     generalised force of a translation is the total normal force; and a rate
//     qdot_1 of that mode acts as a heave velocity (the same loads as v_B[3] +
//     qdot_1): the elastic-velocity term of the local incidence.
#include "flow_test_util.hpp"
#include "fmu_testing.hpp"

#include <flexflight/aero/modal_strips.hpp>
#include <flexflight/aero/strip_model.hpp>
#include <flexflight/atmosphere/isa1976.hpp>
#include <flexflight/modal/modal_data.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

using ff::master::FmuInstance;
using ff::master::ImportedFmu;

namespace {

const ImportedFmu& flow() {
  static const ImportedFmu fmu(ff::testing::fmu_path("Flow"));
  return fmu;
}

constexpr double kD = 0.203, kXcg = 1.98;  // the flexible case's (examples/flexible_missile)
const Eigen::Vector3d v_B{1020.0, -12.0, 30.0}, omega{0.0, 0.4, -0.2};

std::string idx(const std::string& base, int i) { return base + "[" + std::to_string(i) + "]"; }

void setup_aim7(FmuInstance& inst, const std::string& modal_file, int n_modes) {
  inst.set_integer(inst.vr("model"), 2);
  inst.set_string(inst.vr("body_file"), "aim7_body.csv");
  inst.set_string(inst.vr("fins_file"), "aim7_fins.csv");
  inst.set_string(inst.vr("drag_file"), "aim7_drag.csv");
  inst.set_string(inst.vr("modal_file"), modal_file);
  inst.set_integer(inst.vr("n_modes"), n_modes);
  inst.set_real("d_ref", kD);
  inst.set_real("x_cg", kXcg);
  inst.set_real("x_ref", kXcg);
  inst.set_real("h0", 0.0);
  for (int i = 0; i < 3; ++i) {
    inst.set_real(idx("r_I", i + 1), 0.0);
    inst.set_real(idx("v_B", i + 1), v_B[i]);
    inst.set_real(idx("omega_B", i + 1), omega[i]);
  }
}

void initialize(FmuInstance& inst) {
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  inst.exit_initialization_mode();
}

ff::aero::StripModel aim7_library() {
  const auto res = flow().resources();
  return {ff::aero::BodyProfile::read_csv(res / "aim7_body.csv"),
          ff::aero::read_fin_sets_csv(res / "aim7_fins.csv"),
          ff::aero::CoefficientTable::read_drag_csv(res / "aim7_drag.csv"),
          {kD, 0.25 * std::numbers::pi * kD * kD, kXcg, kXcg}};
}

TEST(FlowFmuModal, GeneralisedForcesEqualTheLibrarysForTheShippedModes) {
  FmuInstance inst(flow(), "flow");
  setup_aim7(inst, "aim7.modal", 16);
  std::array<double, 16> q{}, qdot{};
  for (int i = 0; i < 16; ++i) {
    q[static_cast<std::size_t>(i)] = 0.01 * std::cos(1.3 * i) / (1 + i);
    qdot[static_cast<std::size_t>(i)] = 0.2 * std::sin(0.7 * i + 0.3);
    inst.set_real(idx("modal.q", i + 1), q[static_cast<std::size_t>(i)]);
    inst.set_real(idx("modal.qdot", i + 1), qdot[static_cast<std::size_t>(i)]);
  }
  initialize(inst);
  const ff::aero::StripModel lib = aim7_library();
  const ff::aero::ModalStrips strips(
      lib, ff::modal::read_modal_data(flow().resources() / "aim7.modal"), 16);
  const ff::aero::StripElastic e = strips.elastic(q, qdot);
  const auto fc = ff::aero::FlightCondition::make(v_B, omega, ff::atmosphere::Isa1976().at(0.0));
  const ff::aero::StripLoads loads = lib.loads(fc, &e);
  std::array<double, 16> Q{};
  strips.generalised_forces(loads, Q);
  double Q_max = 0.0;
  for (double v : Q) Q_max = std::max(Q_max, std::abs(v));
  ASSERT_GT(Q_max, 1.0);
  for (int i = 0; i < 16; ++i)
    EXPECT_NEAR(inst.get_real(idx("modal.Q", i + 1)), Q[static_cast<std::size_t>(i)], 1e-12 * Q_max)
        << "mode " << i + 1;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(inst.get_real(idx("F_B", i + 1)), loads.F_B[i], 1e-12 * loads.F_B.norm());
    EXPECT_NEAR(inst.get_real(idx("M_B", i + 1)), loads.M_B[i], 1e-12 * loads.M_B.norm());
  }
  // The elastic state matters: the rigid loads differ.
  EXPECT_GT(std::abs(lib.loads(fc).F_B.z() - loads.F_B.z()), 1e-3 * std::abs(loads.F_B.z()));
}

// Two rigid translations (z, then y) on nodes at the nose and the base.
std::string translation_modes() {
  std::ostringstream s;
  s << "flexflight-modal 1\ntitle rigid translations\nnodes 2\nmodes 2\nnode 1 0\nnode 2 4\n";
  s << "mode 1 frequency 1 kind other\n1 0 0 1 0 0 0\n2 0 0 1 0 0 0\n";
  s << "mode 2 frequency 1 kind other\n1 0 1 0 0 0 0\n2 0 1 0 0 0 0\n";
  return s.str();
}

TEST(FlowFmuModal, GeneralisedForceOfARigidTranslationIsTheNormalForce) {
  const auto file = ff::flow::test::write_file("translations.modal", translation_modes());
  FmuInstance inst(flow(), "flow");
  setup_aim7(inst, file.string(), 2);
  initialize(inst);
  const double Fz = inst.get_real("F_B[3]"), Fy = inst.get_real("F_B[2]");
  ASSERT_GT(std::abs(Fz), 1e3);
  EXPECT_NEAR(inst.get_real("modal.Q[1]"), Fz, 1e-12 * std::abs(Fz));
  EXPECT_NEAR(inst.get_real("modal.Q[2]"), Fy, 1e-12 * std::abs(Fz));
  // A heave rate of the translation mode is a change of v_B[3] for the strips (the axial
  // force keeps the rigid v_B: compare the normal force and the moment only).
  const double w = 3.0;
  inst.set_real("modal.qdot[1]", w);
  const double Fz_el = inst.get_real("F_B[3]"), My_el = inst.get_real("M_B[2]");
  inst.set_real("modal.qdot[1]", 0.0);
  inst.set_real("v_B[3]", v_B.z() + w);
  EXPECT_NEAR(Fz_el, inst.get_real("F_B[3]"), 1e-3 * std::abs(Fz_el));
  EXPECT_NEAR(My_el, inst.get_real("M_B[2]"), 1e-3 * std::abs(My_el));
  EXPECT_GT(std::abs(Fz_el - Fz), 1e-3 * std::abs(Fz));
}

}  // namespace
