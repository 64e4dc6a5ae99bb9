// Every FMU the build packs has a modelDescription.xml that validates
// against the FMI 2.0 schema (xmllint), reads back, and whose GUID the
// FMU's binary accepts.
#include "fmu_testing.hpp"

#include <flexflight/master/archive.hpp>
#include <flexflight/modeldesc/description_check.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

TEST(FmuSchema, EveryBuiltModelDescriptionValidates) {
  const auto fmus = ff::testing::all_fmus();
  ASSERT_FALSE(fmus.empty()) << "no .fmu files were built";
  for (const auto& path : fmus) {
    SCOPED_TRACE(path.string());
    ff::master::TemporaryDirectory dir;
    ff::master::extract_zip(path, dir.path());
    const auto xml = dir.path() / "modelDescription.xml";
    EXPECT_EQ(ff::testing::xmllint_errors(xml, ff::testing::fmi2_schema()), "");
    const ff::master::ImportedFmu fmu(path);
    EXPECT_TRUE(ff::md::check_description(fmu.description()).empty());
    const auto& cs = fmu.capabilities();
    EXPECT_TRUE(cs.can_handle_variable_communication_step_size);
    EXPECT_TRUE(cs.can_get_and_set_fmu_state);
    EXPECT_TRUE(cs.can_serialize_fmu_state);
    EXPECT_TRUE(
        std::filesystem::exists(dir.path() / "binaries/linux64" / (cs.model_identifier + ".so")));
    ff::master::FmuInstance inst(fmu, "schema_check");  // GUID accepted
  }
}

namespace {
std::string command_output(const std::string& cmd) {
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return {};
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  pclose(pipe);
  return out;
}
}  // namespace

// Each FMU's binary exports the fmi2 functions only and needs nothing but
// the C library at run time, so it loads in any FMI tool on another machine.
TEST(FmuSchema, BinariesExportFmi2OnlyAndAreSelfContained) {
  for (const auto& path : ff::testing::all_fmus()) {
    SCOPED_TRACE(path.string());
    const ff::master::ImportedFmu fmu(path);
    const auto so = fmu.root() / "binaries/linux64" / (fmu.capabilities().model_identifier + ".so");
    std::istringstream needed(command_output("readelf -d '" + so.string() + "'"));
    std::string line;
    int n_needed = 0;
    while (std::getline(needed, line)) {
      if (line.find("(NEEDED)") == std::string::npos) continue;
      ++n_needed;
      bool libc = line.find("[libc.so.6]") != std::string::npos ||
                  line.find("[libm.so.6]") != std::string::npos ||
                  line.find("[ld-linux-x86-64.so.2]") != std::string::npos;
#ifdef FF_SANITIZED_BUILD  // the sanitizers' run-time libraries, in their build only
      libc = libc || line.find("[libasan.so") != std::string::npos ||
             line.find("[libubsan.so") != std::string::npos;
#endif
      EXPECT_TRUE(libc) << line;
    }
    EXPECT_GT(n_needed, 0);
    std::istringstream syms(command_output("nm -D --defined-only '" + so.string() + "'"));
    int n_fmi2 = 0;
    while (std::getline(syms, line)) {
      const auto name = line.substr(line.rfind(' ') + 1);
      if (name.rfind("fmi2", 0) == 0) {
        ++n_fmi2;
      } else {
        ADD_FAILURE() << "exports " << name;
      }
    }
    EXPECT_EQ(n_fmi2, 44);  // 34 common and co-simulation + 10 model-exchange functions
  }
}

TEST(FmuSchema, XmllintCatchesAnInvalidFile) {
  // The check itself must be able to fail.
  ff::master::TemporaryDirectory dir;
  const auto bad = dir.path() / "modelDescription.xml";
  std::ofstream(bad) << "<fmiModelDescription fmiVersion=\"2.0\"/>";
  const std::string errors = ff::testing::xmllint_errors(bad, ff::testing::fmi2_schema());
  if (IsSkipped()) return;  // no schema in this clone: nothing was validated
  EXPECT_NE(errors, "");
}
