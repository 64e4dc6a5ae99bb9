// Building and initializing systems: unit conversion and linear
// transformation on connections, parameter bindings, initialization fixed
// point (iterations counted against the chain depth and a loop's closed
// form), discrete links, .ssp archives, FMU state snapshots.
#include "master_test_support.hpp"

#include <flexflight/master/simulation.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace fs = std::filesystem;
namespace tst = ff::testing;
namespace master = ff::master;
namespace ssp = ff::ssp;
using ff::testing::component_xml;
using ff::testing::connection_xml;

namespace {

struct Folder {
  master::TemporaryDirectory dir{"ff-test-system"};
  Folder() {
    for (const char* name : {"Gain", "Mass"})
      fs::create_symlink(tst::fmu_path(name), dir.path() / (std::string(name) + ".fmu"));
  }
  fs::path write(const std::string& body, const std::string& after = "") const {
    fs::path f = dir.path() / "system.ssd";
    tst::write_file(f, tst::ssd_text("sys", body, after));
    return f;
  }
};

std::string elements(const std::string& xml) {
  return "    <ssd:Elements>\n" + xml + "    </ssd:Elements>\n";
}
std::string connections(const std::string& xml) {
  return "    <ssd:Connections>\n" + xml + "    </ssd:Connections>\n";
}

master::InitReport initialize(master::CoupledSystem& sys) {
  master::InitOptions io;
  io.start_time = 0.0;
  io.stop_time = 1.0;
  return master::initialize(sys, io);
}

double output(master::CoupledSystem& sys, const std::string& comp, const std::string& var) {
  return sys.component(sys.index(comp)).instance().get_real(var);
}

TEST(Initialization, ChainSettlesInDepthPlusOneIterations) {
  Folder f;
  const fs::path ssd =
      f.write(elements(component_xml("a", "Gain.fmu", {}) + component_xml("b", "Gain.fmu", {}) +
                       component_xml("c", "Gain.fmu", {})) +
              connections(connection_xml("b.y", "a.u") + connection_xml("c.y", "b.u")));
  master::BuildOptions bo;
  bo.settings = {"a.k=2", "b.k=2", "c.b=1"};
  master::CoupledSystem sys = master::build_system(ssp::read_ssd(ssd), bo);
  const master::InitReport r = initialize(sys);
  std::printf("chain of 3: %d iterations, residual %.1e\n", r.iterations, r.residual);
  EXPECT_EQ(r.iterations, 3);  // two links deep, one pass to confirm
  EXPECT_DOUBLE_EQ(output(sys, "a", "y"), 4.0);
}

TEST(Initialization, AlgebraicLoopConvergesToItsFixedPoint) {
  Folder f;
  const fs::path ssd =
      f.write(elements(component_xml("a", "Gain.fmu", {}) + component_xml("b", "Gain.fmu", {})) +
              connections(connection_xml("a.y", "b.u") + connection_xml("b.y", "a.u")));
  master::BuildOptions bo;
  bo.settings = {"a.k=0.5", "b.k=0.5", "a.b=1"};
  master::CoupledSystem sys = master::build_system(ssp::read_ssd(ssd), bo);
  const master::InitReport r = initialize(sys);
  // a.y = 0.5 b.y + 1, b.y = 0.5 a.y  =>  a.y = 4/3; each pass halves the change.
  std::printf("loop of gain 0.25: %d iterations, residual %.1e\n", r.iterations, r.residual);
  EXPECT_NEAR(output(sys, "a", "y"), 4.0 / 3.0, 1e-9);
  EXPECT_GT(r.iterations, 25);
  EXPECT_LT(r.iterations, 45);
}

TEST(Initialization, DivergingLoopIsReported) {
  Folder f;
  const fs::path ssd =
      f.write(elements(component_xml("a", "Gain.fmu", {}) + component_xml("b", "Gain.fmu", {})) +
              connections(connection_xml("a.y", "b.u") + connection_xml("b.y", "a.u")));
  master::BuildOptions bo;
  bo.settings = {"a.k=2", "b.k=1", "a.b=1"};
  master::CoupledSystem sys = master::build_system(ssp::read_ssd(ssd), bo);
  master::InitOptions io;
  io.max_iterations = 20;
  try {
    master::initialize(sys, io);
    FAIL() << "a loop of gain 2 must not settle";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("did not settle in 20"), std::string::npos) << e.what();
  }
}

