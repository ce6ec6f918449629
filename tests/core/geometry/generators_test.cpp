#include "seaway/geometry/generators.h"

#include <cmath>
#include <set>
#include <string>
#include <tuple>

#include "seaway/error.h"
#include "seaway/geometry/diagnosis.h"
#include "seaway_test.h"
#include "submerged_part.h"

namespace seaway::geometry {
namespace {

using test::submergedPart;

// A value of the analytic reference table: the row whose case and quantity match and whose
// parameters start with the given text.
double reference(const std::string& caseName, const std::string& params,
                 const std::string& quantity) {
  static const test::CsvTable table =
      test::readCsv(test::dataPath("reference/analytic_hydrostatics.csv"));
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    if (table.text(r, "case") == caseName && table.text(r, "quantity") == quantity &&
        table.text(r, "parameters").rfind(params, 0) == 0) {
      return table.number(r, "value");
    }
  }
  ADD_FAILURE() << "no reference " << caseName << " " << params << " " << quantity;
  return 0.0;
}

// A closed generated mesh: watertight, outward, no degenerate or duplicate faces.
void expectClean(const Mesh& m) {
  const MeshDiagnosis d = diagnose(m);
  EXPECT_TRUE(d.watertight);
  EXPECT_EQ(d.boundaryEdges, 0u);
  EXPECT_EQ(d.nonManifoldEdges, 0u);
  EXPECT_EQ(d.inconsistentEdges, 0u);
  EXPECT_EQ(d.degenerateFaces, 0u);
  EXPECT_EQ(d.duplicateFaces, 0u);
  EXPECT_EQ(d.unreferencedVertices, 0u);
  EXPECT_EQ(d.components, 1u);
  EXPECT_GT(d.signedVolume, 0.0);
  EXPECT_TRUE(d.clean());
}

// Every vertex has its mirror image in y = 0 (to round-off).
void expectPortStarboardSymmetric(const Mesh& m) {
  std::set<std::tuple<long long, long long, long long>> keys;
  auto key = [](const Vec3& p, double ySign) {
    return std::make_tuple(std::llround(p.x() * 1e6), std::llround(ySign * p.y() * 1e6),
                           std::llround(p.z() * 1e6));
  };
  for (const Vec3& p : m.vertices())
    keys.insert(key(p, 1.0));
  for (const Vec3& p : m.vertices())
    EXPECT_TRUE(keys.count(key(p, -1.0))) << p.transpose();
}

TEST(Generators, BoxIsExactAndClosed) {
  const Mesh m = makeBox(100, 20, 5, 8, 2000);
  expectClean(m);
  expectPortStarboardSymmetric(m);
  EXPECT_NEAR(diagnose(m).signedVolume, 100 * 20 * 8, 1e-6);
  const auto s = submergedPart(m);
  EXPECT_EQ(s.crossingFaces, 0);
  EXPECT_NEAR(s.facesBelow, 2000, 400);
  EXPECT_REL_NEAR(s.volume, reference("box_barge", "L=100", "volume_m3"), 1e-12);
  EXPECT_REL_NEAR(-s.centre.z(), 5.0 - reference("box_barge", "L=100", "KB_m"), 1e-12);
  EXPECT_REL_NEAR(s.waterplaneArea, reference("box_barge", "L=100", "Awp_m2"), 1e-12);
  EXPECT_REL_NEAR(s.inertiaT, reference("box_barge", "L=100", "IT_m4"), 1e-9);
  EXPECT_REL_NEAR(s.inertiaL, reference("box_barge", "L=100", "IL_m4"), 1e-9);
  const BoundingBox b = m.bounds();
  EXPECT_DOUBLE_EQ(b.min.z(), -5.0);
  EXPECT_DOUBLE_EQ(b.max.z(), 3.0);
  EXPECT_DOUBLE_EQ(b.max.x(), 50.0);
  EXPECT_DOUBLE_EQ(b.min.y(), -10.0);
}

TEST(Generators, BoxDeckOnTheWaterlineIsAllowed) {
  const Mesh m = makeBox(10, 4, 2, 2, 100);
  expectClean(m);
  EXPECT_NEAR(diagnose(m).signedVolume, 80.0, 1e-9);
}

TEST(Generators, SpherePointsOnTheSurfaceAndSecondOrderVolume) {
  const double r = 1.0;
  double previous = 0.0;
  for (const int panels : {400, 1600, 6400}) {
    const Mesh m = makeSphere(r, panels);
    expectClean(m);
    for (const Vec3& p : m.vertices())
      EXPECT_NEAR(p.norm(), r, 1e-14);
    const double err = std::abs(diagnose(m).signedVolume - 4.0 / 3.0 * kPi) / (4.0 / 3.0 * kPi);
    // Halving h (4x panels) divides an O(h^2) error by about 4.
    if (previous > 0.0) {
      EXPECT_GT(previous / err, 3.5);
      EXPECT_LT(previous / err, 4.5);
    }
    previous = err;
  }
  EXPECT_LT(previous, 2e-3);
}

TEST(Generators, SphereHalfImmersedMatchesReference) {
  const Mesh m = makeSphere(1.0, 4000);
  expectPortStarboardSymmetric(m);
  const auto s = submergedPart(m);
  EXPECT_EQ(s.crossingFaces, 0);
  EXPECT_NEAR(s.facesBelow, 4000, 800);
  EXPECT_REL_NEAR(s.volume, reference("sphere", "R=1, draft d=1.0", "volume_m3"), 2e-3);
  EXPECT_REL_NEAR(1.0 + s.centre.z(), reference("sphere", "R=1, draft d=1.0", "KB_m_above_bottom"),
                  2e-3);
  EXPECT_REL_NEAR(s.waterplaneArea, reference("sphere", "R=1, draft d=1.0", "Awp_m2"), 2e-3);
  EXPECT_REL_NEAR(1.0 + s.centre.z() + s.inertiaT / s.volume,
                  reference("sphere", "R=1, draft d=1.0", "KM_m_above_bottom"), 2e-3);
  EXPECT_NEAR(s.centre.y(), 0.0, 1e-12);
}

TEST(Generators, HemisphereIsOpenAtTheWaterline) {
  const Mesh m = makeHemisphere(2.0, 1000);
  const MeshDiagnosis d = diagnose(m);
  EXPECT_FALSE(d.watertight);
  EXPECT_EQ(d.boundaryLoops, 1u);
  EXPECT_GT(d.boundaryEdges, 8u);
  EXPECT_EQ(d.nonManifoldEdges, 0u);
  EXPECT_EQ(d.inconsistentEdges, 0u);
  EXPECT_EQ(d.degenerateFaces, 0u);
  EXPECT_DOUBLE_EQ(d.bounds.max.z(), 0.0);
  EXPECT_REL_NEAR(d.openVolume, 2.0 / 3.0 * kPi * 8.0, 6e-3);
  for (const Vec3& p : m.vertices())
    EXPECT_NEAR(p.norm(), 2.0, 1e-14);
  EXPECT_NEAR(static_cast<double>(m.faceCount()), 1000, 200);
  EXPECT_REL_NEAR(submergedPart(m).volume, 2.0 / 3.0 * kPi * 8.0, 6e-3);
}

TEST(Generators, VerticalCylinderMatchesReference) {
  const Mesh m = makeVerticalCylinder(1.0, 2.0, 1.0, 3000);
  expectClean(m);
  expectPortStarboardSymmetric(m);
  const auto s = submergedPart(m);
  EXPECT_EQ(s.crossingFaces, 0);
  EXPECT_NEAR(s.facesBelow, 3000, 900);
  EXPECT_REL_NEAR(s.volume, reference("vertical_cylinder", "a=1,T=2", "volume_m3"), 2e-3);
  EXPECT_REL_NEAR(2.0 + s.centre.z(), reference("vertical_cylinder", "a=1,T=2", "KB_m"), 1e-9);
  EXPECT_REL_NEAR(s.inertiaT / s.volume, reference("vertical_cylinder", "a=1,T=2", "BM_m"), 4e-3);
  for (const Vec3& p : m.vertices()) {
    const double rho = std::hypot(p.x(), p.y());
    if (p.z() > -2.0 && p.z() < 1.0) {
      EXPECT_NEAR(rho, 1.0, 1e-14);
    }
    EXPECT_LE(rho, 1.0 + 1e-14);
  }
  EXPECT_DOUBLE_EQ(m.bounds().max.z(), 1.0);
}

TEST(Generators, HorizontalCylinderMatchesReferenceAtThreeDrafts) {
  for (const double draft : {0.5, 1.0, 1.5}) {
    const std::string params = "R=1,L=10, draft d=" + std::to_string(draft).substr(0, 3);
    const Mesh m = makeHorizontalCylinder(1.0, 10.0, draft, 3000);
    expectClean(m);
    expectPortStarboardSymmetric(m);
    const auto s = submergedPart(m);
    EXPECT_EQ(s.crossingFaces, 0);
    const std::string volumeParams =
        "R=1,L=10 axis along x, draft d=" + std::to_string(draft).substr(0, 3);
    EXPECT_REL_NEAR(s.volume, reference("horizontal_cylinder", volumeParams, "volume_m3"), 3e-3);
    EXPECT_REL_NEAR(draft + s.centre.z(),
                    reference("horizontal_cylinder", params, "KB_m_above_bottom"), 3e-3);
    EXPECT_REL_NEAR(draft + s.centre.z() + s.inertiaT / s.volume,
                    reference("horizontal_cylinder", params, "KMt_m_above_bottom"), 3e-3);
    EXPECT_NEAR(m.bounds().min.z(), -draft, 1e-12);
  }
  // Fully immersed, touching the surface.
  expectClean(makeHorizontalCylinder(1.0, 10.0, 2.0, 500));
}

TEST(Generators, WigleyFamilyMatchesJourneeCoefficients) {
  const double l = 100, b = 10, t = 6.25;
  struct Form {
    std::string caseName;
    std::string params;
    std::array<double, 3> a;
  };
  for (const Form& f :
       {Form{"wigley classic Wigley", "a1,a2,a3=(0, 0, 0)", {0, 0, 0}},
        Form{"wigley Journee Wigley I/II/III form", "a1,a2,a3=(0.2, 0, 1)", {0.2, 0, 1}},
        Form{"wigley Journee Wigley IV form", "a1,a2,a3=(0.6, 1, 1)", {0.6, 1, 1}}}) {
    const Mesh m = makeWigley(l, b, t, 10.0, f.a, 6000);
    expectClean(m);
    expectPortStarboardSymmetric(m);
    const auto s = submergedPart(m);
    EXPECT_EQ(s.crossingFaces, 0);
    EXPECT_NEAR(s.facesBelow, 6000, 1500);
    EXPECT_REL_NEAR(s.volume / (l * b * t), reference(f.caseName, f.params, "Cb"), 3e-3);
    EXPECT_REL_NEAR(s.waterplaneArea / (l * b), reference(f.caseName, f.params, "Cwp"), 2e-3);
    EXPECT_REL_NEAR(1.0 + s.centre.z() / t, reference(f.caseName, f.params, "KB_over_T"), 2e-3);
    EXPECT_REL_NEAR(s.inertiaT / (l * b * b * b / 12),
                    reference(f.caseName, f.params, "IT_over_LB3_12"), 3e-3);
    EXPECT_REL_NEAR(s.inertiaL / (b * l * l * l / 12),
                    reference(f.caseName, f.params, "IL_over_BL3_12"), 3e-3);
    const BoundingBox box = m.bounds();
    EXPECT_DOUBLE_EQ(box.min.z(), -t);
    EXPECT_DOUBLE_EQ(box.max.z(), 10.0 - t);
    EXPECT_DOUBLE_EQ(box.max.x(), 50.0);
    EXPECT_NEAR(box.max.y(), 5.0, 1e-12);
  }
}

TEST(Generators, WigleyVolumeConvergesAtSecondOrder) {
  const double exact = 4.0 / 9.0 * 100 * 10 * 6.25;
  const double e1 =
      std::abs(submergedPart(makeWigley(100, 10, 6.25, 8, {0, 0, 0}, 500)).volume - exact);
  const double e2 =
      std::abs(submergedPart(makeWigley(100, 10, 6.25, 8, {0, 0, 0}, 2000)).volume - exact);
  EXPECT_GT(e1 / e2, 3.0);
}

TEST(Generators, S175HasTheVeresDisplacement) {
  const Mesh m = makeS175(4000);
  expectClean(m);
  expectPortStarboardSymmetric(m);
  const auto s = submergedPart(m);
  EXPECT_EQ(s.crossingFaces, 0);
  EXPECT_NEAR(s.facesBelow, 4000, 1000);
  // VERES at T = 9.5 m (file header): 24609.62 t at rho = 1.025 t/m3, KB 5.207 m.
  EXPECT_REL_NEAR(s.volume, 24609.62 / 1.025, 5e-3);
  EXPECT_REL_NEAR(9.5 + s.centre.z(), 5.207, 1e-2);
  const BoundingBox b = m.bounds();
  EXPECT_NEAR(b.min.z(), -9.5, 1e-9);
  EXPECT_NEAR(b.max.z(), 1.5, 1e-9);
  EXPECT_NEAR(b.max.x(), 87.5, 1e-9);
  EXPECT_NEAR(b.min.x(), -89.1625, 1e-9);
  EXPECT_NEAR(b.max.y(), 12.7, 1e-9);
}

TEST(Generators, NonsenseParametersNameTheirKey) {
  auto keyOf = [](auto&& make) {
    try {
      make();
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(keyOf([] { makeSphere(-1, 100); }), "radius");
  EXPECT_EQ(keyOf([] { makeHemisphere(0, 100); }), "radius");
  EXPECT_EQ(keyOf([] { makeSphere(1, 7); }), "panels");
  EXPECT_EQ(keyOf([] { makeBox(100, 20, 9, 8, 100); }), "draft");
  EXPECT_EQ(keyOf([] { makeBox(100, -20, 5, 8, 100); }), "beam");
  EXPECT_EQ(keyOf([] { makeBox(std::nan(""), 20, 5, 8, 100); }), "length");
  EXPECT_EQ(keyOf([] { makeVerticalCylinder(1, 2, -1, 100); }), "freeboard");
  EXPECT_EQ(keyOf([] { makeHorizontalCylinder(1, 10, 2.5, 100); }), "draft");
  EXPECT_EQ(keyOf([] { makeWigley(100, 10, 6, 8, {-2, 0, 0}, 100); }), "coefficients");
  EXPECT_EQ(keyOf([] { makeWigley(100, 10, 6, 5, {0, 0, 0}, 100); }), "draft");
  EXPECT_EQ(keyOf([] { makeS175(0); }), "panels");
}

// Dimensions out of proportion to each other are refused before the panels are laid out (a
// box 1e6 m deep once filled the memory with topside panels), and a dimension too small to
// resolve gives an error, not an empty hull.
TEST(Generators, DimensionsOutOfProportionAreRefused) {
  auto message = [](auto&& make) {
    try {
      make();
    } catch (const InputError& e) {
      return std::string(e.detail());
    }
    return std::string("no error");
  };
  const std::string kProportion = "out of proportion";
  EXPECT_NE(message([] { makeBox(100, 20, 5, 1e6, 2000); }).find(kProportion), std::string::npos);
  EXPECT_NE(message([] { makeBox(100, 20, 5, 1e300, 2000); }).find(kProportion), std::string::npos);
  EXPECT_NE(message([] { makeBox(1e6, 1, 1, 2, 2000); }).find(kProportion), std::string::npos);
  EXPECT_NE(message([] { makeBox(1e-300, 1, 1, 2, 2000); }).find(kProportion), std::string::npos);
  EXPECT_NE(message([] { makeVerticalCylinder(5, 5, 1e6, 2000); }).find(kProportion),
            std::string::npos);
  EXPECT_NE(message([] { makeHorizontalCylinder(1, 1e6, 1, 2000); }).find(kProportion),
            std::string::npos);
  EXPECT_NE(message([] {
              makeWigley(100, 10, 5, 1e6, {0, 0, 0}, 2000);
            }).find(kProportion),
            std::string::npos);
  EXPECT_NE(message([] { makeS175(2000, 1e4); }).find(kProportion), std::string::npos);
  // Deep but sensible: a box of depth 10 drafts and the S175 with a 40 m deck still generate.
  EXPECT_EQ(message([] { makeBox(100, 20, 5, 50, 2000); }), "no error");
  EXPECT_EQ(message([] { makeS175(2000, 40.0); }), "no error");
}

TEST(Generators, SmallestPanelCountsStillGiveClosedMeshes) {
  expectClean(makeBox(1, 1, 0.5, 1, kMinPanels));
  expectClean(makeSphere(1, kMinPanels));
  expectClean(makeVerticalCylinder(1, 1, 0.5, kMinPanels));
  expectClean(makeHorizontalCylinder(1, 4, 1, kMinPanels));
  expectClean(makeWigley(100, 10, 6, 8, {0.2, 0, 1}, kMinPanels));
  expectClean(makeS175(kMinPanels));
}

}  // namespace
}  // namespace seaway::geometry
