// FMU states under attack, through the C API of the packed FMUs: every
// corrupted byte, trailing bytes, a forged state word, bool, time or
// parameter (with a valid CRC) is refused, and a refused fmi2SetFMUstate
// leaves the instance exactly as it was (its serialized state compared byte
// for byte). Also NaN communication points and the sticky Fatal state.
#include "fmu_testing.hpp"
#include "state_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

using ff::master::FmuCallError;
using ff::master::FmuInstance;
using ff::master::ImportedFmu;

namespace {

const ImportedFmu& oscillator() {
  static const ImportedFmu fmu(ff::testing::fmu_path("Oscillator"));
  return fmu;
}

void start(FmuInstance& inst, int steps, double h = 0.01) {
  ff::testing::initialize(inst);
  for (int i = 0; i < steps; ++i) inst.do_step(i * h, h);
}

std::vector<char> snapshot(FmuInstance& inst) {
  fmi2FMUstate s = inst.get_state();
  auto bytes = inst.serialize_state(s);
  inst.free_state(s);
  return bytes;
}

// The state with its sections edited and a valid checksum again.
using Edit = std::function<void(std::vector<std::vector<char>>&)>;
std::vector<char> forge(const FmuInstance& inst, const std::vector<char>& bytes, const Edit& edit) {
  const std::string& guid = inst.fmu().description().guid;
  auto sections = ff::fmi::unframe_state(bytes, guid, 3);
  edit(sections);
  return ff::fmi::frame_state(guid, sections);
}

template <class T>
void poke(std::vector<char>& section, std::size_t offset, T value) {
  ASSERT_LE(offset + sizeof(T), section.size());
  std::memcpy(section.data() + offset, &value, sizeof(T));
}

// Layer section: u32 state | f64 start | f64 time | u8 stop defined | f64 stop | f64 h0 | u8 stale
constexpr std::size_t kWord = 0, kTime = 12, kStale = 37;

// Deserialization and restore of `bytes` both refused, the instance unchanged.
void expect_refused(FmuInstance& inst, const std::vector<char>& bytes, const std::string& message,
                    ff::testing::LogCapture& log) {
  const auto before = snapshot(inst);
  log.clear();
  EXPECT_THROW(inst.deserialize_state(bytes), FmuCallError);
  EXPECT_TRUE(log.contains(message)) << "expected '" << message << "'";
  EXPECT_EQ(snapshot(inst), before);
}

}  // namespace

TEST(FmuStateIntegrity, EveryFlippedByteIsRefused) {
  ff::testing::LogCapture log;
  FmuInstance inst(oscillator(), "flip", log.sink());
  start(inst, 20);
  const auto good = snapshot(inst);
  int accepted = 0;
  for (std::size_t i = 0; i < good.size(); ++i) {
    auto bad = good;
    bad[i] = static_cast<char>(bad[i] ^ 0x5a);
    const fmi2Byte* data = bad.data();
    fmi2FMUstate s = nullptr;
    if (inst.api().fmi2DeSerializeFMUstate(inst.component(), data, bad.size(), &s) == fmi2OK) {
      ++accepted;
      inst.free_state(s);
    }
  }
  std::printf("[measured] %zu single-byte corruptions of a %zu-byte state: %d accepted\n",
              good.size(), good.size(), accepted);
  EXPECT_EQ(accepted, 0);
  EXPECT_EQ(snapshot(inst), good);
}

TEST(FmuStateIntegrity, TrailingBytesAndForgedFieldsAreRefused) {
  ff::testing::LogCapture log;
  FmuInstance inst(oscillator(), "forged", log.sink());
  start(inst, 10);
  const auto good = snapshot(inst);
  auto trailing = good;
  trailing.push_back('\0');
  expect_refused(inst, trailing, "payload bytes", log);
  for (std::uint32_t word : {0u, 0xFFu, 0x80u, 0x3u}) {
    expect_refused(inst, forge(inst, good, [&](auto& s) { poke(s[0], kWord, word); }),
                   "invalid state-machine word", log);
  }
  expect_refused(inst, forge(inst, good, [](auto& s) { poke<std::uint8_t>(s[0], kStale, 2); }),
                 "neither 0 nor 1", log);
  expect_refused(
      inst,
      forge(inst, good,
            [](auto& s) { poke(s[0], kTime, std::numeric_limits<double>::quiet_NaN()); }),
      "invalid time", log);
  // Variables: m (first registered, min 0) negative; the layer section grown.
  expect_refused(inst, forge(inst, good, [](auto& s) { poke(s[1], 8, -1.0); }),
                 "'m' = -1 is below its minimum", log);
  expect_refused(inst, forge(inst, good, [](auto& s) { s[0].push_back('\0'); }),
                 "layer section has 1 trailing bytes", log);
  // The good state still restores.
  fmi2FMUstate s = inst.deserialize_state(good);
  inst.set_state(s);
  inst.free_state(s);
  EXPECT_EQ(snapshot(inst), good);
}

