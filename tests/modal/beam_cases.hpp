// Beams built in code for the validation tests.
#pragma once

#include <flexflight/modal/beam_description.hpp>

#include <cmath>
#include <numbers>

namespace ff::modal::test {

// A uniform beam of length L with the same section everywhere.
inline BeamDescription uniform_beam(double L, const Section& s, std::size_t elements,
                                    BeamTheory theory) {
  BeamDescription d;
  d.title = "uniform beam";
  d.theory = theory;
  d.elements = elements;
  d.stations = {Station{0.0, s, 0}, Station{L, s, 0}};
  return d;
}

// A solid circular steel section of radius r: E 200 GPa, ν 0.3, ρ 7850;
// Cowper's shear coefficient of a circle, κ = 6(1 + ν)/(7 + 6ν).
struct SolidRod {
  double r = 0.0;
  double E = 200e9, nu = 0.3, rho = 7850;
  double G() const { return E / (2 * (1 + nu)); }
  double kappa() const { return 6 * (1 + nu) / (7 + 6 * nu); }
  double A() const { return std::numbers::pi * r * r; }
  double I() const { return std::numbers::pi * r * r * r * r / 4; }
  // Timoshenko: shear and rotary inertia; classic Euler-Bernoulli: neither.
  Section section(bool timoshenko) const {
    Section s;
    s.EA = E * A();
    s.GJ = G() * 2 * I();
    s.EIy = s.EIz = E * I();
    s.kGAy = s.kGAz = kappa() * G() * A();
    s.m = rho * A();
    s.ip = rho * 2 * I();
    s.iy = s.iz = timoshenko ? rho * I() : 0.0;
    return s;
  }
};

}  // namespace ff::modal::test
