// Element matrices against their closed forms: the exact Timoshenko stiffness,
// the classic consistent mass, rigid-body motions free of strain energy.
#include <flexflight/modal/beam_element.hpp>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cstdio>

using namespace ff::modal;

namespace {

// Closed-form stiffness of a uniform Timoshenko element, Φ = 12 EI/(k_ga L²).
Matrix4 timoshenko_stiffness(double EI, double k_ga, double L) {
  const double phi = 12 * EI / (k_ga * L * L);
  Matrix4 k;
  k << 12, 6 * L, -12, 6 * L,                               //
      6 * L, (4 + phi) * L * L, -6 * L, (2 - phi) * L * L,  //
      -12, -6 * L, 12, -6 * L,                              //
      6 * L, (2 - phi) * L * L, -6 * L, (4 + phi) * L * L;
  return EI / ((1 + phi) * L * L * L) * k;
}

// The classic consistent mass of a cubic Hermite element.
Matrix4 hermite_mass(double m, double L) {
  Matrix4 k;
  k << 156, 22 * L, 54, -13 * L,              //
      22 * L, 4 * L * L, 13 * L, -3 * L * L,  //
      54, 13 * L, 156, -22 * L,               //
      -13 * L, -3 * L * L, -22 * L, 4 * L * L;
  return m * L / 420 * k;
}

double rel(const Matrix4& a, const Matrix4& b) { return (a - b).norm() / b.norm(); }

Section section() {
  Section s;
  s.EA = 2e8;
  s.GJ = 3e5;
  s.EIy = 4e5;
  s.EIz = 5e5;
  s.kGAy = 3e6;
  s.kGAz = 2e6;
  s.m = 30;
  s.ip = 0.3;
  s.iy = 0.12;
  s.iz = 0.15;
  return s;
}

}  // namespace

TEST(BeamElement, TimoshenkoStiffnessIsTheExactOne) {
  for (double L : {0.05, 0.3, 2.0}) {
    const PlaneSection p{4e5, 2e6, 30, 0.1};
    const auto e = plane_bending(L, p, p, BeamTheory::Timoshenko);
    const double err = rel(e.K, timoshenko_stiffness(4e5, 2e6, L));
    std::printf("[measured] Timoshenko element L %.2f m, Phi %.3g: stiffness rel. error %.2e\n", L,
                12 * 4e5 / (2e6 * L * L), err);
    EXPECT_LT(err, 1e-13);
  }
}

TEST(BeamElement, EulerBernoulliMatricesAreTheClassicOnes) {
  const double L = 0.7;
  const auto e = plane_bending(L, {4e5, 0, 30, 0}, {4e5, 0, 30, 0}, BeamTheory::EulerBernoulli);
  Matrix4 k;
  k << 12, 6 * L, -12, 6 * L, 6 * L, 4 * L * L, -6 * L, 2 * L * L, -12, -6 * L, 12, -6 * L, 6 * L,
      2 * L * L, -6 * L, 4 * L * L;
  EXPECT_LT(rel(e.K, 4e5 / (L * L * L) * k), 1e-14);
  EXPECT_LT(rel(e.M, hermite_mass(30, L)), 1e-14);
}

TEST(BeamElement, ElementIsSymmetricAndRigidMotionsCarryNoEnergy) {
  Section a = section(), b = section();
  b.EIy *= 2;  // tapered
  b.m *= 1.5;
  for (BeamTheory t : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko}) {
    const double L = 0.4;
    const ElementMatrices e = beam_element(L, a, b, t);
    EXPECT_LT((e.K - e.K.transpose()).norm(), 1e-12 * e.K.norm());
    EXPECT_LT((e.M - e.M.transpose()).norm(), 1e-12 * e.M.norm());
    // Rigid motions: node a at x = 0, node b at x = L.
    Eigen::Matrix<double, 12, 6> R = Eigen::Matrix<double, 12, 6>::Zero();
    for (int n = 0; n < 2; ++n) {
      const double x = n * L;
      const int o = 6 * n;
      R(o + Ux, 0) = R(o + Uy, 1) = R(o + Uz, 2) = R(o + Rx, 3) = 1;
      R(o + Uz, 4) = -x;
      R(o + Ry, 4) = 1;
      R(o + Uy, 5) = x;
      R(o + Rz, 5) = 1;
    }
    EXPECT_LT((e.K * R).norm(), 1e-9 * e.K.norm()) << to_string(t);
    // Mass of the rigid translation: ∫ m dx (m linear).
    EXPECT_NEAR(R.col(2).dot(e.M * R.col(2)), 0.5 * (a.m + b.m) * L, 1e-12);
    // Six zero-energy motions and six positive ones; M positive definite.
    Eigen::SelfAdjointEigenSolver<Matrix12> ks(e.K), ms(e.M);
    EXPECT_GT(ks.eigenvalues()(6), 1e-6 * ks.eigenvalues()(11));
    EXPECT_GT(ms.eigenvalues()(0), 0.0);
  }
}
