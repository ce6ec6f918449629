// Steady and unsteady vortex-lattice method (Katz & Plotkin, Low-Speed Aerodynamics, 2nd ed.,
// 2001, sec. 12.3 and 13.12). See doc/theory/vortex-lattice.md.

#include "seaway/forces/vortex_lattice.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "seaway/error.h"

namespace seaway::forces {
namespace {

constexpr double kFourPi = 4.0 * kPi;
// Core radius (in mean chords) for velocities at the collocation points and bound segments,
// which lie a fraction of a panel from the nearest vortex: small enough not to smooth them.
constexpr double kBoundCore = 1e-6;

// NACA four-digit mean line z/c at chord fraction x (from the leading edge).
double camberLine(double m, double p, double x) {
  if (m <= 0.0)
    return 0.0;
  x = std::clamp(x, 0.0, 1.0);
  if (x < p)
    return m / (p * p) * (2.0 * p * x - x * x);
  return m / ((1.0 - p) * (1.0 - p)) * ((1.0 - 2.0 * p) + 2.0 * p * x - x * x);
}

// Point of the mean surface at chord fraction xi and span parameter eta (in [-1, 1] for a
// symmetric wing, [0, 1] root to tip for a fin), in the undeflected foil frame.
Vec3 surfacePoint(const Planform& pf, double xi, double eta) {
  const bool symmetric = pf.layout == PlanformLayout::kSymmetricWing;
  const double half = symmetric ? 0.5 * pf.span : pf.span;
  const double side = eta < 0.0 ? -1.0 : 1.0;
  const double s = std::abs(eta) * half;
  const double c = pf.rootChord + (pf.tipChord - pf.rootChord) * std::abs(eta);
  const double t = std::tan(pf.sweep);
  const double xLe =
      pf.sweepLine == SweepLine::kLeadingEdge ? -t * s : -0.25 * pf.rootChord - t * s + 0.25 * c;
  const Vec3 along(0.0, side * std::cos(pf.dihedral), std::sin(pf.dihedral));
  const Vec3 up(0.0, -side * std::sin(pf.dihedral), std::cos(pf.dihedral));
  const double zc = c * camberLine(pf.maxCamber, pf.maxCamberPosition, xi);
  return Vec3(xLe - xi * c, 0.0, 0.0) + s * along + zc * up;
}

// Panel edge fractions 0..1 (count + 1 values), uniform or cosine.
std::vector<double> chordStations(int count, Spacing spacing) {
  std::vector<double> x(static_cast<std::size_t>(count) + 1);
  for (int k = 0; k <= count; ++k) {
    const double u = static_cast<double>(k) / count;
    x[static_cast<std::size_t>(k)] =
        spacing == Spacing::kUniform ? u : 0.5 * (1.0 - std::cos(kPi * u));
  }
  return x;
}

// Span parameters (count + 1 values): [-1, 1] for a wing, [0, 1] for a fin (cosine spacing
// clusters at the tips; for a fin only at the tip).
std::vector<double> spanStations(int count, Spacing spacing, PlanformLayout layout) {
  std::vector<double> e(static_cast<std::size_t>(count) + 1);
  for (int k = 0; k <= count; ++k) {
    const double u = static_cast<double>(k) / count;
    double v = 0.0;
    if (layout == PlanformLayout::kSymmetricWing)
      v = spacing == Spacing::kUniform ? 2.0 * u - 1.0 : -std::cos(kPi * u);
    else
      v = spacing == Spacing::kUniform ? u : std::sin(0.5 * kPi * u);
    e[static_cast<std::size_t>(k)] = v;
  }
  return e;
}

// Span parameter of the collocation points of strip j: the midpoint, or with cosine spacing
// the cosine of the mid angle, which makes the cosine lattice converge quickly.
double spanMidpoint(int j, int count, Spacing spacing, PlanformLayout layout) {
  const double u = (j + 0.5) / count;
  if (spacing == Spacing::kUniform)
    return layout == PlanformLayout::kSymmetricWing ? 2.0 * u - 1.0 : u;
  return layout == PlanformLayout::kSymmetricWing ? -std::cos(kPi * u) : std::sin(0.5 * kPi * u);
}

}  // namespace

Vec3 vortexSegmentVelocity(const Vec3& p, const Vec3& a, const Vec3& b, double rc2) {
  const Vec3 r1 = p - a;
  const Vec3 r2 = p - b;
  const Vec3 r0 = b - a;
  const double n1 = r1.norm();
  const double n2 = r2.norm();
  const double l2 = r0.squaredNorm();
  const Vec3 c = r1.cross(r2);
  const double den = c.squaredNorm() + rc2 * l2;
  if (n1 < 1e-12 || n2 < 1e-12 || den < 1e-300)
    return Vec3::Zero();
  const double k = r0.dot(r1 / n1 - r2 / n2) / (kFourPi * den);
  return k * c;
}

Vec3 vortexRingVelocity(const Vec3& p, const Vec3& p0, const Vec3& p1, const Vec3& p2,
                        const Vec3& p3, double rc2) {
  return vortexSegmentVelocity(p, p0, p1, rc2) + vortexSegmentVelocity(p, p1, p2, rc2) +
         vortexSegmentVelocity(p, p2, p3, rc2) + vortexSegmentVelocity(p, p3, p0, rc2);
}

double Planform::area() const {
  return span * 0.5 * (rootChord + tipChord);
}

double Planform::aspectRatio() const {
  return span * span / area();
}

double Planform::meanChord() const {
  return area() / span;
}

VortexLatticeSurface::VortexLatticeSurface(const Planform& planform,
                                           const LatticeOptions& lattice) {
  configure(planform, lattice);
}

LatticeGeometry latticeGeometry(const Planform& planform, const LatticeOptions& lattice) {
  // Check the input.
  const auto finitePositive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!finitePositive(planform.span))
    throw InputError("the span must be positive", "", 0, "span");
  if (!finitePositive(planform.rootChord))
    throw InputError("the root chord must be positive", "", 0, "chord");
  if (!finitePositive(planform.tipChord))
    throw InputError("the tip chord must be positive", "", 0, "tip-chord");
  if (!std::isfinite(planform.sweep) || std::abs(planform.sweep) >= deg2rad(80.0))
    throw InputError("the sweep must lie between -80 and 80 deg", "", 0, "sweep");
  if (!std::isfinite(planform.dihedral) || std::abs(planform.dihedral) >= deg2rad(80.0))
    throw InputError("the dihedral must lie between -80 and 80 deg", "", 0, "dihedral");
  if (!(planform.maxCamber >= 0.0 && planform.maxCamber <= 0.2))
    throw InputError("the camber must lie between 0 and 0.2 chords", "", 0, "camber");
  if (!(planform.maxCamberPosition > 0.0 && planform.maxCamberPosition < 1.0))
    throw InputError("the camber position must lie strictly between 0 and 1", "", 0,
                     "camber-position");
  if (lattice.spanwise < 1 || lattice.spanwise > 500)
    throw InputError("the spanwise panel count must lie between 1 and 500", "", 0, "spanwise");
  if (lattice.chordwise < 1 || lattice.chordwise > 100)
    throw InputError("the chordwise panel count must lie between 1 and 100", "", 0, "chordwise");
  if (lattice.maxWakeRows < 1 || lattice.maxWakeRows > 100000)
    throw InputError("the wake must keep between 1 and 100000 rows", "", 0, "wake-rows");
  if (!(lattice.coreRadius > 0.0 && lattice.coreRadius < 1.0))
    throw InputError("the core radius must lie between 0 and 1 mean chords", "", 0, "core-radius");
  if (!finitePositive(lattice.density))
    throw InputError("the density must be positive", "", 0, "density");
  if (!std::isfinite(lattice.hingeChord))
    throw InputError("the hinge position must be finite", "", 0, "hinge");

