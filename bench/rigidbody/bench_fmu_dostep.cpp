// The same doStep through the packed RigidBody.fmu's C API (unzipped and
// dlopened once), export layer included.
#include <flexflight/master/fmu_instance.hpp>

#include <benchmark/benchmark.h>

#include <string>

namespace {

using ff::master::FmuInstance;
using ff::master::ImportedFmu;

const ImportedFmu& rigidbody() {
  static const ImportedFmu fmu(FF_RIGIDBODY_FMU);
  return fmu;
}

void BM_FmuDoStep(benchmark::State& bench, int method) {
  FmuInstance inst(rigidbody(), "bench", [](auto&&...) {});
  inst.set_integer(inst.vr("method"), method);
  inst.set_real("mass", 1.0);
  inst.set_real("Ixx", 2e-4);
  inst.set_real("Iyy", 2e-3);
  inst.set_real("Izz", 2e-3);
  const double v0[3] = {1000.0, 0.0, -10.0}, w0[3] = {2500.0, 1.0, -0.5};
  const double f[3] = {-300.0, 2.0, -4.0}, m[3] = {-1e-3, 0.05, -0.02};
  for (int i = 0; i < 3; ++i) {
    const std::string k = "[" + std::to_string(i + 1) + "]";
    inst.set_real("v_I0" + k, v0[i]);
    inst.set_real("omega_B0" + k, w0[i]);
    inst.set_real("F_B" + k, f[i]);
    inst.set_real("M_B" + k, m[i]);
  }
  inst.set_real("euler0[2]", 0.01);
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  inst.exit_initialization_mode();
  double t = 0.0;
  const double h = 1e-5;
  for (auto _ : bench) {
    inst.do_step(t, h);
    t += h;
  }
}
BENCHMARK_CAPTURE(BM_FmuDoStep, Dopri5, 4);
BENCHMARK_CAPTURE(BM_FmuDoStep, Erk, 3);
BENCHMARK_CAPTURE(BM_FmuDoStep, Adams, 1);
BENCHMARK_CAPTURE(BM_FmuDoStep, Bdf, 2);

}  // namespace
