// The FMI 2.0 co-simulation state machine of the export layer, through the C
// API of the unzipped Oscillator.fmu: every legal call sequence succeeds,
// every illegal one returns fmi2Error (never a crash) and leaves the instance
// usable.
#include "fmu_testing.hpp"

#include <gtest/gtest.h>

#include <cstdarg>
#include <functional>
#include <limits>

using ff::master::ImportedFmu;

namespace {

const ImportedFmu& fmu() {
  static const ImportedFmu f(ff::testing::fmu_path("Oscillator"));
  return f;
}

std::vector<std::string> g_messages;  // this test's logger; single-threaded test

void record(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String message, ...) {
  va_list args;
  va_start(args, message);
  char buf[1024];
  std::vsnprintf(buf, sizeof buf, message, args);
  va_end(args);
  g_messages.emplace_back(buf);
}

struct Ctx {
  const ff::master::Fmi2Api& api = fmu().api();
  fmi2Component c = nullptr;
  fmi2FMUstate state = nullptr;
  fmi2ValueReference vr(const char* name) const { return fmu().variable(name).value_reference; }
};

using Op = std::function<fmi2Status(Ctx&)>;

fmi2CallbackFunctions callbacks() {
  fmi2CallbackFunctions cb{};
  cb.logger = record;
  return cb;
}

// Common operations.
const Op setup = [](Ctx& x) {
  return x.api.fmi2SetupExperiment(x.c, fmi2False, 0, 0.0, fmi2True, 1.0);
};
const Op enter = [](Ctx& x) { return x.api.fmi2EnterInitializationMode(x.c); };
const Op exit_ = [](Ctx& x) { return x.api.fmi2ExitInitializationMode(x.c); };
const Op step0 = [](Ctx& x) { return x.api.fmi2DoStep(x.c, 0.0, 0.1, fmi2True); };
const Op step1 = [](Ctx& x) { return x.api.fmi2DoStep(x.c, 0.1, 0.1, fmi2True); };
const Op term = [](Ctx& x) { return x.api.fmi2Terminate(x.c); };
const Op reset = [](Ctx& x) { return x.api.fmi2Reset(x.c); };
Op get_real(const char* name) {
  return [name](Ctx& x) {
    const auto vr = x.vr(name);
    double v = 0;
    return x.api.fmi2GetReal(x.c, &vr, 1, &v);
  };
}
Op set_real(const char* name, double value) {
  return [name, value](Ctx& x) {
    const auto vr = x.vr(name);
    return x.api.fmi2SetReal(x.c, &vr, 1, &value);
  };
}
const Op get_state = [](Ctx& x) { return x.api.fmi2GetFMUstate(x.c, &x.state); };
const Op set_state = [](Ctx& x) { return x.api.fmi2SetFMUstate(x.c, x.state); };

struct Sequence {
  const char* name;
  std::vector<Op> ops;
  bool last_is_illegal;
  const char* message;  // expected in the log for an illegal call
};

std::vector<Sequence> sequences() {
  return {
      {"full run", {setup, enter, exit_, step0, step1, term}, false, ""},
      {"no setupExperiment", {enter, exit_, step0}, false, ""},
      {"parameters, inputs and outputs in their states",
       {set_real("k", 2.0), setup, enter, set_real("F", 1.0), get_real("a"), exit_,
        set_real("F", 0.5), step0, get_real("x")},
       false,
       ""},
      {"tunable parameter after initialization",
       {enter, exit_, set_real("c", 0.1), step0},
       false,
       ""},
      {"reset and run again",
       {setup, enter, exit_, step0, reset, setup, enter, exit_, step0},
       false,
       ""},
      {"values after terminate", {enter, exit_, step0, term, get_real("x"), reset}, false, ""},
      {"state get/set across modes", {get_state, enter, exit_, step0, set_state}, false, ""},
      {"doStep before initialization", {step0}, true, "not allowed in state Instantiated"},
      {"exit without enter", {exit_}, true, "not allowed in state Instantiated"},
      {"setup after enter", {enter, setup}, true, "not allowed in state InitializationMode"},
      {"enter twice", {enter, enter}, true, "not allowed"},
      {"getReal while instantiated", {get_real("x")}, true, "not allowed in state Instantiated"},
      {"set a calculated output", {enter, set_real("x", 3.0)}, true, "cannot be set"},
      {"set a fixed parameter after init",
       {enter, exit_, set_real("k", 3.0)},
       true,
       "cannot be set after initialization"},
      {"doStep after terminate",
       {enter, exit_, term, step0},
       true,
       "not allowed in state Terminated"},
      {"terminate twice", {enter, exit_, term, term}, true, "not allowed in state Terminated"},
      {"terminate while instantiated", {term}, true, "not allowed"},
      {"wrong communication point", {enter, exit_, step1}, true, "differs from the FMU's time"},
      {"zero step",
       {enter, exit_, [](Ctx& x) { return x.api.fmi2DoStep(x.c, 0.0, 0.0, fmi2True); }},
       true,
       "must be > 0"},
      {"step past stopTime",
       {setup, enter, exit_, [](Ctx& x) { return x.api.fmi2DoStep(x.c, 0.0, 2.0, fmi2True); }},
       true,
       "past stopTime"},
      {"stop before start",
       {[](Ctx& x) { return x.api.fmi2SetupExperiment(x.c, fmi2False, 0, 1.0, fmi2True, 0.5); }},
       true,
       "before startTime"},
      {"unknown value reference",
       {enter,
        [](Ctx& x) {
          const fmi2ValueReference vr = 987654;
          double v;
          return x.api.fmi2GetReal(x.c, &vr, 1, &v);
        }},
       true,
       "unknown value reference 987654"},
      {"Real getter on an Integer",
       {enter,
        [](Ctx& x) {
          const auto vr = x.vr("substeps");
          double v;
          return x.api.fmi2GetReal(x.c, &vr, 1, &v);
        }},
       true,
       "is Integer, not Real"},
      {"NULL value array",
       {enter,
        [](Ctx& x) {
          const auto vr = x.vr("x");
          return x.api.fmi2GetReal(x.c, &vr, 1, nullptr);
        }},
       true,
       "NULL"},
      {"NULL string value",
       {[](Ctx& x) {
         const auto vr = x.vr("label");
         const fmi2String s = nullptr;
         return x.api.fmi2SetString(x.c, &vr, 1, &s);
       }},
       true,
       "NULL"},
      {"integer below min",
       {[](Ctx& x) {
         const auto vr = x.vr("substeps");
         const int zero = 0;
         return x.api.fmi2SetInteger(x.c, &vr, 1, &zero);
       }},
       true,
       "out of its range"},
      {"unknown log category",
       {[](Ctx& x) {
         const fmi2String cats[] = {"noSuchCategory"};
         return x.api.fmi2SetDebugLogging(x.c, fmi2True, 1, cats);
       }},
       true,
       "unknown log category"},
      {"NULL FMU state",
       {[](Ctx& x) { return x.api.fmi2SetFMUstate(x.c, nullptr); }},
       true,
       "NULL"},
      {"pending status query",
       {enter, exit_, step0,
        [](Ctx& x) {
          fmi2Status s;
          return x.api.fmi2GetStatus(x.c, fmi2PendingStatus, &s);
        }},
       true,
       "fmi2DoStepStatus only"},
      {"cancel without a step in progress",
       {enter, exit_, [](Ctx& x) { return x.api.fmi2CancelStep(x.c); }},
       true,
       "not allowed"},
      {"input derivative of an output",
       {enter,
        [](Ctx& x) {
          const auto vr = x.vr("x");
          const fmi2Integer order = 1;
          const double d = 1;
          return x.api.fmi2SetRealInputDerivatives(x.c, &vr, 1, &order, &d);
        }},
       true,
       "is not an input"},
      {"parameter below its declared minimum",
       {set_real("m", -1.0)},
       true,
       "'m' = -1 is below its minimum 0"},
      {"input that is not finite",
       {setup, enter, exit_, set_real("F", std::numeric_limits<double>::infinity())},
       true,
       "'F' = inf is not finite"},
      {"bad parameter at exitInitializationMode",  // within the declared range, refused by the
                                                   // model
       {set_real("m", 0.0), enter, exit_},
       true,
       "m must be > 0"},
  };
}

class StateMachine : public ::testing::TestWithParam<std::size_t> {};

TEST_P(StateMachine, Sequence) {
  const Sequence seq = sequences()[GetParam()];
  SCOPED_TRACE(seq.name);
  g_messages.clear();
  Ctx x;
  const auto cb = callbacks();
  const std::string uri = fmu().resource_uri();
  x.c = x.api.fmi2Instantiate("sm", fmi2CoSimulation, fmu().description().guid.c_str(), uri.c_str(),
                              &cb, fmi2False, fmi2False);
  ASSERT_NE(x.c, nullptr);
  for (std::size_t i = 0; i < seq.ops.size(); ++i) {
    const bool last = i + 1 == seq.ops.size();
    const fmi2Status s = seq.ops[i](x);
    if (last && seq.last_is_illegal) {
      EXPECT_EQ(s, fmi2Error) << "call " << i;
      bool found = false;
      for (const auto& m : g_messages) found = found || m.find(seq.message) != std::string::npos;
      EXPECT_TRUE(found) << "no log message containing '" << seq.message << "'";
    } else {
      EXPECT_EQ(s, fmi2OK) << "call " << i;
    }
  }
  // The instance is still usable: a reset and a full run succeed.
  EXPECT_EQ(x.api.fmi2Reset(x.c), fmi2OK);
  EXPECT_EQ(x.api.fmi2EnterInitializationMode(x.c), fmi2OK);
  EXPECT_EQ(x.api.fmi2ExitInitializationMode(x.c), fmi2OK);
  EXPECT_EQ(x.api.fmi2DoStep(x.c, 0.0, 0.1, fmi2True), fmi2OK);
  if (x.state != nullptr) {
    EXPECT_EQ(x.api.fmi2FreeFMUstate(x.c, &x.state), fmi2OK);
  }
  x.api.fmi2FreeInstance(x.c);
}

INSTANTIATE_TEST_SUITE_P(Fmi2, StateMachine, ::testing::Range<std::size_t>(0, sequences().size()));

TEST(StateMachineInstantiate, GuidMismatchIsRefusedWithAMessage) {
  g_messages.clear();
  const auto cb = callbacks();
  const auto& api = fmu().api();
  EXPECT_EQ(api.fmi2Instantiate("bad", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}",
                                "", &cb, fmi2False, fmi2False),
            nullptr);
  ASSERT_FALSE(g_messages.empty());
  EXPECT_NE(g_messages.back().find("does not match"), std::string::npos);
  EXPECT_EQ(api.fmi2Instantiate("me", fmi2ModelExchange, fmu().description().guid.c_str(), "", &cb,
                                fmi2False, fmi2False),
            nullptr);
  EXPECT_EQ(api.fmi2Instantiate("", fmi2CoSimulation, fmu().description().guid.c_str(), "", &cb,
                                fmi2False, fmi2False),
            nullptr);
}