TEST(FmuStateIntegrity, RefusedModelPartLeavesFlowUntouched) {
  // Flow with model = coefficients and a state claiming a CFD solution:
  // before the fix fmi2SetFMUstate called through a null solver (SIGSEGV).
  const ImportedFmu flow(ff::testing::fmu_path("Flow"));
  ff::testing::LogCapture log;
  FmuInstance inst(flow, "flow", log.sink());
  inst.set_real("v_B[1]", 800.0);
  start(inst, 5, 1e-3);
  const auto saved = snapshot(inst);
  inst.set_real("v_B[1]", 700.0);
  inst.do_step(5e-3, 1e-3);
  const auto before = snapshot(inst);
  const auto bad = forge(inst, saved, [](auto& s) {
    auto& m = s[2];  // i32 steps | u64 n | n f64 | u8 has_cfd [| u64 size, bytes]
    std::uint64_t n = 0;
    std::memcpy(&n, m.data() + 4, sizeof n);
    const std::size_t flag = 4 + 8 + 8 * n;
    ASSERT_EQ(m.size(), flag + 1);
    m[flag] = 1;
    const std::uint64_t size = 16;
    m.resize(m.size() + 8 + size, '\x11');
    std::memcpy(m.data() + flag + 1, &size, sizeof size);
  });
  fmi2FMUstate s = inst.deserialize_state(bad);  // well formed: the model refuses it
  log.clear();
  EXPECT_THROW(inst.set_state(s), FmuCallError);
  EXPECT_TRUE(log.contains("CFD data do not fit model = 1"));
  inst.free_state(s);
  EXPECT_EQ(snapshot(inst), before) << "a refused fmi2SetFMUstate changed the instance";
  EXPECT_EQ(inst.do_step(6e-3, 1e-3), fmi2OK);
}

TEST(FmuStateIntegrity, NanOrInfiniteCommunicationPointIsRefused) {
  ff::testing::LogCapture log;
  FmuInstance inst(oscillator(), "nan", log.sink());
  start(inst, 3);
  const auto api = inst.api();
  for (double t :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    log.clear();
    EXPECT_EQ(api.fmi2DoStep(inst.component(), t, 0.01, fmi2True), fmi2Error);
    EXPECT_TRUE(log.contains("is not finite"));
  }
  // Still at t = 0.03: an earlier time is refused, the right one works.
  EXPECT_EQ(api.fmi2DoStep(inst.component(), 0.0, 0.01, fmi2True), fmi2Error);
  EXPECT_EQ(api.fmi2DoStep(inst.component(), 0.03, 0.01, fmi2True), fmi2OK);
  EXPECT_EQ(api.fmi2DoStep(inst.component(), 0.04, 1e308, fmi2True), fmi2Error);
}

TEST(FmuStateIntegrity, FatalIsSticky) {
  const ImportedFmu fatal(ff::testing::fmu_path("Fatal"));
  ff::testing::LogCapture log;
  FmuInstance inst(fatal, "fatal", log.sink());
  const auto api = inst.api();
  fmi2Component c = inst.component();
  const fmi2ValueReference vr_throw = inst.vr("throw_unknown"), vr_u = inst.vr("u");
  const fmi2Boolean on = fmi2True;
  ASSERT_EQ(api.fmi2SetBoolean(c, &vr_throw, 1, &on), fmi2OK);
  ff::testing::initialize(inst);
  EXPECT_EQ(api.fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2Fatal);
  // Every later call but fmi2FreeInstance: fmi2Error (or fmi2Fatal), never fmi2OK.
  double u = 1.0;
  fmi2FMUstate s = nullptr;
  const fmi2Status after[] = {api.fmi2DoStep(c, 0.0, 0.1, fmi2True),
                              api.fmi2GetReal(c, &vr_u, 1, &u),
                              api.fmi2SetReal(c, &vr_u, 1, &u),
                              api.fmi2Reset(c),
                              api.fmi2GetFMUstate(c, &s),
                              api.fmi2Terminate(c),
                              api.fmi2SetDebugLogging(c, fmi2False, 0, nullptr)};
  for (fmi2Status st : after) EXPECT_TRUE(st == fmi2Error || st == fmi2Fatal) << st;
  EXPECT_TRUE(log.contains("the instance is Fatal"));
}

TEST(SetRealBounds, ParameterOrInputOutsideItsRangeIsRefusedNamingTheBound) {
  ff::testing::LogCapture log;
  FmuInstance inst(oscillator(), "bounds", log.sink());
  const auto api = inst.api();
  const fmi2ValueReference vr_m = inst.vr("m"), vr_f = inst.vr("F");
  const double negative = -2.0, nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(api.fmi2SetReal(inst.component(), &vr_m, 1, &negative), fmi2Error);
  EXPECT_TRUE(log.contains("'m' = -2 is below its minimum 0"));
  EXPECT_EQ(api.fmi2SetReal(inst.component(), &vr_f, 1, &nan), fmi2Error);
  EXPECT_TRUE(log.contains("'F' = nan is not finite"));
  inst.setup_experiment(0.0);
  inst.enter_initialization_mode();
  EXPECT_EQ(inst.get_real("m"), std::get<double>(oscillator().variable("m").start))
      << "a refused value was stored";
  // Modal's damping ratios (min 0) and RigidBody's rtol (max 1) likewise.
  const ImportedFmu rb(ff::testing::fmu_path("RigidBody"));
  FmuInstance body(rb, "rb", log.sink());
  const fmi2ValueReference vr_rtol = body.vr("rtol");
  const double two = 2.0;
  EXPECT_EQ(rb.api().fmi2SetReal(body.component(), &vr_rtol, 1, &two), fmi2Error);
  EXPECT_TRUE(log.contains("'rtol' = 2 is above its maximum 1"));
  const ImportedFmu modal(ff::testing::fmu_path("Modal"));
  FmuInstance m(modal, "modal", log.sink());
  const fmi2ValueReference vr_z = m.vr("damping_ratio[3]");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(modal.api().fmi2SetReal(m.component(), &vr_z, 1, &inf), fmi2Error);
  EXPECT_TRUE(log.contains("'damping_ratio[3]' = inf is not finite"));
}