  LatticeGeometry g;
  const int n = lattice.spanwise;
  const int m = lattice.chordwise;
  const int np = n * m;
  g.spanwise = n;
  g.chordwise = m;
  g.boundCore2 = std::pow(kBoundCore * planform.meanChord(), 2);
  const std::vector<double> xi = chordStations(m, lattice.chordSpacing);
  const std::vector<double> eta = spanStations(n, lattice.spanSpacing, planform.layout);

  // Ring vertices a quarter panel behind the panel edges (K&P sec. 12.3).
  g.rings.assign(static_cast<std::size_t>((m + 1) * (n + 1)), Vec3::Zero());
  for (int i = 0; i <= m; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    const double x =
        i < m ? xi[ui] + 0.25 * (xi[ui + 1] - xi[ui]) : 1.0 + 0.25 * (xi[ui] - xi[ui - 1]);
    for (int j = 0; j <= n; ++j)
      g.rings[static_cast<std::size_t>(i * (n + 1) + j)] =
          surfacePoint(planform, x, eta[static_cast<std::size_t>(j)]);
  }
  // Collocation points at the three-quarter panel points, normals and areas from the panel
  // corners.
  g.colloc.assign(static_cast<std::size_t>(np), Vec3::Zero());
  g.normal.assign(static_cast<std::size_t>(np), Vec3::Zero());
  g.area.assign(static_cast<std::size_t>(np), 0.0);
  for (int i = 0; i < m; ++i) {
    const std::size_t ui = static_cast<std::size_t>(i);
    for (int j = 0; j < n; ++j) {
      const std::size_t uj = static_cast<std::size_t>(j);
      const std::size_t k = static_cast<std::size_t>(i * n + j);
      const double etaMid = spanMidpoint(j, n, lattice.spanSpacing, planform.layout);
      g.colloc[k] = surfacePoint(planform, xi[ui] + 0.75 * (xi[ui + 1] - xi[ui]), etaMid);
      const Vec3 c00 = surfacePoint(planform, xi[ui], eta[uj]);
      const Vec3 c01 = surfacePoint(planform, xi[ui], eta[uj + 1]);
      const Vec3 c10 = surfacePoint(planform, xi[ui + 1], eta[uj]);
      const Vec3 c11 = surfacePoint(planform, xi[ui + 1], eta[uj + 1]);
      const Vec3 nv = (c01 - c10).cross(c11 - c00);
      g.area[k] = 0.5 * nv.norm();
      g.normal[k] = nv.normalized();
    }
  }
  return g;
}