TEST(StateMachineInstantiate, SurvivesNullLoggerAndNullCallbacks) {
  const auto& api = fmu().api();
  fmi2CallbackFunctions no_logger{};
  for (const fmi2CallbackFunctions* cb : {static_cast<const fmi2CallbackFunctions*>(&no_logger),
                                          static_cast<const fmi2CallbackFunctions*>(nullptr)}) {
    fmi2Component c =
        api.fmi2Instantiate("quiet", fmi2CoSimulation, fmu().description().guid.c_str(), nullptr,
                            cb, fmi2False, fmi2True);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(api.fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2Error);  // logged to nobody
    EXPECT_EQ(api.fmi2EnterInitializationMode(c), fmi2OK);
    EXPECT_EQ(api.fmi2ExitInitializationMode(c), fmi2OK);
    EXPECT_EQ(api.fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2OK);
    api.fmi2FreeInstance(c);
  }
  EXPECT_EQ(
      api.fmi2Instantiate("bad", fmi2CoSimulation, "nope", nullptr, nullptr, fmi2False, fmi2False),
      nullptr);
}

TEST(StateMachineInstantiate, NullComponentIsAnErrorEverywhere) {
  const auto& api = fmu().api();
  double v = 0;
  const fmi2ValueReference vr = 1;
  EXPECT_EQ(api.fmi2DoStep(nullptr, 0, 1, fmi2True), fmi2Error);
  EXPECT_EQ(api.fmi2GetReal(nullptr, &vr, 1, &v), fmi2Error);
  EXPECT_EQ(api.fmi2SetupExperiment(nullptr, 0, 0, 0, 0, 0), fmi2Error);
  EXPECT_EQ(api.fmi2Terminate(nullptr), fmi2Error);
  EXPECT_EQ(api.fmi2Reset(nullptr), fmi2Error);
  EXPECT_EQ(api.fmi2GetFMUstate(nullptr, nullptr), fmi2Error);
  api.fmi2FreeInstance(nullptr);  // a no-op
}

