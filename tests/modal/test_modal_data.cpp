// The modal data format: exact round trip, refusals naming file and line,
// shape interpolation between the nodes.
#include "text_cases.hpp"

#include <flexflight/modal/modal_data.hpp>
#include <flexflight/modal/text_records.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

using namespace ff::modal;
using ff::modal::test::replace;

namespace {

std::string error_of(const std::string& text) {
  return ff::modal::test::error_of(
      [](std::istream& in, const std::string& n) { read_modal_data(in, n); }, text, "bad.modal");
}

ModalData small_data() {
  ModalData d;
  d.title = "three nodes, two modes";
  d.stations = {0.0, 0.5, 1.25};
  d.structure = StructureMass{12.5, 0.6, {0.1, 3.0, 3.1}};
  for (int k = 0; k < 2; ++k) {
    Mode m;
    m.frequency_hz = 10.0 * (k + 1) + 1.0 / 3.0;
    m.generalized_mass = 1.0 + k;
    m.damping_ratio = 0.01 * (k + 1);
    m.kind = k == 0 ? ModeKind::BendingZ : ModeKind::Torsion;
    m.shape.resize(3, 6);
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 6; ++c) m.shape(i, c) = std::sin(1.0 + i * 6 + c + 17 * k) / 7.0;
    d.modes.push_back(m);
  }
  return d;
}

std::string text_of(const ModalData& d) {
  std::ostringstream out;
  write_modal_data(d, out);
  return out.str();
}

const char* kGood =
    "flexflight-modal 1\n"             // 1
    "nodes 2\n"                        // 2
    "modes 1\n"                        // 3
    "node 1 0.0\n"                     // 4
    "node 2 1.0\n"                     // 5
    "mode 1 frequency 5 kind axial\n"  // 6
    "1 1 0 0 0 0 0\n"                  // 7
    "2 -1 0 0 0 0 0\n";                // 8

}  // namespace

TEST(ModalData, WritesAndReadsBackBitForBit) {
  const ModalData d = small_data();
  std::istringstream in(text_of(d));
  const ModalData r = read_modal_data(in, "roundtrip.modal");
  EXPECT_EQ(r.title, d.title);
  EXPECT_EQ(r.stations, d.stations);
  ASSERT_TRUE(r.structure);
  EXPECT_EQ(r.structure->mass, d.structure->mass);
  EXPECT_EQ(r.structure->centroid, d.structure->centroid);
  EXPECT_EQ(r.structure->inertia, d.structure->inertia);
  ASSERT_EQ(r.modes.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(r.modes[k].frequency_hz, d.modes[k].frequency_hz);
    EXPECT_EQ(r.modes[k].generalized_mass, d.modes[k].generalized_mass);
    EXPECT_EQ(r.modes[k].damping_ratio, d.modes[k].damping_ratio);
    EXPECT_EQ(r.modes[k].kind, d.modes[k].kind);
    EXPECT_EQ(r.modes[k].shape, d.modes[k].shape);
  }
  EXPECT_EQ(text_of(r), text_of(d));
}

TEST(ModalData, MinimalFileDefaultsMassAndDamping) {
  std::istringstream in(kGood);
  const ModalData r = read_modal_data(in, "good.modal");
  EXPECT_FALSE(r.structure);
  EXPECT_EQ(r.modes[0].generalized_mass, 1.0);
  EXPECT_EQ(r.modes[0].damping_ratio, 0.0);
  EXPECT_EQ(r.modes[0].kind, ModeKind::Axial);
  EXPECT_NEAR(r.modes[0].stiffness(), std::pow(2 * 3.141592653589793 * 5, 2), 1e-9);
}

struct BadCase {
  const char* what;
  std::string text;
  const char* expected;  // "file:line: ..." prefix and a part of the reason
  const char* reason;
};