Eigen::MatrixXd boundInfluenceMatrix(const LatticeGeometry& g) {
  const int n = g.spanwise;
  const int m = g.chordwise;
  const int np = n * m;
  Eigen::MatrixXd a(np, np);
  for (int k = 0; k < np; ++k) {
    const Vec3& p = g.colloc[static_cast<std::size_t>(k)];
    const Vec3& nk = g.normal[static_cast<std::size_t>(k)];
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j)
        a(k, i * n + j) =
            vortexRingVelocity(p, g.ringVertex(i, j + 1), g.ringVertex(i, j),
                               g.ringVertex(i + 1, j), g.ringVertex(i + 1, j + 1), g.boundCore2)
                .dot(nk);
    }
  }
  return a;
}

void VortexLatticeSurface::configure(const Planform& planform, const LatticeOptions& lattice) {
  LatticeGeometry g = latticeGeometry(planform, lattice);
  m_planform = planform;
  m_lattice = lattice;
  m_n = lattice.spanwise;
  m_m = lattice.chordwise;
  m_core = lattice.coreRadius * planform.meanChord();
  m_boundCore2 = g.boundCore2;
  const int np = m_n * m_m;
  // Bound influence matrix: normal velocity at collocation point k from unit ring l.
  m_aBound = boundInfluenceMatrix(g);
  m_ring0 = std::move(g.rings);
  m_colloc0 = std::move(g.colloc);
  m_normal0 = std::move(g.normal);
  m_area = std::move(g.area);
  // Preallocate the state.
  m_aTotal.resize(np, np);
  m_lu = Eigen::PartialPivLU<Eigen::MatrixXd>(np);
  m_luBound.compute(m_aBound);
  m_rhs.resize(np);
  m_gamma.setZero(np);
  m_gammaOld.setZero(np);
  m_colloc.assign(static_cast<std::size_t>(np), Vec3::Zero());
  m_normal.assign(static_cast<std::size_t>(np), Vec3::Zero());
  m_collocVelocity.assign(static_cast<std::size_t>(np), Vec3::Zero());
  m_segmentVelocity.assign(static_cast<std::size_t>((m_m + 1) * (m_n + 1)), Vec3::Zero());
  m_grid.assign(static_cast<std::size_t>((m_m + lattice.maxWakeRows + 1) * (m_n + 1)),
                Vec3::Zero());
  m_wakeGamma.assign(static_cast<std::size_t>(lattice.maxWakeRows * m_n), 0.0);
  m_wakeScratch.assign(static_cast<std::size_t>((lattice.maxWakeRows + 1) * (m_n + 1)),
                       Vec3::Zero());
  reset();
}

