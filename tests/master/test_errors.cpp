// A table of broken inputs, each run through `flexflight run`: broken .ssd
// and .ssv files, broken FMUs and bad command lines. Each must stop before
// simulating with its own clear message (file, element, connector or
// variable named) and the exit code of its class.
#include "master_test_support.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <regex>
#include <set>

namespace fs = std::filesystem;
namespace tst = ff::testing;
namespace master = ff::master;
using ff::testing::component_xml;
using ff::testing::connection_xml;

namespace {

constexpr int kUsage = 2, kSystem = 3, kFmu = 4, kRunFailed = 5;

std::string elements(const std::string& xml) {
  return "    <ssd:Elements>\n" + xml + "    </ssd:Elements>\n";
}
std::string connections(const std::string& xml) {
  return "    <ssd:Connections>\n" + xml + "    </ssd:Connections>\n";
}
const std::string kGainAndMass =
    component_xml("g", "Gain.fmu", {}) + component_xml("m", "Mass.fmu", {});

// A copy of Gain.fmu, unpacked, changed by `edit`, packed again as `name`.
void broken_gain(const fs::path& dir, const std::string& name,
                 const std::function<void(const fs::path&)>& edit) {
  const fs::path unpacked = dir / (name + ".d");
  master::extract_zip(tst::fmu_path("Gain"), unpacked);
  edit(unpacked);
  tst::zip_folder(unpacked, dir / name);
  fs::remove_all(unpacked);
}

struct Case {
  std::string name;
  std::function<std::vector<std::string>(const fs::path& dir)> setup;  // returns extra arguments
  int exit_code;
  std::vector<std::string> messages;  // substrings (regex) of the output
};

// Writes system.ssd with this System content; returns no extra arguments.
auto ssd(const std::string& body, const std::string& after = "") {
  return [=](const fs::path& dir) {
    tst::write_file(dir / "system.ssd", tst::ssd_text("sys", body, after));
    return std::vector<std::string>{};
  };
}
auto ssd_with_ssv(const std::string& body, const std::string& ssv) {
  return [=](const fs::path& dir) {
    tst::write_file(dir / "system.ssd", tst::ssd_text("sys", body));
    tst::write_file(dir / "p.ssv", ssv);
    return std::vector<std::string>{};
  };
}
auto gain_fmu(const std::function<void(const fs::path&)>& edit) {
  return [=](const fs::path& dir) {
    broken_gain(dir, "Broken.fmu", edit);
    tst::write_file(dir / "system.ssd",
                    tst::ssd_text("sys", elements(component_xml("g", "Broken.fmu", {}))));
    return std::vector<std::string>{};
  };
}
auto args(const std::vector<std::string>& extra) {
  return [=](const fs::path& dir) {
    tst::write_file(dir / "system.ssd", tst::ssd_text("sys", elements(kGainAndMass)));
    return extra;
  };
}

std::string ssv_text(const std::string& parameters) {
  return "<?xml version=\"1.0\"?>\n<ssv:ParameterSet version=\"1.0\" name=\"p\" "
         "xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\">\n"
         "  <ssv:Parameters>\n" +
         parameters + "  </ssv:Parameters>\n</ssv:ParameterSet>\n";
}
std::string binding(const std::string& component, const std::string& source) {
  return component_xml(component, component == "g" ? "Gain.fmu" : "Mass.fmu", {},
                       "        <ssd:ParameterBindings><ssd:ParameterBinding source=\"" + source +
                           "\"/></ssd:ParameterBindings>\n");
}

void replace_in(const fs::path& file, const std::string& pattern, const std::string& with) {
  const std::string text = tst::read_file(file);
  tst::write_file(file, std::regex_replace(text, std::regex(pattern), with,
                                           std::regex_constants::format_first_only));
}

const std::vector<Case>& cases() {
  static const std::vector<Case> table = {
      // .ssd files
      {"MalformedXml",
       ssd(elements(component_xml("g", "Gain.fmu", {})) + "<oops>"),
       kSystem,
       {"system\\.ssd:[0-9]+: malformed XML"}},
      {"MissingSource",
       ssd(elements("      <ssd:Component name=\"g\"/>\n")),
       kSystem,
       {"system\\.ssd:[0-9]+: element Component lacks the required attribute source"}},
      {"UnknownKind",
       ssd(elements(component_xml("g", "Gain.fmu", {"y:outlet"}))),
       kSystem,
       {"Connector 'g\\.y': unknown kind \"outlet\""}},
      {"ConnectorNotInFmu",
       ssd(elements(component_xml("g", "Gain.fmu", {"z:output"}))),
       kSystem,
       {"system\\.ssd:[0-9]+: Connector 'g\\.z' names no variable of FMU 'Gain'"}},
      {"ConnectorKindDiffers",
       ssd(elements(component_xml("g", "Gain.fmu", {"y:input"}))),
       kSystem,
       {"Connector 'g\\.y' is declared kind=\"input\" but the FMU variable is a output"}},
      {"OutputToOutput",
       ssd(elements(kGainAndMass) + connections(connection_xml("m.x", "g.y"))),
       kSystem,
       {"system\\.ssd:[0-9]+: Connection m\\.x -> g\\.y: the end connector g\\.y is an output; a "
        "connection goes from an output to an input"}},
      {"InputToInput",
       ssd(elements(kGainAndMass) + connections(connection_xml("g.u", "m.x_in"))),
       kSystem,
       {"the start connector g\\.u is an input"}},
      {"UnknownElement",
       ssd(elements(kGainAndMass) + connections(connection_xml("zz.y", "m.x_in"))),
       kSystem,
       {"startElement 'zz' is not a component of system 'sys'"}},
      {"UnknownConnector",
       ssd(elements(kGainAndMass) + connections(connection_xml("m.x", "g.nope"))),
       kSystem,
       {"the end connector 'g\\.nope' does not exist"}},
      {"TypeMismatch",
       ssd(elements(kGainAndMass) + connections(connection_xml("g.n_out", "m.x_in"))),
       kSystem,
       {"type mismatch: g\\.n_out is Integer, m\\.x_in is Real"}},
      {"UnitMismatch",
       ssd(elements(kGainAndMass) + connections(connection_xml("m.v", "g.u"))),
       kSystem,
       {"Connection m\\.v -> g\\.u: unit mismatch: 'm/s' \\[m s\\^-1\\] vs 'mm' \\[m\\]"}},
      {"InputTakenTwice",
       ssd(elements(kGainAndMass) +
           connections(connection_xml("m.x", "g.u") +
                       connection_xml("m.v", "g.u", "", "suppressUnitConversion=\"true\""))),
       kSystem,
       {"the input g\\.u is already the end of the connection at line [0-9]+"}},
      {"NestedSystem",
       ssd(elements("      <ssd:System name=\"inner\"/>\n")),
       kSystem,
       {"nested System 'inner' is not supported"}},
      {"NotAnSsd",
       [](const fs::path& dir) {
         tst::write_file(dir / "system.ssd", "<?xml version=\"1.0\"?>\n<fmiModelDescription/>\n");
         return std::vector<std::string>{};
       },
       kSystem,
       {"root element is fmiModelDescription, not SystemStructureDescription"}},
      // .ssv files
      {"SsvMissing",
       ssd(elements(binding("g", "nope.ssv"))),
       kSystem,
       {"ParameterBinding source \"nope\\.ssv\": .*nope\\.ssv: cannot read the file"}},
      {"SsvWrongType",
       ssd_with_ssv(
           elements(binding("g", "p.ssv")),
           ssv_text(
               "    <ssv:Parameter name=\"k\"><ssv:Boolean value=\"true\"/></ssv:Parameter>\n")),
       kSystem,
       {"p\\.ssv:4: Parameter 'k': 'g\\.k' is Real, the value given is Boolean"}},
      {"SsvNotANumber",
       ssd_with_ssv(
           elements(binding("g", "p.ssv")),
           ssv_text("    <ssv:Parameter name=\"k\"><ssv:Real value=\"two\"/></ssv:Parameter>\n")),
       kSystem,
       {"p\\.ssv:4: element Real: value=\"two\" is not a number"}},
      {"SsvUnitMismatch",
       ssd_with_ssv(elements(binding("m", "p.ssv")),
                    ssv_text("    <ssv:Parameter name=\"x0\"><ssv:Real value=\"1\" "
                             "unit=\"s\"/></ssv:Parameter>\n")),
       kSystem,
       {"Parameter 'x0': 'm\\.x0': unit 's' has no BaseUnit definition"}},
      {"SsvValueRejectedAtInitialization",
       ssd_with_ssv(
           elements(binding("m", "p.ssv")),
           // 0 is within m's declared range [0, inf) (-1 is refused by fmi2SetReal now): the
           // model refuses it at initialization.
           ssv_text("    <ssv:Parameter name=\"m\"><ssv:Real value=\"0\"/></ssv:Parameter>\n")),
       kRunFailed,
       {"initialization failed: fmi2ExitInitializationMode of 'm' returned Error \\(FMU: .*m must "
        "be > 0\\)"}},
      {"SsvValueRefused",
       ssd_with_ssv(
           elements(binding("g", "p.ssv")),
           ssv_text("    <ssv:Parameter name=\"y\"><ssv:Real value=\"1\"/></ssv:Parameter>\n")),
       kSystem,
       {"Parameter 'y': 'g\\.y' \\(output, initial calculated\\) has no start value to set"}},
      // FMUs
      {"FmuMissing",
       ssd(elements(component_xml("g", "Nope.fmu", {}))),
       kFmu,
       {"Component 'g': FMU .*Nope\\.fmu does not exist"}},
      {"FmuNotAZip",
       [](const fs::path& dir) {
         tst::write_file(dir / "Junk.fmu", "not a zip");
         tst::write_file(dir / "system.ssd",
                         tst::ssd_text("sys", elements(component_xml("g", "Junk.fmu", {}))));
         return std::vector<std::string>{};
       },
       kFmu,
       {"Component 'g': cannot open archive .*Junk\\.fmu"}},
      {"FmuMissingBinary",
       gain_fmu([](const fs::path& d) { fs::remove(d / "binaries/linux64/Gain.so"); }),
       kFmu,
       {"Component 'g': FMU binary .*binaries/linux64/Gain\\.so does not exist"}},
      {"FmuMissingSymbol",
       gain_fmu([](const fs::path& d) {
         fs::copy_file(FF_BROKEN_LIBRARY, d / "binaries/linux64/Gain.so",
                       fs::copy_options::overwrite_existing);
       }),
       kFmu,
       {"Gain\\.so does not export fmi2SetDebugLogging"}},
      {"FmuBadXml",
       gain_fmu([](const fs::path& d) {
         replace_in(d / "modelDescription.xml", "</fmiModelDescription>", "");
       }),
       kFmu,
       {"Broken\\.fmu: .*modelDescription\\.xml:[0-9]+:"}},
      {"FmuGuidMismatch",
       gain_fmu([](const fs::path& d) {
         replace_in(d / "modelDescription.xml", "guid=\"[^\"]*\"", "guid=\"{00000000-bad}\"");
       }),
       kFmu,
       {"fmi2Instantiate of 'g' \\(Gain, .*\\) failed: .*GUID '\\{00000000-bad\\}' does not "
        "match"}},
      {"FmuNotCoSimulation",
       gain_fmu([](const fs::path& d) {
         replace_in(d / "modelDescription.xml", "<CoSimulation", "<ModelExchange");
         replace_in(d / "modelDescription.xml", "</CoSimulation>", "</ModelExchange>");
       }),
       kFmu,
       {"no CoSimulation element"}},
      {"FmuOnlyOncePerProcess",
       [](const fs::path& dir) {
         broken_gain(dir, "Once.fmu", [](const fs::path& d) {
           replace_in(d / "modelDescription.xml", "canBeInstantiatedOnlyOncePerProcess=\"false\"",
                      "canBeInstantiatedOnlyOncePerProcess=\"true\"");
         });
         tst::write_file(dir / "system.ssd",
                         tst::ssd_text("sys", elements(component_xml("a", "Once.fmu", {}) +
                                                       component_xml("b", "Once.fmu", {}))));
         return std::vector<std::string>{};
       },
       kFmu,
       {"Component 'b': FMU .*Once\\.fmu declares canBeInstantiatedOnlyOncePerProcess and "
        "component 'a' already instantiates it"}},
      {"FmuNeedsFixedStep",
       [](const fs::path& dir) {
         broken_gain(dir, "Fixed.fmu", [](const fs::path& d) {
           replace_in(d / "modelDescription.xml", "canHandleVariableCommunicationStepSize=\"true\"",
                      "canHandleVariableCommunicationStepSize=\"false\"");
         });
         tst::write_file(dir / "system.ssd",
                         tst::ssd_text("sys", elements(component_xml("g", "Fixed.fmu", {}))));
         return std::vector<std::string>{"--step", "0.03"};
       },
       kUsage,
       {"the step 0\\.03 s does not divide 0\\.1 s and component 'g' cannot change its step"}},
      {"FmuNeedsExecutionTool",
       gain_fmu([](const fs::path& d) {
         replace_in(d / "modelDescription.xml", "needsExecutionTool=\"false\"",
                    "needsExecutionTool=\"true\"");
       }),
       kFmu,
       {"needsExecutionTool=true, and no execution tool is available"}},
      // Command line
      {"SetUnknownVariable",
       args({"--set", "g.nope=1"}),
       kUsage,
       {"--set g\\.nope=1: FMU 'Gain' \\(Gain\\.fmu\\) of 'g' has no variable 'nope'"}},
      {"SetUnknownComponent",
       args({"--set", "q.k=1"}),
       kUsage,
       {"system 'sys' has no component 'q' \\(components: g, m\\)"}},
      {"SetNotANumber", args({"--set", "g.k=fast"}), kUsage, {"'fast' is not a number"}},
      {"RecordMatchesNothing",
       args({"--record", "g.zzz*"}),
       kUsage,
       {"--record 'g\\.zzz\\*' matches no variable"}},
      {"UnknownOption", args({"--frobnicate"}), kUsage, {"frobnicate"}},
      {"UnknownAlgorithm", args({"--algorithm", "newton"}), kUsage, {"newton"}},
      {"StopBeforeStart",
       args({"--start", "2"}),
       kUsage,
       {"the stop time 0\\.1 s is not after the start 2 s"}},
  };
  return table;
}

class BrokenInput : public ::testing::TestWithParam<Case> {};

TEST_P(BrokenInput, StopsWithItsOwnMessageAndExitCode) {
  const Case& c = GetParam();
  master::TemporaryDirectory dir("ff-test-errors");
  for (const char* name : {"Gain", "Mass"})
    fs::create_symlink(tst::fmu_path(name), dir.path() / (std::string(name) + ".fmu"));
  std::vector<std::string> a = {"run", (dir.path() / "system.ssd").string(), "--stop", "0.1",
                                "-o",  (dir.path() / "out.csv").string()};
  for (const auto& extra : c.setup(dir.path())) a.push_back(extra);
  const tst::CommandResult r = tst::run_flexflight(a);
  EXPECT_EQ(r.exit_code, c.exit_code) << r.output;
  for (const auto& m : c.messages)
    EXPECT_TRUE(std::regex_search(r.output, std::regex(m))) << "expected /" << m << "/ in:\n"
                                                            << r.output;
  EXPECT_EQ(r.output.find("completed"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Table, BrokenInput, ::testing::ValuesIn(cases()),
                         [](const auto& param_info) { return param_info.param.name; });

TEST(BrokenInput, EveryCaseHasADistinctMessage) {
  std::set<std::string> seen;
  for (const auto& c : cases()) EXPECT_TRUE(seen.insert(c.messages.front()).second) << c.name;
}

TEST(Cli, HelpAndInfo) {
  const tst::CommandResult help = tst::run_flexflight({"run", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* opt : {"--start", "--stop", "--step", "--algorithm", "--output", "--record",
                          "--set", "--log-level", "--extrapolation", "--every"})
    EXPECT_NE(help.output.find(opt), std::string::npos) << opt;
  const tst::CommandResult info = tst::run_flexflight({"info", tst::fmu_path("Mass").string()});
  EXPECT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("canInterpolateInputs                   yes"), std::string::npos);
  EXPECT_NE(info.output.find("x_in"), std::string::npos);
  EXPECT_EQ(tst::run_flexflight({"info", "/nonexistent.fmu"}).exit_code, kFmu);
}

}  // namespace
