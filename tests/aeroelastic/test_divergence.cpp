// Static aeroelasticity by the modal approach: torsional divergence of a
// uniform, straight, clamped wing under strip theory.
//   wing: span l, chord c, lift slope a, elastic axis a distance e aft of the
//   aerodynamic centre, torsional stiffness GJ; strip lift per span
//   L' = qbar c a (alpha0 + theta), twisting moment about the axis L' e.
// Reference (closed form, GJ theta'' + qbar c a e (alpha0 + theta) = 0,
// theta(0) = 0, theta'(l) = 0):
//   qbar_D = GJ / (e c a) (pi / 2 l)^2,
//   theta(l) = alpha0 (1 / cos(lambda l) - 1), lambda^2 = qbar c a e / GJ.
// The torsion modes come from the beam finite-element model (ff_beam) with
// the root clamped; Q_i = sum over strips of m' Phi_i ds, and the solver of
// modal_aeroelastic.hpp finds divergence and equilibrium.
#include <flexflight/aero/modal_aeroelastic.hpp>
#include <flexflight/modal/beam_model.hpp>
#include <flexflight/modal/beam_modes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using ff::modal::BeamDescription;
using ff::modal::BeamModel;
using ff::modal::ModalData;

struct Wing {
  double span = 2.0, chord = 0.5, lift_slope = 2.0 * std::numbers::pi, e = 0.1;
  double GJ = 5.0e4, ip = 1.2;  // N m2, kg m
  int strips = 400;

  BeamDescription beam() const {
    ff::modal::Section sec;
    sec.EA = 1e8;
    sec.GJ = GJ;
    sec.EIy = sec.EIz = 1e6;
    sec.m = 10.0;
    sec.ip = ip;
    BeamDescription d;
    d.title = "uniform wing in torsion";
    d.theory = ff::modal::BeamTheory::EulerBernoulli;
    d.elements = 60;
    d.stations = {{0.0, sec, 0}, {span, sec, 0}};
    return d;
  }
  double divergence_reference() const {
    const double k = std::numbers::pi / (2.0 * span);
    return GJ / (e * chord * lift_slope) * k * k;
  }
};

// The clamped wing's lowest torsion modes, as modal data (shape rx per node).
ModalData torsion_modes(const Wing& w, std::size_t count, Eigen::VectorXd& K) {
  const BeamModel model(w.beam());
  auto modes = ff::modal::family_modes(model, ff::modal::ModeKind::Torsion,
                                       ff::modal::clamp(model.node_at(0.0)));
  modes.resize(count);
  K.resize(static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i)
    K[static_cast<Eigen::Index>(i)] = modes[i].omega * modes[i].omega;  // mass-normalised
  return ff::modal::to_modal_data(model, modes, 0.0);
}

// Strip theory: generalised forces of the twist sum Phi_i q_i at dynamic pressure qbar.
ff::aero::ModalForces strip_forces(const Wing& w, const ModalData& data, double qbar,
                                   double alpha0) {
  return [&w, &data, qbar, alpha0](const Eigen::VectorXd& q) {
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(q.size());
    const double ds = w.span / w.strips;
    for (int k = 0; k < w.strips; ++k) {
      const double s = (k + 0.5) * ds;
      Eigen::VectorXd phi(q.size());
      for (Eigen::Index i = 0; i < q.size(); ++i)
        phi[i] = ff::modal::sample_shape(data, static_cast<std::size_t>(i), s).rotation.x();
      const double theta = phi.dot(q);
      const double moment = qbar * w.chord * w.lift_slope * (alpha0 + theta) * w.e;  // per span
      Q += moment * ds * phi;
    }
    return Q;
  };
}