void VortexLatticeSurface::reset() {
  m_gamma.setZero();
  m_gammaOld.setZero();
  std::fill(m_wakeGamma.begin(), m_wakeGamma.end(), 0.0);
  m_wakeRows = 0;
  m_started = false;
  m_time = 0.0;
  m_loads = Loads{};
}

double VortexLatticeSurface::ringGamma(int row, int j) const {
  if (row < m_m)
    return m_gamma[index(row, j)];
  return m_wakeGamma[static_cast<std::size_t>((row - m_m) * m_n + j)];
}

double VortexLatticeSurface::boundCirculation(int i, int j) const {
  return m_gamma[index(i, j)];
}

Vec3 VortexLatticeSurface::wakeVertex(int k, int j) const {
  return gridVertex(m_m + k, j);
}

double VortexLatticeSurface::wakeCirculation(int k, int j) const {
  return m_wakeGamma[static_cast<std::size_t>(k * m_n + j)];
}

Vec3 VortexLatticeSurface::boundVertex(int i, int j) const {
  return gridVertex(i, j);
}

// Velocity at a point induced by the rings of combined-grid rows [rowBegin, rowEnd), summed
// over the segments with their net strengths (each segment shared by two rings once).
Vec3 VortexLatticeSurface::inducedByRows(const Vec3& point, int rowBegin, int rowEnd,
                                         double rc2) const {
  Vec3 v = Vec3::Zero();
  if (rowEnd <= rowBegin)
    return v;
  const auto gammaIn = [&](int row, int j) {
    return (row < rowBegin || row >= rowEnd || j < 0 || j >= m_n) ? 0.0 : ringGamma(row, j);
  };
  for (int e = rowBegin; e <= rowEnd; ++e) {
    // Spanwise segments on vertex row e, from strip edge j+1 to j.
    for (int j = 0; j < m_n; ++j) {
      const double g = gammaIn(e, j) - gammaIn(e - 1, j);
      if (g != 0.0)
        v += g * vortexSegmentVelocity(point, gridVertex(e, j + 1), gridVertex(e, j), rc2);
    }
    if (e == rowEnd)
      break;
    // Chordwise segments of ring row e, from vertex row e to e+1.
    for (int j = 0; j <= m_n; ++j) {
      const double g = gammaIn(e, j) - gammaIn(e, j - 1);
      if (g != 0.0)
        v += g * vortexSegmentVelocity(point, gridVertex(e, j), gridVertex(e + 1, j), rc2);
    }
  }
  return v;
}

Vec3 VortexLatticeSurface::inducedVelocity(const Vec3& point) const {
  return inducedByRows(point, 0, m_m + m_wakeRows, m_core * m_core);
}

// Places the bound lattice for the given kinematics: a rigid motion of the undeflected lattice
// (deflection about the hinge, flap about the root chord, heave and surge in F, then F in E).
void VortexLatticeSurface::placeSurface(const FoilKinematics& kin) {
  m_pose = kin;
  const Mat3 rDeflect = Eigen::AngleAxisd(kin.deflection, -Vec3::UnitY()).toRotationMatrix();
  const Mat3 rFlap = Eigen::AngleAxisd(kin.flap, Vec3::UnitX()).toRotationMatrix();
  const Mat3 rLocal = rFlap * rDeflect;
  const Mat3 rEL = kin.orientation * rLocal;
  const Vec3 hinge(-m_lattice.hingeChord * m_planform.rootChord, 0.0, 0.0);
  const Vec3 shift(kin.surge, 0.0, kin.heave);
  const Vec3 shiftRate(kin.surgeRate, 0.0, kin.heaveRate);
  const Vec3 omegaLocal =
      kin.flapRate * Vec3::UnitX() + rFlap * (-kin.deflectionRate * Vec3::UnitY());
  const Vec3 omegaLocalE = kin.orientation * omegaLocal;
  const Vec3 shiftRateE = kin.orientation * shiftRate;
  const Vec3 base = kin.position + kin.orientation * (shift + hinge);
  // Position and velocity in E of a point given in the undeflected frame.
  const auto place = [&](const Vec3& p0, Vec3& p, Vec3& v) {
    const Vec3 arm = rEL * (p0 - hinge);
    p = base + arm;
    v = kin.velocity + kin.angularVelocity.cross(p - kin.position) + shiftRateE +
        omegaLocalE.cross(arm);
  };
  for (int i = 0; i <= m_m; ++i) {
    for (int j = 0; j <= m_n; ++j) {
      const std::size_t k = static_cast<std::size_t>(i * (m_n + 1) + j);
      place(m_ring0[k], gridVertex(i, j), m_segmentVelocity[k]);
    }
  }
  for (std::size_t k = 0; k < m_colloc0.size(); ++k) {
    place(m_colloc0[k], m_colloc[k], m_collocVelocity[k]);
    m_normal[k] = rEL * m_normal0[k];
  }
}

