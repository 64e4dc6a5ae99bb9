// The malformed-input corpus: hostile or broken FMU and SSP archives,
// modelDescription.xml, .ssd, .ssv, modal data files, meshes and CSV tables,
// each run through `flexflight run`. Each must end with its exit code and a
// message naming the file (or variable) and what is wrong; never a crash, a
// hang or a temporary folder left behind.
#include "master_test_support.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>
#include <cstdlib>
#include <functional>
#include <optional>
#include <regex>
#include <set>

namespace fs = std::filesystem;
namespace tst = ff::testing;
namespace master = ff::master;

namespace {

constexpr int kUsage = 2, kSystem = 3, kFmu = 4, kRunFailed = 5;

// One archive entry: a file from disk, a text, a symbolic link, or `size` zero bytes.
struct Entry {
  char kind;  // 'f' file, 't' text, 'l' link, 'z' zeros
  std::string name, value;
};

// Archives with any layout (duplicates, links, huge entries) by Python's zipfile.
void zip_entries(const fs::path& archive, const std::vector<Entry>& entries) {
  const fs::path script = archive.parent_path() / "mkzip.py";
  tst::write_file(script,
                  "import sys, zipfile\n"
                  "with zipfile.ZipFile(sys.argv[1], 'w', zipfile.ZIP_DEFLATED) as z:\n"
                  "  a = sys.argv[2:]\n"
                  "  for i in range(0, len(a), 3):\n"
                  "    kind, name, value = a[i], a[i + 1], a[i + 2]\n"
                  "    info = zipfile.ZipInfo(name)\n"
                  "    info.compress_type = zipfile.ZIP_DEFLATED\n"
                  "    info.create_system = 3\n"
                  "    info.external_attr = (0o120777 if kind == 'l' else 0o100644) << 16\n"
                  "    if kind == 'f': data = open(value, 'rb').read()\n"
                  "    elif kind == 'z': data = bytes(int(value))\n"
                  "    else: data = value.encode()\n"
                  "    z.writestr(info, data)\n");
  std::string cmd =
      "/usr/bin/python3 -W ignore '" + script.string() + "' '" + archive.string() + "'";
  for (const auto& e : entries)
    cmd += std::string(" ") + e.kind + " '" + e.name + "' '" + e.value + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// Every file of the unpacked Gain.fmu as entries.
std::vector<Entry> gain_entries(const fs::path& dir) {
  const fs::path unpacked = dir / "gain.d";
  if (!fs::exists(unpacked)) master::extract_zip(tst::fmu_path("Gain"), unpacked);
  std::vector<Entry> out;
  for (const auto& e : fs::recursive_directory_iterator(unpacked))
    if (e.is_regular_file())
      out.push_back({'f', fs::relative(e.path(), unpacked).string(), e.path().string()});
  return out;
}

std::vector<Entry> without(std::vector<Entry> entries, const std::string& name) {
  std::erase_if(entries, [&](const Entry& e) { return e.name == name; });
  return entries;
}

std::string elements(const std::string& xml) {
  return "    <ssd:Elements>\n" + xml + "    </ssd:Elements>\n";
}

std::vector<std::string> run_ssd(const fs::path& dir, const std::string& body,
                                 std::vector<std::string> extra = {}) {
  tst::write_file(dir / "system.ssd", tst::ssd_text("sys", body));
  extra.insert(extra.begin(), (dir / "system.ssd").string());
  return extra;
}

// A component "g" from the archive Bad.fmu made of `entries`.
auto bad_fmu(std::function<std::vector<Entry>(const fs::path&)> entries) {
  return [=](const fs::path& dir) {
    zip_entries(dir / "Bad.fmu", entries(dir));
    return run_ssd(dir, elements(tst::component_xml("g", "Bad.fmu", {})));
  };
}

// Gain.fmu with its modelDescription.xml edited (regex, first match).
auto edited_description(const std::string& pattern, const std::string& with, bool all = false) {
  return bad_fmu([=](const fs::path& dir) {
    auto entries = gain_entries(dir);
    const std::string md = tst::read_file(dir / "gain.d" / "modelDescription.xml");
    const std::string changed = std::regex_replace(
        md, std::regex(pattern), with,
        all ? std::regex_constants::format_default : std::regex_constants::format_first_only);
    EXPECT_NE(changed, md) << pattern;
    tst::write_file(dir / "md.xml", changed);
    entries = without(entries, "modelDescription.xml");
    entries.push_back({'f', "modelDescription.xml", (dir / "md.xml").string()});
    return entries;
  });
}

// An SSP archive holding SystemStructure.ssd (component g from resources/Gain.fmu) plus `extra`.
auto bad_ssp(std::vector<Entry> extra, bool with_ssd = true) {
  return [=](const fs::path& dir) {
    tst::write_file(
        dir / "inner.ssd",
        tst::ssd_text("sys", elements(tst::component_xml("g", "resources/Gain.fmu", {}))));
    std::vector<Entry> entries = extra;
    if (with_ssd) entries.push_back({'f', "SystemStructure.ssd", (dir / "inner.ssd").string()});
    entries.push_back({'f', "resources/Gain.fmu", tst::fmu_path("Gain").string()});
    zip_entries(dir / "bad.ssp", entries);
    return std::vector<std::string>{(dir / "bad.ssp").string()};
  };
}

std::string ssv(const std::string& parameters) {
  return "<?xml version=\"1.0\"?>\n<ssv:ParameterSet version=\"1.0\" name=\"p\" "
         "xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\">\n"
         "  <ssv:Parameters>\n" +
         parameters + "  </ssv:Parameters>\n</ssv:ParameterSet>\n";
}
auto with_ssv(const std::string& text) {
  return [=](const fs::path& dir) {
    tst::write_file(dir / "p.ssv", text);
    return run_ssd(dir, elements(tst::component_xml("g", "Gain.fmu", {})),
                   {"--parameters", (dir / "p.ssv").string()});
  };
}

// One shipped FMU as component `name` with --set assignments; `files` are written first.
auto shipped(const std::string& fmu, const std::vector<std::string>& sets,
             const std::vector<std::pair<std::string, std::string>>& files = {}) {
  return [=](const fs::path& dir) {
    for (const auto& [file, text] : files) tst::write_file(dir / file, text);
    std::vector<std::string> extra;
    for (std::string s : sets) {
      const std::string here = "@DIR@";
      if (const auto at = s.find(here); at != std::string::npos)
        s.replace(at, here.size(), dir.string());
      extra.insert(extra.end(), {"--set", "c." + s});
    }
    return run_ssd(dir, elements(tst::component_xml("c", fmu + ".fmu", {})), extra);
  };
}
auto coefficients(const std::string& text) {
  return shipped("Flow", {"coefficients_file=@DIR@/table.csv"}, {{"table.csv", text}});
}
auto modal_file(const std::string& text) {
  return shipped("Modal", {"n_modes=2", "modal_file=@DIR@/bad.modal"}, {{"bad.modal", text}});
}
auto mesh(const std::string& text) {
  return shipped("Flow", {"model=3", "mesh_file=@DIR@/bad.msh"}, {{"bad.msh", text}});
}
auto link_to(const std::string& target, const std::string& name,
             std::function<std::vector<std::string>(const fs::path&)> then) {
  return [=](const fs::path& dir) {
    fs::create_symlink(target, dir / name);
    return then(dir);
  };
}

using Setup = std::function<std::vector<std::string>(const fs::path& dir)>;

// Sets (or, with nullopt, unsets) an environment variable for its lifetime, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(std::string name, const std::optional<std::string>& value) : name_(std::move(name)) {
    if (const char* old = std::getenv(name_.c_str()); old != nullptr) saved_ = old;
    if (value)
      ::setenv(name_.c_str(), value->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  ~ScopedEnv() {
    if (saved_)
      ::setenv(name_.c_str(), saved_->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> saved_;
};

struct Case {
  Case(std::string n, Setup s, int code, std::string m, std::string bytes = "")
      : name(std::move(n)),
        setup(std::move(s)),
        exit_code(code),
        message(std::move(m)),
        max_file_bytes(std::move(bytes)) {}
  std::string name;
  Setup setup;  // writes the inputs; returns the system and the arguments
  int exit_code;
  std::string message;         // a regex of the output
  std::string max_file_bytes;  // FF_MAX_FILE_BYTES: "" the environment's, "default" none
};

const std::string kLin = "    <ssd:Elements>\n" + tst::component_xml("g", "Gain.fmu", {}) +
                         tst::component_xml("m", "Mass.fmu", {}) +
                         "    </ssd:Elements>\n    <ssd:Connections>\n" +
                         tst::connection_xml("g.y", "m.x_in", "<ssc:LinearTransformation @/>") +
                         "    </ssd:Connections>\n";
std::string lin(const std::string& attributes) {
  return std::regex_replace(kLin, std::regex("@"), attributes);
}

const std::vector<Case>& cases() {
  static const std::vector<Case> table = {
      // FMU archives
      {"FmuEmptyArchive", bad_fmu([](const fs::path&) { return std::vector<Entry>{}; }), kFmu,
       "system\\.ssd:8: Component 'g': .*Bad\\.fmu has no modelDescription\\.xml"},
      {"FmuIsText",
       [](const fs::path& d) {
         tst::write_file(d / "Bad.fmu", "not a zip");
         return run_ssd(d, elements(tst::component_xml("g", "Bad.fmu", {})));
       },
       kFmu, "cannot open archive .*Bad\\.fmu: Not a zip archive"},
      {"FmuEmptyFile",
       [](const fs::path& d) {
         tst::write_file(d / "Bad.fmu", "");
         return run_ssd(d, elements(tst::component_xml("g", "Bad.fmu", {})));
       },
       kFmu, "Component .g.: cannot open archive .*Bad\\.fmu"},
      {"FmuTruncated",
       [](const fs::path& d) {
         std::string bytes = tst::read_file(tst::fmu_path("Gain"));
         tst::write_file(d / "Bad.fmu", bytes.substr(0, bytes.size() / 2));
         return run_ssd(d, elements(tst::component_xml("g", "Bad.fmu", {})));
       },
       kFmu, "cannot open archive .*Bad\\.fmu"},
      {"FmuWithoutModelDescription",
       bad_fmu([](const fs::path& d) { return without(gain_entries(d), "modelDescription.xml"); }),
       kFmu, "modelDescription\\.xml"},
      {"FmuModelDescriptionIsAFolder", bad_fmu([](const fs::path& d) {
         auto e = without(gain_entries(d), "modelDescription.xml");
         e.push_back({'t', "modelDescription.xml/inner.txt", "x"});
         return e;
       }),
       kFmu, "modelDescription\\.xml: not a regular file"},
      {"FmuFileAndFolderOfOneName", bad_fmu([](const fs::path& d) {
         auto e = gain_entries(d);
         e.push_back({'t', "resources/data", "file"});
         e.push_back({'t', "resources/data/inner.txt", "below a file"});
         return e;
       }),
       kFmu, "entry 'resources/data/inner\\.txt' lies below 'resources/data', which is a file"},
      {"FmuFolderThenFileOfOneName", bad_fmu([](const fs::path& d) {
         auto e = gain_entries(d);
         e.push_back({'t', "resources/data/", ""});
         e.push_back({'t', "resources/data", "file"});
         return e;
       }),
       kFmu, "entry 'resources/data' appears twice"},
      {"FmuSymlinkEntry", bad_fmu([](const fs::path& d) {
         auto e = gain_entries(d);
         e.push_back({'l', "resources/passwd", "/etc/passwd"});
         return e;
       }),
       kFmu, "entry 'resources/passwd' is a symbolic link"},
      {"FmuSymlinkOverFolder", bad_fmu([](const fs::path& d) {
         auto e = gain_entries(d);
         e.insert(e.begin(), {'l', "resources", "/tmp"});
         return e;
       }),
       kFmu, "entry 'resources' is a symbolic link"},
      {"FmuDuplicateEntry", bad_fmu([](const fs::path& d) {
         auto e = gain_entries(d);
         e.push_back({'t', "modelDescription.xml", "<junk/>"});
         return e;
       }),
       kFmu, "entry 'modelDescription\\.xml' appears twice"},
      {"FmuDotDotEntry", bad_fmu([](const fs::path& d) {
         auto e = gain_entries(d);
         e.push_back({'t', "../escaped.txt", "x"});
         return e;
       }),
       kFmu, "entry '\\.\\./escaped\\.txt' would land outside"},
      {"FmuAbsoluteEntry", bad_fmu([](const fs::path& d) {
         auto e = gain_entries(d);
         e.push_back({'t', "/tmp/ff-absolute.txt", "x"});
         return e;
       }),
       kFmu, "entry '/tmp/ff-absolute\\.txt' would land outside"},
      // The limit lies above Gain.so (2.6 MB; 19.5 MB built with AddressSanitizer).
      {"FmuEntryAboveTheSizeLimit", bad_fmu([](const fs::path& d) {
         auto e = gain_entries(d);
         e.push_back({'z', "resources/zeros.bin", "30000000"});
         return e;
       }),
       kFmu, "entry 'resources/zeros\\.bin' has 30000000 bytes, more than the limit of 29000000",
       "29000000"},
      {"FmuZipBomb",  // 80 MB of zeros in ~80 kB, default limit 64 MiB
       bad_fmu([](const fs::path& d) {
         auto e = gain_entries(d);
         e.push_back({'z', "resources/bomb.bin", "80000000"});
         return e;
       }),
       kFmu, "entry 'resources/bomb\\.bin' has 80000000 bytes, more than the limit of 67108864",
       "default"},
      {"FmuBinaryMissing", bad_fmu([](const fs::path& d) {
         return without(gain_entries(d), "binaries/linux64/Gain.so");
       }),
       kFmu, "Gain\\.so does not exist"},
      {"FmuBinaryIsText", bad_fmu([](const fs::path& d) {
         auto e = without(gain_entries(d), "binaries/linux64/Gain.so");
         e.push_back({'t', "binaries/linux64/Gain.so", "not an ELF file"});
         return e;
       }),
       kFmu, "cannot load .*Gain\\.so"},
      {"FmuBinaryIsAFolder", bad_fmu([](const fs::path& d) {
         auto e = without(gain_entries(d), "binaries/linux64/Gain.so");
         e.push_back({'t', "binaries/linux64/Gain.so/x", "x"});
         return e;
       }),
       kFmu, "cannot load .*Gain\\.so: .*Is a directory"},
      // modelDescription.xml
      {"MdMalformedXml", edited_description("</fmiModelDescription>", "<oops>"), kFmu,
       "modelDescription\\.xml:[0-9]+: malformed XML"},
      {"MdWrongRoot", edited_description("fmiModelDescription", "notFmi", true), kFmu,
       "modelDescription\\.xml: the root element is not <fmiModelDescription>"},
      {"MdFmiVersion3", edited_description("fmiVersion=\"2\\.0\"", "fmiVersion=\"3.0\""), kFmu,
       "modelDescription\\.xml:[0-9]+: .*FMI 2\\.0 only"},
      {"MdBadValueReference", edited_description("valueReference=\"1\"", "valueReference=\"x1\""),
       kFmu, "modelDescription\\.xml:[0-9]+: .*valueReference"},
      {"MdUnknownCausality", edited_description("causality=\"output\"", "causality=\"outlet\""),
       kFmu, "modelDescription\\.xml:[0-9]+: .*causality=\"outlet\""},
      {"MdUnknownUnknownIndex",
       edited_description("<Unknown index=\"[0-9]+\"", "<Unknown index=\"999\""), kFmu,
       "modelDescription\\.xml:[0-9]+: .*index 999"},
      {"MdNoCoSimulation", edited_description("<CoSimulation [^>]*/>", ""), kFmu,
       "Bad\\.fmu: no CoSimulation element \\(model exchange only FMU\\)"},
      {"MdMissingModelIdentifier", edited_description("modelIdentifier=\"Gain\"", ""), kFmu,
       "modelDescription\\.xml:[0-9]+: .*modelIdentifier"},
      {"MdGuidDiffers", edited_description("guid=\"[^\"]*\"", "guid=\"{0000}\""), kFmu, "GUID"},
      {"MdStartNotANumber", edited_description("start=\"[-0-9.e]+\"", "start=\"one\""), kFmu,
       "modelDescription\\.xml:[0-9]+: .*one"},
      {"MdDuplicateName", edited_description("name=\"y\"", "name=\"u\""), kFmu,
       "modelDescription\\.xml:[0-9]+: variable name 'u' is used twice"},
      // SSP archives
      {"SspNotAZip",
       [](const fs::path& d) {
         tst::write_file(d / "bad.ssp", "PK but not really");
         return std::vector<std::string>{(d / "bad.ssp").string()};
       },
       kSystem, "bad\\.ssp: cannot open archive"},
      {"SspWithoutSystemStructure", bad_ssp({}, false), kSystem,
       "bad\\.ssp: the archive has no SystemStructure\\.ssd"},
      {"SspDotDotEntry", bad_ssp({{'t', "../../ff-escape.txt", "x"}}), kSystem,
       "bad\\.ssp.*entry '\\.\\./\\.\\./ff-escape\\.txt' would land outside"},
      {"SspFileAndFolderOfOneName",
       bad_ssp({{'t', "resources/x", "file"}, {'t', "resources/x/y", "below"}}), kSystem,
       "bad\\.ssp.*entry 'resources/x/y' lies below 'resources/x'"},
      {"SspSymlinkEntry", bad_ssp({{'l', "resources/link", "/etc"}}), kSystem,
       "bad\\.ssp.*entry 'resources/link' is a symbolic link"},
      {"SspSsdTwice", bad_ssp({{'t', "SystemStructure.ssd", "<x/>"}}), kSystem,
       "bad\\.ssp.*entry 'SystemStructure\\.ssd' appears twice"},
      {"SspEntryAboveTheSizeLimit", bad_ssp({{'z', "resources/big.bin", "5000000"}}), kSystem,
       "bad\\.ssp.*entry 'resources/big\\.bin' has 5000000 bytes, more than the limit of 4000000",
       "4000000"},
      {"SspInnerFmuTruncated",
       [](const fs::path& d) {
         std::string bytes = tst::read_file(tst::fmu_path("Gain"));
         tst::write_file(d / "half.fmu", bytes.substr(0, 1000));
         tst::write_file(
             d / "inner.ssd",
             tst::ssd_text("sys", elements(tst::component_xml("g", "resources/Gain.fmu", {}))));
         zip_entries(d / "bad.ssp", {{'f', "SystemStructure.ssd", (d / "inner.ssd").string()},
                                     {'f', "resources/Gain.fmu", (d / "half.fmu").string()}});
         return std::vector<std::string>{(d / "bad.ssp").string()};
       },
       kFmu,
       "SystemStructure\\.ssd:[0-9]+: Component 'g': cannot open archive .*resources/Gain\\.fmu"},
      // .ssd
      {"SsdMalformed", [](const fs::path& d) { return run_ssd(d, "<oops>"); }, kSystem,
       "system\\.ssd:[0-9]+: malformed XML"},
      {"SsdEmpty",
       [](const fs::path& d) {
         tst::write_file(d / "system.ssd", "");
         return std::vector<std::string>{(d / "system.ssd").string()};
       },
       kSystem, "system\\.ssd"},
      {"SsdWrongRoot",
       [](const fs::path& d) {
         tst::write_file(d / "system.ssd", "<?xml version=\"1.0\"?>\n<NotSsd/>\n");
         return std::vector<std::string>{(d / "system.ssd").string()};
       },
       kSystem, "system\\.ssd:[0-9]+: .*SystemStructureDescription"},
      {"SsdIsAFolder",
       [](const fs::path& d) {
         fs::create_directory(d / "folder.ssd");
         return std::vector<std::string>{(d / "folder.ssd").string()};
       },
       kSystem, "folder\\.ssd: not a regular file"},
      {"SsdIsADevice",
       link_to(
           "/dev/zero", "zero.ssd",
           [](const fs::path& d) { return std::vector<std::string>{(d / "zero.ssd").string()}; }),
       kSystem, "zero\\.ssd: not a regular file"},
      {"SsdMissingFmu",
       [](const fs::path& d) {
         return run_ssd(d, elements(tst::component_xml("g", "Nope.fmu", {})));
       },
       kFmu, "Nope\\.fmu"},
      {"LinearTransformationNanFactor",
       [](const fs::path& d) { return run_ssd(d, lin("factor=\"nan\"")); }, kSystem,
       "system\\.ssd:[0-9]+: element LinearTransformation: factor=\"nan\" is not a finite number"},
      {"LinearTransformationInfOffset",
       [](const fs::path& d) { return run_ssd(d, lin("offset=\"-inf\"")); }, kSystem,
       "system\\.ssd:[0-9]+: element LinearTransformation: offset=\"-inf\" is not a finite number"},
      {"LinearTransformationHugeFactor",
       [](const fs::path& d) { return run_ssd(d, lin("factor=\"1e999\"")); }, kSystem,
       "system\\.ssd:[0-9]+: element LinearTransformation: factor=\"1e999\" is not a"},
      {"LinearTransformationText",
       [](const fs::path& d) { return run_ssd(d, lin("factor=\"two\"")); }, kSystem,
       "system\\.ssd:[0-9]+: element LinearTransformation: factor=\"two\" is not a number"},
      // .ssv
      {"SsvNanValue",
       with_ssv(ssv("    <ssv:Parameter name=\"g.k\"><ssv:Real value=\"NaN\"/></ssv:Parameter>\n")),
       kSystem, "p\\.ssv:[0-9]+: element Real: value=\"NaN\" is not a finite number"},
      {"SsvInfValue",
       with_ssv(ssv("    <ssv:Parameter name=\"g.k\"><ssv:Real value=\"inf\"/></ssv:Parameter>\n")),
       kSystem, "p\\.ssv:[0-9]+: element Real: value=\"inf\" is not a finite number"},
      {"SsvMalformed", with_ssv("<ssv:ParameterSet"), kSystem, "p\\.ssv:[0-9]+: malformed XML"},
      {"SsvWrongRoot", with_ssv("<?xml version=\"1.0\"?>\n<Other/>\n"), kSystem,
       "p\\.ssv:[0-9]+: .*ParameterSet"},
      {"SsvParameterWithoutName",
       with_ssv(ssv("    <ssv:Parameter><ssv:Real value=\"1\"/></ssv:Parameter>\n")), kSystem,
       "p\\.ssv:[0-9]+: element Parameter lacks the required attribute name"},
      {"SsvIntegerNotANumber",
       with_ssv(
           ssv("    <ssv:Parameter name=\"g.k\"><ssv:Integer value=\"1.5\"/></ssv:Parameter>\n")),
       kSystem, "p\\.ssv:[0-9]+: element Integer: value=\"1\\.5\" is not an integer"},
      {"SsvIsADevice",
       [](const fs::path& d) {
         return run_ssd(d, elements(tst::component_xml("g", "Gain.fmu", {})),
                        {"--parameters", "/dev/zero"});
       },
       kSystem, "/dev/zero: not a regular file"},
      // modal data files
      {"ModalFileIsADevice", shipped("Modal", {"n_modes=2", "modal_file=/dev/zero"}), kRunFailed,
       "file '/dev/zero': /dev/zero: not a regular file"},
      {"ModalFileIsAFolder", shipped("Modal", {"n_modes=2", "modal_file=/tmp"}), kRunFailed,
       "file '/tmp': /tmp: not a regular file"},
      {"ModalFileMissing", shipped("Modal", {"n_modes=2", "modal_file=missing.modal"}), kRunFailed,
       "file 'missing\\.modal' is in none of"},
      {"ModalFileGarbage", modal_file("this is not a modal file\n\x01\x02\n"), kRunFailed,
       "bad\\.modal:1: not a modal data file"},
      {"ModalFileEmpty", modal_file(""), kRunFailed, "bad\\.modal:0: not a modal data file"},
      {"ModalDampingNegative", shipped("Modal", {"damping_ratio[1]=-0.5"}), kUsage,
       "'damping_ratio\\[1\\]' = -0\\.5 is below its minimum 0"},
      {"ModalDampingNan", shipped("Modal", {"damping_ratio[2]=nan"}), kUsage,
       "'damping_ratio\\[2\\]' = nan is not finite"},
      // CSV tables
      {"CsvIsADevice", shipped("Flow", {"coefficients_file=/dev/zero"}), kRunFailed,
       "coefficients_file = '/dev/zero': .*not a regular file"},
      {"CsvGarbage", coefficients("mach,CX0\n1.0,abc\n"), kRunFailed,
       "table\\.csv:1: the header lacks the column 'CNa'"},
      {"CsvEmpty", coefficients(""), kRunFailed, "table\\.csv:0: no header line"},
      {"CsvNanEntry",
       coefficients("mach,CX0,CNa,Cma,Clp,Cmq,Cld\n0.5,nan,1,1,1,1,1\n2,1,1,1,1,1,1\n"), kRunFailed,
       "table\\.csv"},
      {"BodyTableGarbage",
       shipped("Flow", {"model=2", "body_file=@DIR@/body.csv"}, {{"body.csv", "x,r\n0,zz\n"}}),
       kRunFailed, "body\\.csv"},
      {"DragTableMissing", shipped("Flow", {"model=2", "drag_file=nowhere.csv"}), kRunFailed,
       "drag_file = 'nowhere\\.csv'"},
      {"BodyStripsUnbounded", shipped("Flow", {"model=2", "body_strips=2147483647"}), kUsage,
       "'body_strips' = 2147483647 is out of its range"},
      // meshes
      {"MeshGarbage", mesh("$MeshFormat\n9.9 0 8\n$EndMeshFormat\n"), kRunFailed,
       "bad\\.msh: msh: version 9\\.9"},
      {"MeshEmpty", mesh(""), kRunFailed, "bad\\.msh has no volume elements"},
      {"MeshIsADevice", shipped("Flow", {"model=3", "mesh_file=/dev/urandom"}), kRunFailed,
       "mesh_file = '/dev/urandom': .*not a regular file"},
      // output paths from parameters
      {"VtkPrefixEscapes", shipped("Flow", {"model=3", "vtk_every=1", "vtk_prefix=../../escaped"}),
       kRunFailed,
       "vtk_prefix = '\\.\\./\\.\\./escaped' is not a relative path inside the working folder"},
      {"VtkPrefixAbsolute", shipped("Flow", {"model=3", "vtk_every=1", "vtk_prefix=/tmp/x"}),
       kRunFailed, "vtk_prefix = '/tmp/x' is not a relative path"},
  };
  return table;
}

class MalformedInput : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(MalformedInput, EndsWithItsExitCodeAndMessage) {
  const Case& c = GetParam();
  master::TemporaryDirectory dir("ff-test-corpus");
  for (const char* name : {"Gain", "Mass", "Flow", "Modal"})
    fs::create_symlink(tst::fmu_path(name), dir.path() / (std::string(name) + ".fmu"));
  std::vector<std::string> a = {"run"};
  for (const auto& x : c.setup(dir.path())) a.push_back(x);
  for (const auto& x : {"--stop", "0.01", "--step", "0.005", "-o"}) a.emplace_back(x);
  a.push_back((dir.path() / "out.csv").string());
  // The command's temporary folders go to a private TMPDIR that must end empty.
  const fs::path tmp = dir.path() / "tmp";
  fs::create_directory(tmp);
  const ScopedEnv tmpdir("TMPDIR", tmp.string());
  // The case's limit: its own, the default ("default": none set, whatever the test run's
  // environment says), or the environment's ("").
  std::optional<ScopedEnv> limit;
  if (c.max_file_bytes == "default")
    limit.emplace("FF_MAX_FILE_BYTES", std::nullopt);
  else if (!c.max_file_bytes.empty())
    limit.emplace("FF_MAX_FILE_BYTES", c.max_file_bytes);
  const tst::CommandResult r = tst::run_flexflight(a);
  if (std::getenv("FF_CORPUS_PRINT") != nullptr) std::printf("%s", r.output.c_str());
  EXPECT_EQ(r.exit_code, c.exit_code) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(c.message)))
      << "expected /" << c.message << "/ in:\n"
      << r.output;
  for (const auto& left : fs::directory_iterator(tmp))
    ADD_FAILURE() << "temporary folder left behind: " << left.path();
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedInput, ::testing::ValuesIn(cases()),
                         [](const auto& param_info) { return param_info.param.name; });

TEST(MalformedInput, CorpusHasAtLeastSixtyDistinctCases) {
  std::set<std::string> messages;
  for (const auto& c : cases()) messages.insert(c.message);
  std::printf("[measured] malformed-input corpus: %zu cases, %zu distinct messages\n",
              cases().size(), messages.size());
  EXPECT_GE(cases().size(), 60u);
  EXPECT_EQ(messages.size(), cases().size());
}

// SIGTERM stops a run like Ctrl-C: rows kept, exit 130, temporary folders
// (the unpacked FMUs) removed. Before, SIGTERM killed it and left them.
TEST(Signals, SigtermRemovesTheTemporaryFolders) {
  master::TemporaryDirectory dir("ff-test-sigterm");
  for (const char* name : {"Gain", "Mass"})
    fs::create_symlink(tst::fmu_path(name), dir.path() / (std::string(name) + ".fmu"));
  const auto args = run_ssd(dir.path(), elements(tst::component_xml("g", "Gain.fmu", {}) +
                                                 tst::component_xml("m", "Mass.fmu", {})));
  const fs::path tmp = dir.path() / "tmp", csv = dir.path() / "out.csv";
  fs::create_directory(tmp);
  const std::string bin = std::string(std::getenv("FF_BINARY_DIR")) + "/master/flexflight";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setenv("TMPDIR", tmp.c_str(), 1);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(bin.c_str(), bin.c_str(), "run", args[0].c_str(), "--stop", "1e9", "--step", "1e-3",
            "--no-progress", "-o", csv.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  for (int i = 0; i < 200 && !(fs::exists(csv) && fs::file_size(csv) > 1000); ++i)
    ::usleep(50'000);  // until the run is under way
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  for (const auto& left : fs::directory_iterator(tmp))
    ADD_FAILURE() << "temporary folder left behind: " << left.path();
}
