// Hydrostatics against published and closed-form references.
//
// Analytic bodies: tests/data/reference/analytic_hydrostatics.csv (textbook closed forms:
// box, sphere segment, cylinders, wall-sided GZ; Wigley family after Journee 1992, "Experiments
// and calculations on four Wigley hullforms", TU Delft report 909). Expected: < 0.1 % on fine
// meshes and O(h^2) convergence under refinement.
// S175: VERES hydrostatics of the ShipX offsets at T = 9.5 m, KG = 9.55 m (header of
// resources/hulls/s175_offsets.csv; the offsets come from Fossen's Marine Systems Simulator).
// KCS: quoted full-scale particulars (resources/hulls/README.md; SIMMAN 2008 and Kim et al.
// 2001, Exp. Fluids 31: Lpp 230 m, B 32.2 m, T 10.8 m, volume 52,030 m3, Cb 0.651, Cm 0.985).

#include <cmath>
#include <string>
#include <vector>

#include "seaway/geometry/generators.h"
#include "seaway/geometry/hydrostatics.h"
#include "seaway/geometry/mesh_io.h"
#include "seaway_test.h"

namespace seaway::geometry {
namespace {

// Reference values of analytic_hydrostatics.csv.
class AnalyticReference {
 public:
  AnalyticReference()
      : m_table(test::readCsv(test::dataPath("reference/analytic_hydrostatics.csv"))) {}

  // The value of a quantity in the first row whose case starts with caseName and whose
  // parameters contain params.
  double value(const std::string& caseName, const std::string& params,
               const std::string& quantity) const {
    for (std::size_t i = 0; i < m_table.rows.size(); ++i) {
      if (m_table.text(i, "case").rfind(caseName, 0) == 0 &&
          m_table.text(i, "parameters").find(params) != std::string::npos &&
          m_table.text(i, "quantity") == quantity) {
        return m_table.number(i, "value");
      }
    }
    ADD_FAILURE() << "no reference " << caseName << " / " << params << " / " << quantity;
    return std::nan("");
  }