TEST(ModalData, RefusesBadDataNamingFileAndLine) {
  const std::string g = kGood;
  const BadCase cases[] = {
      {"negative frequency", replace(g, "frequency 5", "frequency -5"),
       "bad.modal:6:", "must be > 0"},
      {"zero frequency", replace(g, "frequency 5", "frequency 0"), "bad.modal:6:", "must be > 0"},
      {"too few shape rows", replace(g, "2 -1 0 0 0 0 0\n", ""),
       "bad.modal:7:", "has 1 shape rows, 'nodes' declares 2"},
      {"too many shape rows", g + "3 0 0 0 0 0 0\n", "bad.modal:9:", "more shape rows"},
      {"short node table", replace(g, "node 2 1.0\n", ""),
       "bad.modal:5:", "node table ends after 1 nodes"},
      {"extra node", replace(g, "node 2 1.0\n", "node 2 1.0\nnode 3 2.0\n"),
       "bad.modal:6:", "more node lines"},
      {"malformed number", replace(g, "2 -1 0 0", "2 -1 0x 0"),
       "bad.modal:8:", "'0x' is not a finite number"},
      {"short shape row", replace(g, "2 -1 0 0 0 0 0", "2 -1 0 0 0 0"),
       "bad.modal:8:", "expected '<node> <tx>"},
      {"shape row out of order", replace(g, "2 -1 0", "3 -1 0"), "bad.modal:8:", "expected node 2"},
      {"stations not increasing", replace(g, "node 2 1.0", "node 2 0.0"),
       "bad.modal:5:", "must increase"},
      {"mode count", replace(g, "modes 1", "modes 2"),
       "bad.modal:8:", "has 1 modes, its header (line 3) declares 2"},
      {"negative damping", replace(g, "kind axial", "damping -0.1"),
       "bad.modal:6:", "damping must be >= 0"},
      {"unknown kind", replace(g, "kind axial", "kind wobble"),
       "bad.modal:6:", "unknown mode kind"},
      {"not a modal file", replace(g, "flexflight-modal 1", "something else"),
       "bad.modal:1:", "not a modal data file"},
      {"version", replace(g, "flexflight-modal 1", "flexflight-modal 2"),
       "bad.modal:1:", "not supported"},
      {"unknown header keyword", replace(g, "modes 1", "modes 1\ncolour red"),
       "bad.modal:4:", "unknown keyword 'colour'"},
      {"infinite", replace(g, "2 -1 0 0", "2 inf 0 0"), "bad.modal:8:", "not a finite number"},
      {"empty", "", "bad.modal:0:", "not a modal data file"},
  };
  for (const BadCase& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_EQ(e.rfind(c.expected, 0), 0u) << c.what << ": " << e;
    EXPECT_NE(e.find(c.reason), std::string::npos) << c.what << ": " << e;
  }
}

TEST(ModalData, MissingFileIsNamed) {
  try {
    read_modal_data(std::filesystem::path("/nonexistent/dir/x.modal"));
    FAIL() << "no error";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.modal"), std::string::npos);
  }
}

TEST(ModalData, HermiteSamplingReproducesACubicAndItsSlope) {
  // tz(s) = cubic, ry = dtz/ds; ty(s) = another cubic, rz = −dty/ds.
  const auto tz = [](double s) { return 0.3 - 0.2 * s + 0.7 * s * s - 0.4 * s * s * s; };
  const auto dtz = [](double s) { return -0.2 + 1.4 * s - 1.2 * s * s; };
  const auto ty = [](double s) { return -0.1 + 0.5 * s * s * s; };
  const auto dty = [](double s) { return 1.5 * s * s; };
  ModalData d;
  d.stations = {0.0, 0.4, 1.0, 1.9};
  Mode m;
  m.frequency_hz = 1.0;
  m.shape = ShapeMatrix::Zero(4, 6);
  for (int i = 0; i < 4; ++i) {
    const double s = d.stations[static_cast<std::size_t>(i)];
    m.shape(i, 0) = 2.0 * s;  // linear: exact too
    m.shape(i, 1) = ty(s);
    m.shape(i, 2) = tz(s);
    m.shape(i, 3) = 1.0 - s;
    m.shape(i, 4) = dtz(s);
    m.shape(i, 5) = -dty(s);
  }
  d.modes.push_back(m);
  double worst = 0.0;
  for (int k = 0; k * 0.0137 <= 1.9; ++k) {
    const double s = k * 0.0137;
    const ShapeSample p = sample_shape(d, 0, s);
    worst = std::max({worst, std::abs(p.translation.z() - tz(s)), std::abs(p.slope.z() - dtz(s)),
                      std::abs(p.translation.y() - ty(s)), std::abs(p.slope.y() - dty(s)),
                      std::abs(p.translation.x() - 2.0 * s), std::abs(p.slope.x() - 2.0),
                      std::abs(p.rotation.x() - (1.0 - s))});
  }
  EXPECT_LT(worst, 1e-14);
  EXPECT_THROW(sample_shape(d, 0, 2.0), std::out_of_range);
  EXPECT_THROW(sample_shape(d, 1, 1.0), std::out_of_range);
}
