// Linearised unsteady vortex-ring lattice with a frozen planar wake (Katz & Plotkin, Low-Speed
// Aerodynamics, 2nd ed., 2001, sec. 13.12). See doc/theory/vortex-lattice.md.

#include "seaway/forces/fin_lattice.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "seaway/error.h"

namespace seaway::forces {
namespace {

// Length of the closing wake ring, in spans: the far wake of the steady solution
// (VortexLatticeSurface::solveSteady uses the same length for its horseshoe legs).
constexpr double kClosingSpans = 200.0;

}  // namespace

FinLattice::FinLattice(const Planform& planform, const LatticeOptions& lattice,
                       double referenceSpeed, double dt, double zeroLiftDrag, bool rootWall)
    : m_planform(planform),
      m_lattice(lattice),
      m_geom(latticeGeometry(planform, lattice)),
      m_rootWall(rootWall) {
  if (!(std::isfinite(referenceSpeed) && referenceSpeed > 0.0))
    throw InputError("the reference speed of a fin lattice must be positive", "", 0,
                     "reference_speed");
  if (!(std::isfinite(dt) && dt > 0.0))
    throw InputError("the time step must be positive", "", 0, "dt");
  if (!(std::isfinite(zeroLiftDrag) && zeroLiftDrag >= 0.0))
    throw InputError("the zero-lift drag must not be negative", "", 0, "zero_lift_drag");
  m_n = m_geom.spanwise;
  m_m = m_geom.chordwise;
  m_np = m_n * m_m;
  m_rows = lattice.maxWakeRows;
  m_dt = dt;
  m_uRef = referenceSpeed;
  m_spacing = referenceSpeed * dt;
  m_closingLength = kClosingSpans * planform.span;
  m_cd0 = zeroLiftDrag;
  m_hinge = Vec3(-lattice.hingeChord * planform.rootChord, 0.0, 0.0);
  const double rc2 = m_geom.boundCore2;

  // Panel widths, force points and the area centroid.
  const std::size_t np = static_cast<std::size_t>(m_np);
  m_width.assign(np, 0.0);
  m_boundMid.assign(np, Vec3::Zero());
  m_centre.assign(np, Vec3::Zero());
  double area = 0.0;
  m_centroid.setZero();
  for (int i = 0; i < m_m; ++i) {
    for (int j = 0; j < m_n; ++j) {
      const std::size_t k = static_cast<std::size_t>(i * m_n + j);
      const Vec3& a = m_geom.ringVertex(i, j + 1);
      const Vec3& b = m_geom.ringVertex(i, j);
      m_width[k] = std::abs(a.y() - b.y());
      m_boundMid[k] = 0.5 * (a + b);
      m_centre[k] = 0.5 * (m_boundMid[k] + m_geom.colloc[k]);
      area += m_geom.area[k];
      m_centroid += m_geom.area[k] * m_centre[k];
    }
  }
  m_centroid /= area;

  // Bound influence and its factors. For the induced drag, the normal velocity of the bound
  // segments that are not bound vortices: the chordwise ones and those behind the trailing
  // edge (with the wake's first spanwise segment they form the vortex shed in the last step;
  // in steady flow they cancel).
  // The image in the root wall of a ring A B C D (A = (i, j+1), B = (i, j), C = (i+1, j),
  // D = (i+1, j+1)) is M(B) M(A) M(D) M(C), M the mirror y -> -y: the same circulation then
  // gives the symmetric loading, and each segment X -> Y has the image M(Y) -> M(X).
  const auto mirror = [](const Vec3& v) { return Vec3(v.x(), -v.y(), v.z()); };
  Eigen::MatrixXd bound = boundInfluenceMatrix(m_geom);
  if (m_rootWall) {
    for (int c = 0; c < m_np; ++c) {
      const Vec3& p = m_geom.colloc[static_cast<std::size_t>(c)];
      const Vec3& n = m_geom.normal[static_cast<std::size_t>(c)];
      for (int i = 0; i < m_m; ++i) {
        for (int j = 0; j < m_n; ++j) {
          bound(c, i * m_n + j) += vortexRingVelocity(p, mirror(m_geom.ringVertex(i, j)),
                                                      mirror(m_geom.ringVertex(i, j + 1)),
                                                      mirror(m_geom.ringVertex(i + 1, j + 1)),
                                                      mirror(m_geom.ringVertex(i + 1, j)), rc2)
                                       .dot(n);
        }
      }
    }
  }
  m_lu.compute(bound);
  m_chordwise.resize(m_np, m_np);
  for (int c = 0; c < m_np; ++c) {
    const Vec3& p = m_geom.colloc[static_cast<std::size_t>(c)];
    const Vec3& n = m_geom.normal[static_cast<std::size_t>(c)];
    for (int i = 0; i < m_m; ++i) {
      for (int j = 0; j < m_n; ++j) {
        Vec3 v =
            vortexSegmentVelocity(p, m_geom.ringVertex(i, j), m_geom.ringVertex(i + 1, j), rc2) +
            vortexSegmentVelocity(p, m_geom.ringVertex(i + 1, j + 1), m_geom.ringVertex(i, j + 1),
                                  rc2);
        if (i == m_m - 1)
          v += vortexSegmentVelocity(p, m_geom.ringVertex(i + 1, j),
                                     m_geom.ringVertex(i + 1, j + 1), rc2);
        if (m_rootWall) {
          v += vortexSegmentVelocity(p, mirror(m_geom.ringVertex(i + 1, j)),
                                     mirror(m_geom.ringVertex(i, j)), rc2) +
               vortexSegmentVelocity(p, mirror(m_geom.ringVertex(i, j + 1)),
                                     mirror(m_geom.ringVertex(i + 1, j + 1)), rc2);
          if (i == m_m - 1)
            v += vortexSegmentVelocity(p, mirror(m_geom.ringVertex(i + 1, j + 1)),
                                       mirror(m_geom.ringVertex(i + 1, j)), rc2);
        }
        m_chordwise(c, i * m_n + j) = v.dot(n);
      }
    }
  }
  // Wake influence: R short rows and the closing row, fixed in F.
  const int wakeCols = (m_rows + 1) * m_n;
  m_wake.resize(m_np, wakeCols);
  for (int c = 0; c < m_np; ++c) {
    const Vec3& p = m_geom.colloc[static_cast<std::size_t>(c)];
    const Vec3& n = m_geom.normal[static_cast<std::size_t>(c)];
    for (int k = 0; k <= m_rows; ++k) {
      for (int j = 0; j < m_n; ++j) {
        Vec3 v = vortexRingVelocity(p, wakeVertex(k, j + 1), wakeVertex(k, j), wakeVertex(k + 1, j),
                                    wakeVertex(k + 1, j + 1), rc2);
        if (m_rootWall)
          v += vortexRingVelocity(p, mirror(wakeVertex(k, j)), mirror(wakeVertex(k, j + 1)),
                                  mirror(wakeVertex(k + 1, j + 1)), mirror(wakeVertex(k + 1, j)),
                                  rc2);
        m_wake(c, k * m_n + j) = v.dot(n);
      }
    }
  }
  // Steady: every wake ring of strip j carries the trailing-edge circulation of strip j.
  Eigen::MatrixXd steady = bound;
  for (int j = 0; j < m_n; ++j) {
    for (int k = 0; k <= m_rows; ++k)
      steady.col((m_m - 1) * m_n + j) += m_wake.col(k * m_n + j);
  }
  m_luSteady.compute(steady);

  m_gamma.setZero(m_np);
  m_gammaOld.setZero(m_np);
  m_wakeGamma.setZero(wakeCols);
  m_rhs.setZero(m_np);
  m_wakeNormal.setZero(m_np);
  m_downwash.setZero(m_np);
  m_normalNow.assign(np, Vec3::UnitZ());
  reset();
}

void FinLattice::reset() {
  m_gamma.setZero();
  m_gammaOld.setZero();
  m_wakeGamma.setZero();
  m_wakeNormal.setZero();
  m_time = 0.0;
  m_loads = FinLoads{};
}

Vec3 FinLattice::wakeVertex(int k, int j) const {
  const double back = k <= m_rows ? k * m_spacing : m_rows * m_spacing + m_closingLength;
  return m_geom.ringVertex(m_m, j) - back * Vec3::UnitX();
}

// Water velocity relative to the surface at a point of F: the inflow at the reference point,
// less the hull's rotation about it and the deflection rate about the hinge.
Vec3 FinLattice::relativeVelocity(const FinKinematics& kin, const Vec3& point) const {
  const Vec3 omegaDeflection = -kin.deflectionRate * Vec3::UnitY();
  return kin.inflow - kin.angularVelocity.cross(point - kin.reference) -
         omegaDeflection.cross(point - m_hinge);
}

// Right-hand side: zero normal relative velocity at the collocation points, with the normals
// turned by the deflection about -y, less the (known) wake's normal velocity.
void FinLattice::buildRhs(const FinKinematics& kin) {
  const Mat3 turn = Eigen::AngleAxisd(kin.deflection, -Vec3::UnitY()).toRotationMatrix();
  for (int c = 0; c < m_np; ++c) {
    const std::size_t uc = static_cast<std::size_t>(c);
    m_normalNow[uc] = turn * m_geom.normal[uc];
    m_rhs[c] = -relativeVelocity(kin, m_geom.colloc[uc]).dot(m_normalNow[uc]) - m_wakeNormal[c];
  }
}

void FinLattice::solveSteady(const FinKinematics& kin) {
  m_wakeNormal.setZero();
  buildRhs(kin);
  m_gamma = m_luSteady.solve(m_rhs);
  for (int k = 0; k <= m_rows; ++k)
    m_wakeGamma.segment(k * m_n, m_n) = m_gamma.segment((m_m - 1) * m_n, m_n);
  m_gammaOld = m_gamma;
  m_wakeNormal.noalias() = m_wake * m_wakeGamma;
  computeLoads(kin, true);
}

void FinLattice::step(const FinKinematics& kin) {
  m_gammaOld = m_gamma;
  // The closing ring takes the row that leaves the last short row; every row moves one back;
  // row 0 takes the trailing-edge circulation of the previous step (K&P sec. 13.12).
  m_wakeGamma.segment(m_rows * m_n, m_n) = m_wakeGamma.segment((m_rows - 1) * m_n, m_n);
  for (int k = m_rows - 1; k >= 1; --k)
    m_wakeGamma.segment(k * m_n, m_n) = m_wakeGamma.segment((k - 1) * m_n, m_n);
  m_wakeGamma.segment(0, m_n) = m_gammaOld.segment((m_m - 1) * m_n, m_n);
  m_wakeNormal.noalias() = m_wake * m_wakeGamma;
  buildRhs(kin);
  m_gamma = m_lu.solve(m_rhs);
  m_time += m_dt;
  computeLoads(kin, false);
}

// Loads (K&P sec. 13.12, linearised): per panel the pressure jump
// dp = rho (U dGamma / dc + dGamma/dt), its steady part acting normal to the inflow (lift) and
// its unsteady part along the turned panel normal, plus the induced drag
// -rho w_ind dGamma db (w_ind the normal velocity from the wake and the chordwise bound
// segments) and the zero-lift drag q S C_D0 along the inflow.
void FinLattice::computeLoads(const FinKinematics& kin, bool steady) {
  FinLoads& l = m_loads;
  l = FinLoads{};
  Vec3 w = kin.inflow;
  w.y() = 0.0;
  const double speed = w.norm();
  l.speed = speed;
  if (!(speed > 1e-9))
    return;
  const Vec3 wHat = w / speed;
  const Vec3 liftDir = Vec3::UnitY().cross(wHat);
  const double rho = m_lattice.density;
  m_downwash.noalias() = m_chordwise * m_gamma;
  m_downwash += m_wakeNormal;
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
  double induced = 0.0;
  for (int i = 0; i < m_m; ++i) {
    for (int j = 0; j < m_n; ++j) {
      const int c = i * m_n + j;
      const std::size_t uc = static_cast<std::size_t>(c);
      const double dGamma = m_gamma[c] - (i > 0 ? m_gamma[c - m_n] : 0.0);
      const double u = -relativeVelocity(kin, m_geom.colloc[uc]).x();
      const double steadyPart = rho * u * dGamma * m_width[uc];
      const double inducedPart = -rho * m_downwash[c] * dGamma * m_width[uc];
      const Vec3 fBound = steadyPart * liftDir + inducedPart * wHat;
      force += fBound;
      moment += m_boundMid[uc].cross(fBound);
      induced += inducedPart;
      if (!steady) {
        const Vec3 fRate =
            rho * (m_gamma[c] - m_gammaOld[c]) / m_dt * m_geom.area[uc] * m_normalNow[uc];
        force += fRate;
        moment += m_centre[uc].cross(fRate);
        induced += fRate.dot(wHat);
      }
    }
  }
  const double q = 0.5 * rho * speed * speed;
  const double qs = q * m_planform.area();
  const Vec3 fZero = qs * m_cd0 * wHat;
  force += fZero;
  moment += m_centroid.cross(fZero);
  l.force = force;
  l.moment = moment;
  l.lift = force.dot(liftDir);
  l.drag = force.dot(wHat);
  l.inducedDrag = induced;
  l.cl = l.lift / qs;
}

FinMount finMount(const SurfaceGeometry& g, double rootChord) {
  FinMount m;
  const Vec3 x = -g.chord;
  const Vec3 y = g.span;
  m.rotation.col(0) = x;
  m.rotation.col(1) = y;
  m.rotation.col(2) = x.cross(y);
  m.origin = g.root + 0.25 * rootChord * x;
  return m;
}

Planform finPlanform(const LiftingSurfaceSpec& spec) {
  Planform p;
  p.span = spec.span;
  p.rootChord = spec.rootChord;
  // A pointed tip (tip chord 0) keeps a sliver of chord so that its panels have an area.
  p.tipChord = std::max(spec.tipChord, 0.01 * spec.rootChord);
  p.sweep = spec.sweep;
  p.sweepLine = SweepLine::kQuarterChord;
  p.layout = PlanformLayout::kRootToTip;
  return p;
}

scene::SceneMesh wakeSceneMesh(const FinLattice& fin, const Vec3& origin_E, const Mat3& R_EF,
                               const std::string& name) {
  return wakeGridMesh(
      name, fin.wakeRows(), fin.spanwise(),
      [&](int k, int j) { return Vec3(origin_E + R_EF * fin.wakeVertex(k, j)); },
      [&](int k, int j) { return fin.wakeCirculation(k, j); });
}

namespace {
void putVector(std::vector<double>& out, const Eigen::VectorXd& v) {
  out.insert(out.end(), v.data(), v.data() + v.size());
}
void putVec3(std::vector<double>& out, const Vec3& v) {
  out.insert(out.end(), v.data(), v.data() + 3);
}
}  // namespace

void FinLattice::saveState(std::vector<double>& out) const {
  putVector(out, m_gamma);
  putVector(out, m_gammaOld);
  putVector(out, m_wakeGamma);
  putVector(out, m_wakeNormal);
  out.push_back(m_time);
  putVec3(out, m_loads.force);
  putVec3(out, m_loads.moment);
  out.insert(out.end(),
             {m_loads.lift, m_loads.drag, m_loads.inducedDrag, m_loads.speed, m_loads.cl});
}

void FinLattice::loadState(system::RunStateReader& in) {
  for (Eigen::VectorXd* v : {&m_gamma, &m_gammaOld, &m_wakeGamma, &m_wakeNormal})
    in.next(v->data(), static_cast<std::size_t>(v->size()));
  m_time = in.next();
  in.next(m_loads.force.data(), 3);
  in.next(m_loads.moment.data(), 3);
  m_loads.lift = in.next();
  m_loads.drag = in.next();
  m_loads.inducedDrag = in.next();
  m_loads.speed = in.next();
  m_loads.cl = in.next();
}

}  // namespace seaway::forces