TEST(StateMachineLogging, CategoriesAreHonoured) {
  const auto& api = fmu().api();
  const auto cb = callbacks();
  fmi2Component c = api.fmi2Instantiate("log", fmi2CoSimulation, fmu().description().guid.c_str(),
                                        "", &cb, fmi2False, fmi2False);
  ASSERT_NE(c, nullptr);
  g_messages.clear();
  api.fmi2EnterInitializationMode(c);
  EXPECT_TRUE(g_messages.empty());  // logging off: no call trace
  const fmi2String calls[] = {"logCalls"};
  ASSERT_EQ(api.fmi2SetDebugLogging(c, fmi2True, 1, calls), fmi2OK);
  api.fmi2ExitInitializationMode(c);
  ASSERT_FALSE(g_messages.empty());
  EXPECT_EQ(g_messages.back(), "fmi2ExitInitializationMode");
  // Errors are logged unless their category is switched off.
  g_messages.clear();
  const fmi2String errors[] = {"logStatusError"};
  ASSERT_EQ(api.fmi2SetDebugLogging(c, fmi2False, 1, errors), fmi2OK);
  EXPECT_EQ(api.fmi2DoStep(c, 5.0, 0.1, fmi2True), fmi2Error);
  for (const auto& m : g_messages) EXPECT_EQ(m.find("differs"), std::string::npos);
  // All categories off.
  ASSERT_EQ(api.fmi2SetDebugLogging(c, fmi2False, 0, nullptr), fmi2OK);
  g_messages.clear();
  EXPECT_EQ(api.fmi2DoStep(c, 0.0, 0.1, fmi2True), fmi2OK);
  EXPECT_TRUE(g_messages.empty());
  api.fmi2FreeInstance(c);
}

TEST(StateMachineLogging, PercentSignsSurviveTheFormatString) {
  const auto& api = fmu().api();
  const auto cb = callbacks();
  fmi2Component c = api.fmi2Instantiate("pct", fmi2CoSimulation, fmu().description().guid.c_str(),
                                        "", &cb, fmi2False, fmi2False);
  const auto vr = fmu().variable("label").value_reference;
  const fmi2String label = "100%s%n";
  ASSERT_EQ(api.fmi2SetString(c, &vr, 1, &label), fmi2OK);
  g_messages.clear();
  const fmi2ValueReference bad = 424242;
  double v;
  api.fmi2EnterInitializationMode(c);
  EXPECT_EQ(api.fmi2GetReal(c, &bad, 1, &v), fmi2Error);
  ASSERT_FALSE(g_messages.empty());
  api.fmi2FreeInstance(c);
}

}  // namespace