TEST(Connections, UnitConversionThenLinearTransformation) {
  Folder f;
  // Mass.x [m] -> Gain.u [mm]: u = 2 * (1000 x) + 3 (SSP: convert, then transform).
  const fs::path ssd =
      f.write(elements(component_xml("m", "Mass.fmu", {"x:output:Real:m"}) +
                       component_xml("g", "Gain.fmu", {"u:input:Real:mm"})) +
                  connections(connection_xml(
                      "m.x", "g.u", "<ssc:LinearTransformation factor=\"2\" offset=\"3\"/>")),
              "  <ssd:Units>\n    <ssc:Unit name=\"m\"><ssc:BaseUnit m=\"1\"/></ssc:Unit>\n"
              "    <ssc:Unit name=\"mm\"><ssc:BaseUnit m=\"1\" factor=\"0.001\"/></ssc:Unit>\n"
              "  </ssd:Units>\n");
  EXPECT_EQ(tst::xmllint_errors(ssd, tst::ssp1_schema("SystemStructureDescription.xsd")), "");
  master::BuildOptions bo;
  bo.settings = {"m.x0=1.5"};
  master::CoupledSystem sys = master::build_system(ssp::read_ssd(ssd), bo);
  ASSERT_EQ(sys.real_links.size(), 1u);
  EXPECT_DOUBLE_EQ(sys.real_links[0].factor, 2000.0);
  EXPECT_DOUBLE_EQ(sys.real_links[0].offset, 3.0);
  initialize(sys);
  EXPECT_DOUBLE_EQ(output(sys, "g", "y"), 3003.0);
}

TEST(Connections, SuppressUnitConversionKeepsOnlyTheTransformation) {
  Folder f;
  const fs::path ssd =
      f.write(elements(component_xml("m", "Mass.fmu", {}) + component_xml("g", "Gain.fmu", {})) +
              connections(connection_xml("m.v", "g.u", "", "suppressUnitConversion=\"true\"")));
  master::CoupledSystem sys = master::build_system(ssp::read_ssd(ssd));
  EXPECT_DOUBLE_EQ(sys.real_links[0].factor, 1.0);
}

TEST(Connections, IntegerLinksPropagateThroughAChain) {
  Folder f;
  const fs::path ssd =
      f.write(elements(component_xml("a", "Gain.fmu", {}) + component_xml("b", "Gain.fmu", {})) +
              connections(connection_xml(
                  "a.n_out", "b.n_in",
                  "<ssc:IntegerMappingTransformation><ssc:MapEntry source=\"1\" target=\"10\"/>"
                  "</ssc:IntegerMappingTransformation>")));
  EXPECT_EQ(tst::xmllint_errors(ssd, tst::ssp1_schema("SystemStructureDescription.xsd")), "");
  master::CoupledSystem sys = master::build_system(ssp::read_ssd(ssd));
  initialize(sys);
  // a.n_out = 0 + 1 = 1, mapped to 10, b.n_out = 11.
  EXPECT_EQ(sys.component(1).instance().get_integer(sys.component(1).instance().vr("n_out")), 11);
}

TEST(Capabilities, ExtrapolationFallsBackWhereAnFmuCannotInterpolate) {
  Folder f;
  // Gain: canInterpolateInputs=false, maxOutputDerivativeOrder=0.
  const fs::path ssd =
      f.write(elements(component_xml("m", "Mass.fmu", {}) + component_xml("g", "Gain.fmu", {})) +
              connections(connection_xml("m.x", "g.u", "", "suppressUnitConversion=\"true\"") +
                          connection_xml("g.y", "m.x_in", "", "suppressUnitConversion=\"true\"")));
  master::BuildOptions bo;
  bo.settings = {"m.x0=1", "g.k=0.5"};
  master::CoupledSystem sys = master::build_system(ssp::read_ssd(ssd), bo);
  initialize(sys);
  master::JacobiCoupling jacobi({1});
  const std::vector<std::string> notes = jacobi.prepare(sys);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_EQ(notes[0],
            "component 'g' cannot interpolate inputs (canInterpolateInputs=false): its "
            "inputs are held constant over each step (order 0)");
  EXPECT_NE(notes[1].find("'g' has maxOutputDerivativeOrder=0: its output derivatives are "
                          "backward differences"),
            std::string::npos);
  for (int k = 0; k < 3; ++k) jacobi.step(sys, 0.1 * k, 0.1);
  // m's input derivative is g.y's backward difference over the last step.
  master::Component& g = sys.component(1);
  master::Component& m = sys.component(0);
  EXPECT_NEAR(g.out_der[0], (g.out[0] - g.out_prev[0]) / 0.1, 1e-12);
  EXPECT_NE(m.in_der[0], 0.0);
}