 private:
  test::CsvTable m_table;
};

const AnalyticReference& reference() {
  static const AnalyticReference ref;
  return ref;
}

Hydrostatics atDesign(const Mesh& mesh, const HydrostaticsOptions& opt = {}) {
  return hydrostatics(mesh, {designDraft(mesh), 0.0, 0.0}, opt);
}

// Observed order of convergence from errors at mesh sizes h and h / 2.
double observedOrder(double coarse, double fine) {
  return std::log2(coarse / fine);
}

TEST(HydrostaticsVerification, BoxBarge) {
  const AnalyticReference& ref = reference();
  const std::string p = "L=100,B=20,T=5";
  HydrostaticsOptions opt;
  opt.kg = 6.0;
  const Hydrostatics h = atDesign(makeBox(100.0, 20.0, 5.0, 12.0, 800), opt);
  // The box is exact for a panel mesh: only rounding remains.
  const double tol = 1e-9;
  EXPECT_REL_NEAR(h.volume, ref.value("box_barge", p, "volume_m3"), tol);
  EXPECT_REL_NEAR(h.kb, ref.value("box_barge", p, "KB_m"), tol);
  EXPECT_REL_NEAR(h.waterplaneArea, ref.value("box_barge", p, "Awp_m2"), tol);
  EXPECT_REL_NEAR(h.it, ref.value("box_barge", p, "IT_m4"), tol);
  EXPECT_REL_NEAR(h.il, ref.value("box_barge", p, "IL_m4"), tol);
  EXPECT_REL_NEAR(h.bmt, ref.value("box_barge", p, "BMt_m"), tol);
  EXPECT_REL_NEAR(h.bml, ref.value("box_barge", p, "BMl_m"), tol);
  EXPECT_REL_NEAR(h.gmt, ref.value("box_barge", p, "GMt_m"), tol);
  EXPECT_REL_NEAR(h.gml, ref.value("box_barge", p, "GMl_m"), tol);
  EXPECT_REL_NEAR(h.restoring(2, 2), ref.value("box_barge", p, "C33_N_per_m"), tol);
  EXPECT_REL_NEAR(h.restoring(3, 3), ref.value("box_barge", p, "C44_Nm_per_rad"), tol);
  EXPECT_REL_NEAR(h.restoring(4, 4), ref.value("box_barge", p, "C55_Nm_per_rad"), tol);
}

TEST(HydrostaticsVerification, BoxWallSidedGz) {
  // The reference is the wall-sided formula at constant displacement; the box's trim stays
  // zero by symmetry. Depth 12 m keeps the deck edge (T + B/2 tan 20 deg = 8.6 m) dry and the
  // bilge (T - B/2 tan 20 deg = 1.4 m) immersed.
  const AnalyticReference& ref = reference();
  const Mesh box = makeBox(100.0, 20.0, 5.0, 12.0, 800);
  const double mass = 1025.0 * 100.0 * 20.0 * 5.0;
  const Vec3 cog(0.0, 0.0, -5.0 + 6.0);
  const std::vector<double> degs{5.0, 10.0, 15.0, 20.0};
  std::vector<double> heels;
  for (double d : degs)
    heels.push_back(deg2rad(d));
  const std::vector<GzPoint> gz = gzCurve(box, mass, cog, heels);
  ASSERT_EQ(gz.size(), degs.size());
  for (std::size_t i = 0; i < degs.size(); ++i) {
    const std::string p = "phi=" + std::to_string(static_cast<int>(degs[i])) + " deg";
    ASSERT_TRUE(gz[i].converged) << p;
    EXPECT_REL_NEAR(gz[i].gz, ref.value("box_barge", p, "GZ_m"), 0.005);
    EXPECT_NEAR(gz[i].trim, 0.0, 1e-9);
  }
}

TEST(HydrostaticsVerification, SphereAtThreeDrafts) {
  const AnalyticReference& ref = reference();
  const Mesh sphere = makeSphere(1.0, 20000);
  for (const char* d : {"0.5", "1.0", "1.5"}) {
    const std::string p = std::string("draft d=") + d;
    const Hydrostatics h = hydrostatics(sphere, {std::stod(d), 0.0, 0.0});
    EXPECT_REL_NEAR(h.volume, ref.value("sphere", p, "volume_m3"), 1e-3) << p;
    EXPECT_REL_NEAR(h.kb, ref.value("sphere", p, "KB_m_above_bottom"), 1e-3) << p;
    EXPECT_REL_NEAR(h.waterplaneArea, ref.value("sphere", p, "Awp_m2"), 1e-3) << p;
    EXPECT_REL_NEAR(h.kmt, ref.value("sphere", p, "KM_m_above_bottom"), 1e-3) << p;
    EXPECT_REL_NEAR(h.kml, ref.value("sphere", p, "KM_m_above_bottom"), 1e-3) << p;
  }
}

TEST(HydrostaticsVerification, VerticalCylinder) {
  const AnalyticReference& ref = reference();
  const std::string p = "a=1,T=2";
  HydrostaticsOptions opt;
  opt.kg = 0.5;
  const Hydrostatics h = atDesign(makeVerticalCylinder(1.0, 2.0, 1.0, 8000), opt);
  EXPECT_REL_NEAR(h.volume, ref.value("vertical_cylinder", p, "volume_m3"), 1e-3);
  EXPECT_REL_NEAR(h.kb, ref.value("vertical_cylinder", p, "KB_m"), 1e-3);
  EXPECT_REL_NEAR(h.bmt, ref.value("vertical_cylinder", p, "BM_m"), 1e-3);
  EXPECT_REL_NEAR(h.bml, ref.value("vertical_cylinder", p, "BM_m"), 1e-3);
  EXPECT_REL_NEAR(h.restoring(2, 2), ref.value("vertical_cylinder", p, "C33_N_per_m"), 1e-3);
  EXPECT_REL_NEAR(h.gmt, ref.value("vertical_cylinder", "KG=0.5", "GM_m"), 1e-3);
}

TEST(HydrostaticsVerification, HorizontalCylinderAtThreeDrafts) {
  const AnalyticReference& ref = reference();
  for (const char* d : {"0.5", "1.0", "1.5"}) {
    const std::string p = std::string("draft d=") + d;
    const Hydrostatics h = atDesign(makeHorizontalCylinder(1.0, 10.0, std::stod(d), 8000));
    EXPECT_REL_NEAR(h.volume, ref.value("horizontal_cylinder", p, "volume_m3"), 1e-3) << p;
    EXPECT_REL_NEAR(h.kb, ref.value("horizontal_cylinder", p, "KB_m_above_bottom"), 1e-3) << p;
    EXPECT_REL_NEAR(h.kmt, ref.value("horizontal_cylinder", p, "KMt_m_above_bottom"), 1e-3) << p;
  }
}

// Wigley hulls: L/B = 10, B/T = 1.6 (the usual proportions; the references are ratios).
void checkWigley(const std::string& caseName, const std::array<double, 3>& a) {
  const AnalyticReference& ref = reference();
  const double l = 100.0, b = 10.0, t = 6.25;
  const std::string p = "a1,a2,a3=(" + caseName + ")";
  const Hydrostatics h = atDesign(makeWigley(l, b, t, 10.0, a, 20000));
  EXPECT_REL_NEAR(h.cb, ref.value("wigley", p, "Cb"), 1e-3) << p;
  EXPECT_REL_NEAR(h.cw, ref.value("wigley", p, "Cwp"), 1e-3) << p;
  EXPECT_REL_NEAR(h.cm, ref.value("wigley", p, "Cm"), 1e-3) << p;
  EXPECT_REL_NEAR(h.cp, ref.value("wigley", p, "Cp"), 1e-3) << p;
  EXPECT_REL_NEAR(h.kb / t, ref.value("wigley", p, "KB_over_T"), 1e-3) << p;
  EXPECT_REL_NEAR(h.it / (l * b * b * b / 12.0), ref.value("wigley", p, "IT_over_LB3_12"), 1e-3)
      << p;
  EXPECT_REL_NEAR(h.il / (b * l * l * l / 12.0), ref.value("wigley", p, "IL_over_BL3_12"), 1e-3)
      << p;
  // Fore-aft symmetric: LCB at midship up to the discretisation (quads split one way).
  EXPECT_NEAR(h.lcb, 0.0, 1e-4 * l);
  EXPECT_NEAR(h.tcb, 0.0, 1e-9 * l);
}

TEST(HydrostaticsVerification, WigleyClassic) {
  checkWigley("0, 0, 0", {0.0, 0.0, 0.0});
}
TEST(HydrostaticsVerification, WigleyJourneeI) {
  checkWigley("0.2, 0, 1", {0.2, 0.0, 1.0});
}
TEST(HydrostaticsVerification, WigleyJourneeIV) {
  checkWigley("0.6, 1, 1", {0.6, 1.0, 1.0});
}

TEST(HydrostaticsVerification, ErrorsFallAsHSquared) {
  // Four times the panels halve the panel size h.
  const AnalyticReference& ref = reference();
  const int panels[3] = {1000, 4000, 16000};
  double sphereErr[3], wigleyErr[3], cylErr[3];
  const double sphereV = ref.value("sphere", "draft d=0.5", "volume_m3");
  const double wigleyCb = ref.value("wigley", "(0.2, 0, 1)", "Cb");
  const double cylV = ref.value("horizontal_cylinder", "draft d=0.5", "volume_m3");
  for (int i = 0; i < 3; ++i) {
    sphereErr[i] =
        test::relErr(hydrostatics(makeSphere(1.0, panels[i]), {0.5, 0.0, 0.0}).volume, sphereV);
    wigleyErr[i] = test::relErr(
        atDesign(makeWigley(100.0, 10.0, 6.25, 10.0, {0.2, 0.0, 1.0}, panels[i])).cb, wigleyCb);
    cylErr[i] =
        test::relErr(atDesign(makeHorizontalCylinder(1.0, 10.0, 0.5, panels[i])).volume, cylV);
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(observedOrder(sphereErr[i], sphereErr[i + 1]), 1.6)
        << "sphere " << sphereErr[i] << " -> " << sphereErr[i + 1];
    EXPECT_GT(observedOrder(wigleyErr[i], wigleyErr[i + 1]), 1.6)
        << "wigley " << wigleyErr[i] << " -> " << wigleyErr[i + 1];
    EXPECT_GT(observedOrder(cylErr[i], cylErr[i + 1]), 1.6)
        << "cylinder " << cylErr[i] << " -> " << cylErr[i + 1];
  }
}

TEST(HydrostaticsVerification, S175AgainstVeres) {
  // VERES (input.hyd) at T = 9.5 m, rho = 1.025 t/m3: displacement 24609.62 t, KB 5.207 m,
  // LCB 2.547 m aft of Lpp/2, Cb 0.569, GMt 0.996 m and GMl 204.436 m with VCG 9.55 m.
  HydrostaticsOptions opt;
  opt.kg = 9.55;
  opt.lpp = 175.0;
  const Mesh hull = makeS175(12000);
  const Hydrostatics h = atDesign(hull, opt);
  EXPECT_NEAR(h.position.draft, 9.5, 1e-3);
  EXPECT_REL_NEAR(h.displacement / 1000.0, 24609.62, 0.003);
  EXPECT_REL_NEAR(h.kb, 5.207, 0.003);
  EXPECT_NEAR(h.gmt, 0.996, 0.01);
  EXPECT_REL_NEAR(h.gml, 204.436, 0.01);
  EXPECT_NEAR(h.lcb, -2.547, 0.1);
  EXPECT_NEAR(h.cb, 0.569, 0.003);
  EXPECT_LT(h.closureError, 1e-6 * h.wettedArea);
}

TEST(HydrostaticsVerification, S175EquilibriumReturnsToDesignDraft) {
  // Free floating with the design displacement and G above the design B: upright, even keel
  // (as the design condition defines the LCG), at T = 9.5 m.
  HydrostaticsOptions opt;
  opt.kg = 9.55;
  const Mesh hull = makeS175(12000);
  const Hydrostatics h = atDesign(hull, opt);
  const Equilibrium e = equilibrium(hull, h.displacement, h.centreOfGravity);
  ASSERT_TRUE(e.converged);
  EXPECT_TRUE(e.stable);
  EXPECT_NEAR(e.position.draft, h.position.draft, 1e-6);
  EXPECT_NEAR(e.position.heel, 0.0, 1e-8);
  EXPECT_NEAR(e.position.trim, 0.0, 1e-8);
}

TEST(HydrostaticsVerification, KcsStlAtDesignDraft) {
  // The STL is in millimetres at model scale 1:37.89 with x from the AP. Its keel is not
  // parallel to z = 0: a least-squares line through the lowest centre-plane points of the flat
  // keel (x from 20 m to 200 m) gives the pitch, and the hull is rotated about midship to
  // even keel before floating it at T = 10.8 m from the keel.
  ImportOptions io;
  io.scale = 37.89 / 1000.0;
  Mesh kcs = importMesh(test::sourcePath("resources/hulls/kcs_model_mm.stl"), io);
  const double lpp = 230.0, xMid = 115.0;
  double n = 0.0, sx = 0.0, sz = 0.0, sxx = 0.0, sxz = 0.0;
  for (const Vec3& p : kcs.vertices()) {
    if (std::abs(p.y()) < 0.3 && p.x() > 20.0 && p.x() < 200.0 && p.z() < -8.0) {
      n += 1.0;
      sx += p.x();
      sz += p.z();
      sxx += p.x() * p.x();
      sxz += p.x() * p.z();
    }
  }
  ASSERT_GT(n, 20.0);
  const double slope = (n * sxz - sx * sz) / (n * sxx - sx * sx);
  const double keelMid = (sz - slope * sx) / n + slope * xMid;
  // The keel rises about 1 deg towards the bow; z = 0 is the waterline at midship.
  EXPECT_NEAR(rad2deg(std::atan(slope)), 1.0, 0.05);
  EXPECT_NEAR(keelMid, -10.8, 0.05);
  // Level the keel: body origin at midship on z = 0, then turn bow down about y.
  kcs.translate(Vec3(-xMid, 0.0, 0.0));
  kcs.transform(rotationEB(0.0, std::atan(slope), 0.0), Vec3::Zero());
  HydrostaticsOptions opt;
  opt.lpp = lpp;
  const Hydrostatics h = hydrostatics(kcs, {10.8, 0.0, 0.0}, opt);
  EXPECT_NEAR(h.zBaseline, keelMid, 0.02);
  EXPECT_REL_NEAR(h.volume, 52030.0, 0.01);
  EXPECT_REL_NEAR(h.cb, 0.651, 0.01);
  EXPECT_REL_NEAR(h.cm, 0.985, 0.01);
  EXPECT_NEAR(h.wettedBeam, 32.2, 0.05);
  EXPECT_NEAR(h.wettedDepth, 10.8, 0.01);
  // Sensible for a container ship: B within 3 % of Lpp from midship, the waterline ahead of
  // the submerged stern and bulb extents, KB a little over half the draft, positive BMt.
  EXPECT_LT(std::abs(h.lcb), 0.03 * lpp);
  EXPECT_GT(h.wettedLength, lpp);
  EXPECT_GT(h.kb / 10.8, 0.5);
  EXPECT_LT(h.kb / 10.8, 0.6);
  EXPECT_GT(h.bmt, 5.0);
  EXPECT_LT(h.bmt, 12.0);
  // The deck and transom openings stay dry; the seams between the surface patches do not
  // match, but they leave almost no gap.
  EXPECT_LT(h.closureError, 1e-4 * h.wettedArea);
}

}  // namespace
}  // namespace seaway::geometry