// Solves the bound circulation with zero normal relative velocity at the collocation points
// (K&P sec. 12.3 and 13.12). Steady (implicit): the wake rings carry the trailing-edge
// circulation (Kutta condition), so their influence joins the matrix. Unsteady (K&P sec.
// 13.12): every wake ring is known, the newest carrying the trailing-edge circulation of the
// previous step, and the bound matrix (factored once) is solved with the wake on the right.
void VortexLatticeSurface::solveCirculation(const Vec3& freeStream, bool implicitWake) {
  const double rc2 = m_boundCore2;
  const int np = m_n * m_m;
  const int firstKnown = implicitWake ? m_m + m_wakeRows : m_m;
  for (int k = 0; k < np; ++k) {
    const std::size_t uk = static_cast<std::size_t>(k);
    const Vec3 vRel = freeStream - m_collocVelocity[uk] +
                      inducedByRows(m_colloc[uk], firstKnown, m_m + m_wakeRows, rc2);
    m_rhs[k] = -vRel.dot(m_normal[uk]);
  }
  if (!implicitWake) {
    m_gamma = m_luBound.solve(m_rhs);
    return;
  }
  m_aTotal = m_aBound;
  for (int j = 0; j < m_n; ++j) {
    const int col = index(m_m - 1, j);
    const Vec3& p0 = gridVertex(m_m, j + 1);
    const Vec3& p1 = gridVertex(m_m, j);
    const Vec3& p2 = gridVertex(m_m + m_wakeRows, j);
    const Vec3& p3 = gridVertex(m_m + m_wakeRows, j + 1);
    for (int k = 0; k < np; ++k) {
      const std::size_t uk = static_cast<std::size_t>(k);
      m_aTotal(k, col) += vortexRingVelocity(m_colloc[uk], p0, p1, p2, p3, rc2).dot(m_normal[uk]);
    }
  }
  m_lu.compute(m_aTotal);
  m_gamma = m_lu.solve(m_rhs);
  for (int k = 0; k < m_wakeRows; ++k)
    for (int j = 0; j < m_n; ++j)
      m_wakeGamma[static_cast<std::size_t>(k * m_n + j)] = m_gamma[index(m_m - 1, j)];
}

