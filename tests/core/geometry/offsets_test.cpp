#include "seaway/geometry/offsets.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "seaway/error.h"
#include "seaway/geometry/diagnosis.h"
#include "seaway/geometry/generators.h"
#include "seaway_test.h"
#include "submerged_part.h"

namespace seaway::geometry {
namespace {

const std::string kS175 = "resources/hulls/s175_offsets.csv";

// Area below z = draft of a section (both sides), from its polyline closed on the centre
// plane: the shoelace formula on the clipped polygon.
double sectionArea(const OffsetSection& s, double draft) {
  std::vector<Eigen::Vector2d> poly;
  for (std::size_t k = 0; k < s.y.size(); ++k)
    poly.emplace_back(s.y[k], s.z[k]);
  poly.emplace_back(0.0, s.z.back());
  poly.emplace_back(0.0, s.z.front());
  std::vector<Eigen::Vector2d> clipped;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Eigen::Vector2d& a = poly[k];
    const Eigen::Vector2d& b = poly[(k + 1) % poly.size()];
    if (a.y() <= draft)
      clipped.push_back(a);
    if ((a.y() - draft) * (b.y() - draft) < 0.0) {
      clipped.push_back(a + (draft - a.y()) / (b.y() - a.y()) * (b - a));
    }
  }
  double area = 0.0;
  for (std::size_t k = 0; k < clipped.size(); ++k) {
    const Eigen::Vector2d& a = clipped[k];
    const Eigen::Vector2d& b = clipped[(k + 1) % clipped.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return std::abs(area);  // twice the half-section area
}

// Displacement volume by the trapezoidal rule over the section areas (a simple independent
// estimate, the one quoted in the file header).
double trapezoidVolume(const SectionOffsets& o, double draft) {
  double v = 0.0;
  for (std::size_t i = 1; i < o.sections.size(); ++i) {
    v += 0.5 * (sectionArea(o.sections[i - 1], draft) + sectionArea(o.sections[i], draft)) *
         (o.sections[i].x - o.sections[i - 1].x);
  }
  return v;
}

std::string errorOf(const std::string& text) {
  try {
    parseSectionOffsets(text, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Offsets, ReadsTheS175Table) {
  const SectionOffsets o = readSectionOffsets(test::sourcePath(kS175));
  ASSERT_EQ(o.sections.size(), 24u);
  EXPECT_EQ(o.sections.front().id, 1);
  EXPECT_DOUBLE_EQ(o.sections.front().x, -89.1625);
  EXPECT_EQ(o.sections.back().id, 24);
  EXPECT_DOUBLE_EQ(o.sections.back().x, 87.5);
  EXPECT_DOUBLE_EQ(o.lpp, 175.0);
  EXPECT_EQ(o.sections[12].id, 13);  // midship
  EXPECT_DOUBLE_EQ(o.sections[12].x, 0.0);
  EXPECT_DOUBLE_EQ(o.sections[12].y.front(), 12.7);
  EXPECT_DOUBLE_EQ(o.sections[12].z.back(), 0.0);
  ASSERT_FALSE(o.header.empty());
  EXPECT_NE(o.header.front().find("cybergalactic/MSS"), std::string::npos);
  // The trapezoidal rule on the offsets reproduces the header's independent check.
  EXPECT_REL_NEAR(trapezoidVolume(o, 9.5) * 1.025, 24615.8, 2e-5);
}

TEST(Offsets, S175MeshMatchesTheVeresHydrostatics) {
  const Mesh m = makeS175(4000);
  const MeshDiagnosis d = diagnose(m);
  EXPECT_TRUE(d.clean());
  const auto s = test::submergedPart(m);
  EXPECT_EQ(s.crossingFaces, 0);
  // VERES at T = 9.5 m, rho = 1.025 t/m3, VCG 9.55 m (file header).
  const double kb = 9.5 + s.centre.z();
  EXPECT_REL_NEAR(s.volume * 1.025, 24609.62, 5e-3);
  EXPECT_NEAR(kb, 5.207, 0.02);
  EXPECT_NEAR(s.centre.x() + 87.5, 84.953, 0.1);  // LCB from the AP
  EXPECT_NEAR(s.centre.y(), 0.0, 1e-9);
  EXPECT_NEAR(kb + s.inertiaT / s.volume - 9.55, 0.996, 0.02);
  EXPECT_REL_NEAR(kb + s.inertiaL / s.volume - 9.55, 204.436, 0.02);
  EXPECT_REL_NEAR(s.waterplaneArea / (175.0 * 25.4), 0.709, 5e-3);
}

// The girth's chords enclose the area of the offsets' polyline (the resampled points are moved
// off it by the area the chords would cut), so even a coarse mesh has the displacement and
// GMt of the offsets: VERES gives 24,609.62 t and GMt 0.996 m (the header's own trapezoidal
// integration 24,615.8 t and 0.994 m). Measured (KG 9.55 m): 24,625 t and 0.9968 m at 800
// panels, 24,636 t and 0.9942 m at 8,000, 24,602 t and 1.0025 m at 400; before the area
// correction 24,445 t and 1.062 m at 800, 1.006 m at 4,000.
TEST(Offsets, S175DisplacementAndGmtAtFewPanels) {
  const double target = 24609.62 / 1.025;
  for (int panels : {800, 2000, 8000}) {
    const test::SubmergedPart s = test::submergedPart(makeS175(panels));
    EXPECT_REL_NEAR(s.volume, target, 2e-3) << panels;
    const double kb = 9.5 + s.centre.z();
    EXPECT_NEAR(kb + s.inertiaT / s.volume - 9.55, 0.996, 0.005) << panels;
  }
}

TEST(Offsets, OtherDraftsStayClosedAndAgreeWithTheTrapezoidalRule) {
  const SectionOffsets o = readSectionOffsets(test::sourcePath(kS175));
  // At 8 m the stern sections 1-3 lie wholly above the waterline.
  for (const double draft : {4.0, 8.0, 10.5}) {
    const Mesh m = makeOffsetsHull(o, draft, 6000);
    const MeshDiagnosis d = diagnose(m);
    EXPECT_TRUE(d.clean()) << draft;
    EXPECT_NEAR(d.bounds.min.z(), -draft, 1e-9);
    const auto s = test::submergedPart(m);
    // The waterline is a mesh line wherever the sections cross it (not at 4 m and 8 m, where
    // the stern sections lie wholly above it).
    if (draft > 9.0) {
      EXPECT_EQ(s.crossingFaces, 0) << draft;
    }
    EXPECT_REL_NEAR(s.volume, trapezoidVolume(o, draft), 5e-3);
  }
}

TEST(Offsets, DegenerateEndSectionsCloseTheHull) {
  // A pointed barge: zero breadth at both ends, a section off the centre plane in between.
  const std::string text =
      "# test table\n"
      "section,x_m,half_breadth_y_m,z_above_BL_m\n"
      "1,-10,0,4\n1,-10,0,0\n"
      "2,0,3,4\n2,0,3,1\n2,0,2,0\n"
      "3,10,0,4\n3,10,0,0\n";
  const SectionOffsets o = parseSectionOffsets(text, "pointed.csv");
  ASSERT_EQ(o.sections.size(), 3u);
  const Mesh m = makeOffsetsHull(o, 2.0, 400);
  const MeshDiagnosis d = diagnose(m);
  EXPECT_TRUE(d.clean());
  EXPECT_EQ(d.degenerateFaces, 0u);
  EXPECT_NEAR(d.bounds.max.y(), 3.0, 1e-12);
  EXPECT_GT(test::submergedPart(m).volume, 0.0);
}

TEST(Offsets, BadTablesNameTheFileLineAndColumn) {
  const std::string head =
      "# h\nmgf_section_id,x_mgf_m_aft_of_midship,half_breadth_y_m,z_above_BL_m\n";
  EXPECT_NE(
      errorOf(head + "1,0,1,2\n1,0,x,1\n2,5,1,2\n2,5,1,1\n").find("t.csv:4: 'half_breadth_y_m'"),
      std::string::npos);
  EXPECT_NE(
      errorOf(head + "1,0,-1,2\n1,0,1,1\n").find("'half_breadth_y_m': half-breadth is negative"),
      std::string::npos);
  EXPECT_NE(errorOf(head + "1,0,1,2\n1,0,1,3\n").find("t.csv:4: 'z_above_BL_m'"),
            std::string::npos);
  EXPECT_NE(errorOf(head + "1,0,1,2\n2,5,1,2\n1,0,1,1\n").find("contiguous"), std::string::npos);
  EXPECT_NE(errorOf(head + "1,0,1,2\n1,0,1,1\n").find("at least two sections"), std::string::npos);
  EXPECT_NE(errorOf(head + "1,0,1,2\n1,0,1,1\n2,5,1,2\n").find("fewer than two points"),
            std::string::npos);
  EXPECT_NE(errorOf("# h\nid,y\n1,2\n").find("t.csv:2: 'mgf_section_id': missing column"),
            std::string::npos);
  EXPECT_NE(errorOf("").find("no column header"), std::string::npos);
  try {
    readSectionOffsets("/nonexistent/offsets.csv");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/offsets.csv");
  }
}

TEST(Offsets, NonsenseDraftOrPanelsAreRejected) {
  const SectionOffsets o = readSectionOffsets(test::sourcePath(kS175));
  auto keyOf = [&](double draft, int panels) {
    try {
      makeOffsetsHull(o, draft, panels);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(keyOf(0.0, 1000), "draft");
  EXPECT_EQ(keyOf(11.0, 1000), "draft");
  EXPECT_EQ(keyOf(9.5, 3), "panels");
}

// Found by fuzz_offsets (tests/data/README.md): a damaged S175 table with a half breadth of
// 200 m at the deck of its bow section asked for tens of thousands of rows above the waterline
// (millions of vertices before the weld merged them: 9 s in a release build, 41 s under the
// fuzzer). The dry part has at most four times the wet part's rows: 1 s in a release build.
TEST(Offsets, AWideDeckOnANarrowHullStaysWithinThePanelBudget) {
  // The second: a deck breadth of 828 km, whose panels across the ends numbered millions.
  for (const char* name :
       {"fuzz/offsets_wide_deck_timeout.csv", "fuzz/offsets_wide_deck_across_timeout.csv"}) {
    const SectionOffsets o = readSectionOffsets(test::dataPath(name));
    double top = 0.0;
    for (const OffsetSection& s : o.sections)
      for (const double z : s.z)
        top = std::max(top, z);
    try {
      const Mesh m = makeOffsetsHull(o, 0.6 * top, 200);
      EXPECT_LT(m.faceCount(), 20u * 200u) << name;
    } catch (const InputError& e) {
      SUCCEED() << e.what();
    }
  }
}

}  // namespace
}  // namespace seaway::geometry