TEST(Parameters, SsvBindingsWithUnitsAndInlineSets) {
  Folder f;
  const fs::path src(FF_TEST_SYSTEMS);
  fs::copy_file(src / "two_masses.ssd", f.dir.path() / "two_masses.ssd");
  fs::copy_file(src / "two_masses.ssv", f.dir.path() / "two_masses.ssv");
  const ssp::SystemStructure s = ssp::read_ssd(f.dir.path() / "two_masses.ssd");
  EXPECT_EQ(s.experiment.step_size, 0.01);
  EXPECT_EQ(s.experiment.algorithm, "gauss-seidel");
  EXPECT_EQ(s.experiment.extrapolation_order, 1);
  EXPECT_EQ(s.experiment.stop_time, 5.0);
  master::CoupledSystem sys = master::build_system(s);
  initialize(sys);
  // m2.kc = 500 mN/m in the .ssv.
  EXPECT_DOUBLE_EQ(output(sys, "m2", "kc"), 0.5);
  EXPECT_DOUBLE_EQ(output(sys, "m1", "x0"), 1.0);
  EXPECT_DOUBLE_EQ(output(sys, "m2", "x0"), 0.0);
}

TEST(Archives, SspPackageRunsLikeTheFolder) {
  Folder f;
  const fs::path src(FF_TEST_SYSTEMS);
  const fs::path ssp_file = f.dir.path() / "two_masses.ssp";
  tst::make_zip(ssp_file, {{"SystemStructure.ssd", src / "two_masses.ssd"},
                           {"two_masses.ssv", src / "two_masses.ssv"},
                           {"Mass.fmu", tst::fmu_path("Mass")}});
  const tst::CommandResult r = tst::run_flexflight(
      {"run", ssp_file.string(), "--stop", "1", "-o", (f.dir.path() / "ssp.csv").string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const tst::Csv csv = tst::read_csv(f.dir.path() / "ssp.csv");
  EXPECT_EQ(csv.rows.size(), 101u);  // step 0.01 from the .ssd's annotation
  EXPECT_NEAR(csv.rows.back()[csv.column("m1.x")], 0.5 * (std::cos(1.0) + std::cos(std::sqrt(2.0))),
              1e-5);
}

TEST(Snapshot, RestoreRepeatsAStepBitForBit) {
  Folder f;
  const fs::path src(FF_TEST_SYSTEMS);
  fs::copy_file(src / "two_masses.ssd", f.dir.path() / "two_masses.ssd");
  fs::copy_file(src / "two_masses.ssv", f.dir.path() / "two_masses.ssv");
  master::CoupledSystem sys = master::build_system(ssp::read_ssd(f.dir.path() / "two_masses.ssd"));
  initialize(sys);
  master::GaussSeidelCoupling gs({1});
  gs.prepare(sys);
  gs.step(sys, 0.0, 0.1);
  master::SystemSnapshot snap(sys);
  gs.step(sys, 0.1, 0.1);
  const std::vector<double> first = sys.component(0).out;
  snap.restore();
  gs.step(sys, 0.1, 0.1);
  EXPECT_EQ(sys.component(0).out, first);
}

TEST(Snapshot, OutlivingItsSystemFailsCleanly) {
  Folder f;
  const fs::path src(FF_TEST_SYSTEMS);
  fs::copy_file(src / "two_masses.ssd", f.dir.path() / "two_masses.ssd");
  fs::copy_file(src / "two_masses.ssv", f.dir.path() / "two_masses.ssv");
  std::unique_ptr<master::SystemSnapshot> snap;
  std::unique_ptr<master::SystemSnapshot> moved_snap;
  {
    master::CoupledSystem sys =
        master::build_system(ssp::read_ssd(f.dir.path() / "two_masses.ssd"));
    initialize(sys);
    snap = std::make_unique<master::SystemSnapshot>(sys);
    // A snapshot of a system that is then moved stays valid: it holds the components.
    master::CoupledSystem moved = std::move(sys);
    moved_snap = std::make_unique<master::SystemSnapshot>(moved);
    master::GaussSeidelCoupling gs({1});
    gs.prepare(moved);
    gs.step(moved, 0.0, 0.1);
    const std::vector<double> after_step = moved.component(0).out;
    snap->restore();
    EXPECT_NE(moved.component(0).out, after_step);
    gs.step(moved, 0.0, 0.1);
    EXPECT_EQ(moved.component(0).out, after_step);
  }  // the system (and its FMU instances, which free the snapshots' states) is gone
  try {
    snap->restore();
    FAIL() << "restore() of a snapshot whose system is gone did not throw";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("no longer exists"), std::string::npos) << e.what();
  }
  EXPECT_THROW(moved_snap->save(), std::logic_error);
  snap.reset();  // must not touch the freed FMUs
  moved_snap.reset();
}

}  // namespace
