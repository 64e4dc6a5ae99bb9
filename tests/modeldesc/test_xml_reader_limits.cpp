// The modelDescription reader at scale and against hostile files: 100,000
// variables read in < 2 s (line numbers were counted from the file's start
// for every variable: quadratic), the line of an error in the last variable
// still exact; devices, folders and files above the size limit refused
// naming the file.
#include <flexflight/modeldesc/file_limits.hpp>
#include <flexflight/modeldesc/xml_reader.hpp>

#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

using namespace ff::md;

namespace {

// Header on lines 1-3, variable k (1-based) on line 3 + k, then the rest.
std::string description(int n, bool break_last) {
  std::string xml =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"Big\" guid=\"{x}\">\n"
      "<ModelVariables>\n";
  xml.reserve(static_cast<std::size_t>(n) * 110);
  for (int k = 1; k <= n; ++k) {
    const std::string vr = (break_last && k == n) ? "x" : std::to_string(k);
    xml +=
        "<ScalarVariable name=\"v" + std::to_string(k) + "\" valueReference=\"" + vr +
        "\" causality=\"parameter\" variability=\"fixed\"><Real start=\"1.5\"/></ScalarVariable>\n";
  }
  xml += "</ModelVariables>\n<ModelStructure/>\n</fmiModelDescription>\n";
  return xml;
}

std::string error_of(const std::filesystem::path& file) {
  try {
    read_model_description(file);
  } catch (const DescriptionError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(XmlReaderLimits, HundredThousandVariablesInUnderTwoSeconds) {
  const int n = 100'000;
  const std::string xml = description(n, false);
  // CPU time of this process: the machine may be shared, wall time is reported too.
  const std::clock_t c0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  const ModelDescription md = parse_model_description(xml, "big.xml");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  std::printf(
      "[measured] modelDescription with %d variables (%.1f MB) read in %.3f s CPU, %.3f s wall "
      "(limit 2 s CPU)\n",
      n, static_cast<double>(xml.size()) / 1e6, cpu, wall);
  ASSERT_EQ(md.variables.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(md.variables.back().source_line, 3 + n);
  EXPECT_LT(cpu, 2.0);
}

TEST(XmlReaderLimits, ErrorInTheLastVariableNamesItsLine) {
  const int n = 20'000;
  try {
    parse_model_description(description(n, true), "big.xml");
    FAIL() << "no error";
  } catch (const DescriptionError& e) {
    const std::string expected = "big.xml:" + std::to_string(3 + n) + ":";
    EXPECT_EQ(std::string(e.what()).rfind(expected, 0), 0u) << e.what();
  }
}

TEST(XmlReaderLimits, DevicesFoldersAndHugeFilesAreRefused) {
  EXPECT_NE(error_of("/dev/zero").find("/dev/zero: not a regular file"), std::string::npos)
      << error_of("/dev/zero");
  const auto dir = std::filesystem::temp_directory_path();
  EXPECT_NE(error_of(dir).find("not a regular file"), std::string::npos) << error_of(dir);
  const auto file = dir / ("ff-limits-" + std::to_string(::getpid()) + ".xml");
  {
    std::ofstream out(file);
    out << description(10, false);
  }
  ASSERT_EQ(error_of(file), "no error");
  ::setenv("FF_MAX_FILE_BYTES", "100", 1);  // this test process only
  EXPECT_EQ(max_file_bytes(), 100u);
  const std::string e = error_of(file);
  ::unsetenv("FF_MAX_FILE_BYTES");
  EXPECT_NE(e.find(file.string() + ": "), std::string::npos) << e;
  EXPECT_NE(e.find("more than the limit of 100"), std::string::npos) << e;
  EXPECT_EQ(max_file_bytes(), kDefaultMaxFileBytes);
  std::filesystem::remove(file);
}

TEST(XmlReaderLimits, DuplicateVariableNameIsRefusedWithItsLine) {
  std::string xml = description(5, false);
  const auto at = xml.find("name=\"v4\"");
  xml.replace(at, 9, "name=\"v2\"");
  try {
    parse_model_description(xml, "dup.xml");
    FAIL() << "no error";
  } catch (const DescriptionError& e) {
    EXPECT_EQ(std::string(e.what()), "dup.xml:7: variable name 'v2' is used twice");
  }
}