TEST(Divergence, ModalApproachMatchesTheClosedFormWithinOnePercent) {
  const Wing w;
  Eigen::VectorXd K;
  const ModalData data = torsion_modes(w, 6, K);
  // The first clamped-free torsion frequency, (pi / 2 l) sqrt(GJ / ip), checks the modes.
  const double omega1 = std::numbers::pi / (2.0 * w.span) * std::sqrt(w.GJ / w.ip);
  EXPECT_NEAR(std::sqrt(K[0]), omega1, 1e-3 * omega1);

  const double qbar0 = 1000.0;
  const auto lin = ff::aero::linearise(strip_forces(w, data, qbar0, 0.0), K.size());
  const auto q_d = ff::aero::divergence_dynamic_pressure(K, lin.A, qbar0);
  ASSERT_TRUE(q_d.has_value());
  const double ref = w.divergence_reference();
  RecordProperty("qD", std::to_string(*q_d));
  RecordProperty("qD_reference", std::to_string(ref));
  EXPECT_NEAR(*q_d, ref, 0.01 * ref);
  std::printf("qbar_D: modal (6 modes) %.6g Pa, closed form %.6g Pa, relative %.2e\n", *q_d, ref,
              *q_d / ref - 1.0);
  // One mode already gives it (the first mode is the divergence shape sin(pi s / 2 l)).
  const auto lin1 = ff::aero::linearise(strip_forces(w, data, qbar0, 0.0), 1);
  const auto q_d1 = ff::aero::divergence_dynamic_pressure(K.head(1), lin1.A, qbar0);
  ASSERT_TRUE(q_d1.has_value());
  EXPECT_NEAR(*q_d1, ref, 0.01 * ref);
}

TEST(Divergence, TipTwistBelowDivergenceMatchesTheClosedForm) {
  const Wing w;
  Eigen::VectorXd K;
  const ModalData data = torsion_modes(w, 6, K);
  const double alpha0 = 0.02;
  for (double fraction : {0.25, 0.5, 0.8}) {
    const double qbar = fraction * w.divergence_reference();
    const auto lin = ff::aero::linearise(strip_forces(w, data, qbar, alpha0), K.size());
    const Eigen::VectorXd q = ff::aero::static_equilibrium(K, lin);
    double tip = 0.0;
    for (Eigen::Index i = 0; i < q.size(); ++i)
      tip += ff::modal::sample_shape(data, static_cast<std::size_t>(i), w.span).rotation.x() * q[i];
    const double lambda = std::sqrt(qbar * w.chord * w.lift_slope * w.e / w.GJ);
    const double ref = alpha0 * (1.0 / std::cos(lambda * w.span) - 1.0);
    EXPECT_NEAR(tip, ref, 0.01 * ref) << "qbar / qbar_D = " << fraction;
    std::printf("qbar/qbar_D %.2f: tip twist %.6g, closed form %.6g, relative %.2e\n", fraction,
                tip, ref, tip / ref - 1.0);
  }
}

TEST(Divergence, NoDivergenceWithTheAxisAheadOfTheAerodynamicCentre) {
  Wing w;
  w.e = -0.05;
  Eigen::VectorXd K;
  const ModalData data = torsion_modes(w, 4, K);
  const auto lin = ff::aero::linearise(strip_forces(w, data, 1000.0, 0.0), K.size());
  EXPECT_FALSE(ff::aero::divergence_dynamic_pressure(K, lin.A, 1000.0).has_value());
}

TEST(Divergence, SolverRefusesBadInput) {
  const Eigen::VectorXd K = Eigen::VectorXd::Constant(2, 1.0);
  EXPECT_THROW(ff::aero::divergence_dynamic_pressure(K, Eigen::MatrixXd::Zero(3, 3), 1.0),
               std::invalid_argument);
  EXPECT_THROW(ff::aero::divergence_dynamic_pressure(-K, Eigen::MatrixXd::Identity(2, 2), 1.0),
               std::invalid_argument);
  ff::aero::LinearModalForces at_divergence{Eigen::VectorXd::Ones(2),
                                            Eigen::MatrixXd::Identity(2, 2)};
  EXPECT_THROW(ff::aero::static_equilibrium(K, at_divergence), std::runtime_error);
}

}  // namespace