// Loads: the Kutta-Joukowski force rho Gamma (V x l) on every bound segment with the local
// relative velocity (free stream minus surface motion plus all induced velocities), which
// gives lift and induced drag (K&P eq. 12.25-12.26 in vector form), plus the unsteady
// pressure term rho dGamma/dt dA n of the unsteady Bernoulli equation (K&P sec. 13.12).
void VortexLatticeSurface::computeLoads(const Vec3& freeStream, double dt, bool steady) {
  const double rho = m_lattice.density;
  const int rows = m_m + m_wakeRows;
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
  const Vec3& origin = m_pose.position;
  const auto addSegment = [&](int ra, int ja, int rb, int jb, double g) {
    if (g == 0.0)
      return;
    const Vec3& a = gridVertex(ra, ja);
    const Vec3& b = gridVertex(rb, jb);
    const Vec3 mid = 0.5 * (a + b);
    const Vec3 vBody = 0.5 * (m_segmentVelocity[static_cast<std::size_t>(ra * (m_n + 1) + ja)] +
                              m_segmentVelocity[static_cast<std::size_t>(rb * (m_n + 1) + jb)]);
    const Vec3 v = freeStream - vBody + inducedByRows(mid, 0, rows, m_boundCore2);
    const Vec3 f = rho * g * v.cross(b - a);
    force += f;
    moment += (mid - origin).cross(f);
  };
  const auto gammaBound = [&](int i, int j) {
    return (i < 0 || i >= m_m || j < 0 || j >= m_n) ? 0.0 : m_gamma[index(i, j)];
  };
  // Spanwise segments of rows 0..M-1 (row M, behind the trailing edge, carries the vorticity
  // shed in the last step, or nothing in the steady solution).
  const int lastRow = m_wakeRows >= 1 ? m_m - 1 : m_m;
  for (int i = 0; i <= lastRow; ++i)
    for (int j = 0; j < m_n; ++j)
      addSegment(i, j + 1, i, j, gammaBound(i, j) - gammaBound(i - 1, j));
  // Chordwise segments.
  for (int i = 0; i < m_m; ++i)
    for (int j = 0; j <= m_n; ++j)
      addSegment(i, j, i + 1, j, gammaBound(i, j) - gammaBound(i, j - 1));
  // Unsteady term of the pressure jump, per panel.
  if (!steady && dt > 0.0) {
    for (int k = 0; k < m_n * m_m; ++k) {
      const std::size_t uk = static_cast<std::size_t>(k);
      const Vec3 f = rho * (m_gamma[k] - m_gammaOld[k]) / dt * m_area[uk] * m_normal[uk];
      force += f;
      moment += (m_colloc[uk] - origin).cross(f);
    }
  }
  // Lift, drag and side force relative to the flow seen by F's origin.
  Loads& l = m_loads;
  l.force = force;
  l.moment = moment;
  const Vec3 vRef = freeStream - m_pose.velocity;
  const double speed = vRef.norm();
  const Vec3 xF = m_pose.orientation.col(0);
  const Vec3 zF = m_pose.orientation.col(2);
  const Vec3 dragDir = speed > 1e-12 ? Vec3(vRef / speed) : Vec3(-xF);
  Vec3 liftDir = zF - zF.dot(dragDir) * dragDir;
  liftDir = liftDir.norm() > 1e-12 ? Vec3(liftDir.normalized()) : Vec3(dragDir.cross(xF));
  const Vec3 sideDir = dragDir.cross(liftDir);
  l.drag = force.dot(dragDir);
  l.lift = force.dot(liftDir);
  l.sideForce = force.dot(sideDir);
  l.dynamicPressure = 0.5 * rho * speed * speed;
  const double qs = l.dynamicPressure * m_planform.area();
  l.cl = qs > 0.0 ? l.lift / qs : 0.0;
  l.cdi = qs > 0.0 ? l.drag / qs : 0.0;
}

Loads VortexLatticeSurface::solveSteady(const Vec3& freeStream, const FoilKinematics& pose,
                                        double wakeLengthSpans) {
  reset();
  placeSurface(pose);
  const Vec3 vRel = freeStream - pose.velocity;
  if (!(vRel.norm() > 0.0) || !(wakeLengthSpans > 0.0))
    throw InputError("a steady solution needs a non-zero relative flow and wake length");
  // One long ring per strip, trailing along the relative flow: a horseshoe lattice.
  const Vec3 leg = wakeLengthSpans * m_planform.span * vRel.normalized();
  for (int j = 0; j <= m_n; ++j)
    gridVertex(m_m + 1, j) = gridVertex(m_m, j) + leg;
  m_wakeRows = 1;
  solveCirculation(freeStream, true);
  m_gammaOld = m_gamma;
  computeLoads(freeStream, 0.0, true);
  return m_loads;
}

