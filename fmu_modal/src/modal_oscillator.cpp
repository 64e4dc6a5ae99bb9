#include <flexflight/modal/modal_oscillator.hpp>

#include <cmath>
#include <stdexcept>

namespace ff::modal {

ModalOscillator::ModalOscillator(double omega, double zeta, double generalized_mass)
    : omega_(omega), zeta_(zeta), mass_(generalized_mass) {
  if (!(omega > 0) || !std::isfinite(omega))
    throw std::invalid_argument("modal oscillator: omega must be > 0");
  if (!(zeta >= 0) || !std::isfinite(zeta))
    throw std::invalid_argument("modal oscillator: damping ratio must be >= 0");
  if (!(generalized_mass > 0) || !std::isfinite(generalized_mass))
    throw std::invalid_argument("modal oscillator: generalized mass must be > 0");
}

ModalState ModalOscillator::step(const ModalState& s, double Q0, double Q1, double h) const {
  const double w2 = omega_ * omega_;
  const double sigma = zeta_ * omega_;
  // Particular solution of the ramp, q_p(τ) = a + b τ.
  const double b = Q1 / (mass_ * w2);
  const double a = (Q0 / mass_ - 2.0 * sigma * b) / w2;
  // Homogeneous part e = q − q_p: e(h) = D_c e0 + σ D_S e0 + D_S ė0 and
  // ė(h) = −ω² D_S e0 + D_c ė0 − σ D_S ė0 with D_c = exp(−σh) c, D_S = exp(−σh) S,
  // c = cos ω_d h and S = sin(ω_d h)/ω_d (cosh and sinh/μ when over-damped,
  // 1 and h at ζ = 1). Over-damped, cosh and sinh are never formed (they
  // overflow for μh ≳ 710 while exp(−σh) underflows): with the slow rate
  // r = σ − μ = ω / (ζ + √(ζ²−1)) ≥ 0, D_c = exp(−rh) (1 + exp(−2μh)) / 2 and
  // D_S = −exp(−rh) expm1(−2μh) / (2μ), every factor in [0, 1] or ≤ h.
  double Dc = 0.0, DS = 0.0;
  if (zeta_ < 1.0) {
    const double wd = omega_ * std::sqrt((1.0 - zeta_) * (1.0 + zeta_));
    const double decay = std::exp(-sigma * h);
    const double S = wd * h > 1e-8 ? std::sin(wd * h) / wd : h * (1.0 - wd * wd * h * h / 6.0);
    Dc = decay * std::cos(wd * h);
    DS = decay * S;
  } else if (zeta_ == 1.0) {
    const double decay = std::exp(-sigma * h);
    Dc = decay;
    DS = decay * h;
  } else {
    const double root = std::sqrt(zeta_ - 1.0) * std::sqrt(zeta_ + 1.0);  // √(ζ²−1), no overflow
    const double mu = omega_ * root;
    const double slow = std::exp(-h * (omega_ / (zeta_ + root)));
    const double two_mu_h = 2.0 * mu * h;
    Dc = 0.5 * slow * (1.0 + std::exp(-two_mu_h));
    DS = two_mu_h > 1e-300 ? -slow * std::expm1(-two_mu_h) / (2.0 * mu) : slow * h;
  }
  const double e0 = s.q - a, edot0 = s.qdot - b;
  ModalState out;
  out.q = a + b * h + (Dc + sigma * DS) * e0 + DS * edot0;
  out.qdot = b + (-w2 * DS) * e0 + (Dc - sigma * DS) * edot0;
  return out;
}

}  // namespace ff::modal
