#include <flexflight/atmosphere/isa1976.hpp>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ff::atmosphere {

namespace {

struct Layer {
  double H_base;  // geopotential [m']
  double lapse;   // dT_M/dH [K/m']
};
// The standard's Table 4: base geopotential heights and molecular-scale
// temperature gradients of the seven layers up to 84.852 km' (86 km).
constexpr std::array<Layer, 7> layers{{{0.0, -6.5e-3},
                                       {11000.0, 0.0},
                                       {20000.0, 1.0e-3},
                                       {32000.0, 2.8e-3},
                                       {47000.0, 0.0},
                                       {51000.0, -2.8e-3},
                                       {71000.0, -2.0e-3}}};

// The standard's Table 8: M/M0 from 80 to 86 km geometric, every 0.5 km
// (T = T_M M/M0; 1 below 80 km).
constexpr std::array<double, 13> mol_weight_ratio{1.000000, 0.999996, 0.999989, 0.999971, 0.999941,
                                                  0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                                  0.999694, 0.999641, 0.999579};

constexpr double g0_M0_over_R = Isa1976::g0 * Isa1976::M0 / Isa1976::R_star;

// Pressure at a height delta_H above a layer's base (T_M, p) with gradient L.
double layer_pressure(double T_M_base, double p_base, double L, double delta_H) {
  if (L == 0.0) return p_base * std::exp(-g0_M0_over_R * delta_H / T_M_base);
  return p_base * std::pow(T_M_base / (T_M_base + L * delta_H), g0_M0_over_R / L);
}

double ratio_m_m0(double z) {
  if (z <= 80000.0) return 1.0;
  const double u = (z - 80000.0) / 500.0;
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(u), mol_weight_ratio.size() - 2);
  const double f = u - static_cast<double>(i);
  return mol_weight_ratio[i] + f * (mol_weight_ratio[i + 1] - mol_weight_ratio[i]);
}

}  // namespace

Isa1976::Isa1976() {
  bases_[0] = {T0, p0};
  for (std::size_t i = 1; i < layers.size(); ++i) {
    const double delta_H = layers[i].H_base - layers[i - 1].H_base;
    const double L = layers[i - 1].lapse;
    bases_[i] = {bases_[i - 1].T_M + L * delta_H,
                 layer_pressure(bases_[i - 1].T_M, bases_[i - 1].p, L, delta_H)};
  }
}

double Isa1976::geopotential(double z) { return r0 * z / (r0 + z); }

double Isa1976::sutherland_viscosity(double temperature) {
  return sutherland_beta * std::pow(temperature, 1.5) / (temperature + sutherland_S);
}

AtmosphereState Isa1976::at(double z) const {
  if (!(z >= min_altitude && z <= max_altitude))
    throw std::out_of_range("ISA 1976: altitude " + std::to_string(z) +
                            " m is outside the standard's range [-5000, 86000] m");
  const double H = geopotential(z);
  std::size_t i = layers.size() - 1;
  while (i > 0 && H < layers[i].H_base) --i;
  const double delta_H = H - layers[i].H_base;
  const double T_M = bases_[i].T_M + layers[i].lapse * delta_H;
  const double p = layer_pressure(bases_[i].T_M, bases_[i].p, layers[i].lapse, delta_H);
  AtmosphereState s;
  s.geopotential_height = H;
  s.temperature = T_M * ratio_m_m0(z);
  s.pressure = p;
  s.density = p * M0 / (R_star * T_M);
  s.speed_of_sound = std::sqrt(gamma * R_star * T_M / M0);
  s.viscosity = sutherland_viscosity(s.temperature);
  return s;
}

}  // namespace ff::atmosphere