// One time step (K&P sec. 13.12): convect the wake with the flow at the old time, shed a new
// row from the trailing edge, move the surface, solve for the circulation, compute loads.
void VortexLatticeSurface::step(double dt, const FoilKinematics& kinematics,
                                const Vec3& freeStreamAtFoil) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InputError("the time step must be positive", "", 0, "dt");
  const int maxRows = m_lattice.maxWakeRows;
  m_gammaOld = m_gamma;
  int newRows = 1;
  if (m_started) {
    // Convect vertex rows 0..wakeRows (grid rows M..M+wakeRows) with the flow at the old time.
    const int rows = m_m + m_wakeRows;
    for (int k = 0; k <= m_wakeRows; ++k) {
      for (int j = 0; j <= m_n; ++j) {
        const Vec3& p = gridVertex(m_m + k, j);
        Vec3 v = freeStreamAtFoil;
        if (m_lattice.wake == WakeModel::kFree)
          v += inducedByRows(p, 0, rows, m_core * m_core);
        m_wakeScratch[static_cast<std::size_t>(k * (m_n + 1) + j)] = p + v * dt;
      }
    }
    newRows = std::min(m_wakeRows + 1, maxRows);
    // Shift the rows and their strengths one row downstream, dropping the oldest.
    for (int k = newRows - 1; k >= 0; --k)
      for (int j = 0; j <= m_n; ++j)
        gridVertex(m_m + 1 + k, j) = m_wakeScratch[static_cast<std::size_t>(k * (m_n + 1) + j)];
    for (int k = newRows - 1; k >= 1; --k)
      for (int j = 0; j < m_n; ++j)
        m_wakeGamma[static_cast<std::size_t>(k * m_n + j)] =
            m_wakeGamma[static_cast<std::size_t>((k - 1) * m_n + j)];
  }
  placeSurface(kinematics);
  if (!m_started) {
    // Impulsive start: the first wake row is where the trailing-edge fluid went in dt.
    for (int j = 0; j <= m_n; ++j) {
      const Vec3& v = m_segmentVelocity[static_cast<std::size_t>(m_m * (m_n + 1) + j)];
      gridVertex(m_m + 1, j) = gridVertex(m_m, j) + (freeStreamAtFoil - v) * dt;
    }
  }
  m_wakeRows = newRows;
  // The newest wake ring carries the trailing-edge circulation of the previous step.
  for (int j = 0; j < m_n; ++j)
    m_wakeGamma[static_cast<std::size_t>(j)] = m_gammaOld[index(m_m - 1, j)];
  solveCirculation(freeStreamAtFoil, false);
  m_time += dt;
  m_started = true;
  computeLoads(freeStreamAtFoil, dt, false);
}

SteadyCoefficients steadyCoefficients(const Planform& planform, const LatticeOptions& lattice,
                                      double alpha) {
  VortexLatticeSurface s(planform, lattice);
  const auto flow = [](double a) { return Vec3(-std::cos(a), 0.0, std::sin(a)); };
  SteadyCoefficients c;
  const Loads at = s.solveSteady(flow(alpha));
  c.cl = at.cl;
  c.cdi = at.cdi;
  const double da = deg2rad(0.5);
  const double clPlus = s.solveSteady(flow(da)).cl;
  const double clMinus = s.solveSteady(flow(-da)).cl;
  c.clAlphaPerRad = (clPlus - clMinus) / (2.0 * da);
  return c;
}

scene::SceneMesh wakeGridMesh(const std::string& name, int rows, int spanwise,
                              const std::function<Vec3(int, int)>& vertex,
                              const std::function<double(int, int)>& circulation) {
  scene::SceneMesh mesh;
  mesh.name = name;
  mesh.role = scene::MeshRole::kWake;
  mesh.opacity = 0.6;
  mesh.showEdges = true;
  mesh.scalar.name = "circulation";
  mesh.scalar.unit = "m2/s";
  mesh.scalar.location = scene::ScalarLocation::kFace;
  const int n = spanwise;
  if (rows < 1)
    return mesh;
  for (int k = 0; k <= rows; ++k)
    for (int j = 0; j <= n; ++j)
      mesh.vertices.push_back(vertex(k, j));
  for (int k = 0; k < rows; ++k) {
    for (int j = 0; j < n; ++j) {
      geometry::Face f;
      f.v = {k * (n + 1) + j, k * (n + 1) + j + 1, (k + 1) * (n + 1) + j + 1,
             (k + 1) * (n + 1) + j};
      mesh.faces.push_back(f);
      mesh.scalar.values.push_back(circulation(k, j));
    }
  }
  return mesh;
}

scene::SceneMesh wakeSceneMesh(const VortexLatticeSurface& surface, const std::string& name) {
  return wakeGridMesh(
      name, surface.wakeRows(), surface.spanwise(),
      [&](int k, int j) { return surface.wakeVertex(k, j); },
      [&](int k, int j) { return surface.wakeCirculation(k, j); });
}

}  // namespace seaway::forces
