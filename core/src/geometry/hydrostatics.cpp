#include "seaway/geometry/hydrostatics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "seaway/error.h"
#include "seaway/geometry/clip.h"

namespace seaway::geometry {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The free surface seen from the body. Earth-aligned axes have their origin at the body origin:
// q = R p for a body point p, and the free surface is the plane q_z = zw.
struct Pose {
  Mat3 r = Mat3::Identity();
  Vec3 n = Vec3::UnitZ();  // earth vertical in body components, R^T e_z
  double s = 0.0;          // body z where the free surface crosses the body z axis
  double zw = 0.0;         // height of the free surface in earth-aligned axes, s n_z
};

Pose makePose(double zBase, const FloatingPosition& pos) {
  Pose p;
  p.r = rotationEB(pos.heel, pos.trim, 0.0);
  p.n = p.r.row(2).transpose();
  p.s = zBase + pos.draft;
  p.zw = p.s * p.n.z();
  return p;
}

// Integrals over the wetted surface in earth-aligned axes; d = q_z - zw is the height above
// the free surface (<= 0 on the wetted part).
struct WetIntegrals {
  double area = 0.0;                       // int dS
  double volume = 0.0;                     // int d n_z dS = V
  double vx = 0.0, vy = 0.0, vd = 0.0;     // int x dV, int y dV, int d dV
  double awp = 0.0, sx = 0.0, sy = 0.0;    // -int n_z (1, x, y) dS = waterplane
  double sxx = 0.0, syy = 0.0, sxy = 0.0;  // -int n_z (x^2, y^2, xy) dS
  double nx = 0.0, ny = 0.0;               // int (n_x, n_y) dS
  Vec3 force = Vec3::Zero();               // int d n dS
  Vec3 moment = Vec3::Zero();              // int d (q x n) dS
  double xmin = kInf, xmax = -kInf, ymin = kInf, ymax = -kInf, dmin = kInf;
};

// Adds one wetted triangle (a, b, c) with heights (da, db, dc) above the free surface. Means
// over a triangle: a linear field takes the mean of its corner values, a product of two linear
// fields u v takes (sum u_i v_i + sum u_i sum v_i) / 12 (exact; integral of lambda_i lambda_j
// over a triangle is A (1 + delta_ij) / 12).
inline void addWetTriangle(WetIntegrals& w, const Vec3& a, const Vec3& b, const Vec3& c, double da,
                           double db, double dc) {
  const Vec3 av = 0.5 * (b - a).cross(c - a);
  const double az = av.z();
  const double sd = da + db + dc;
  const double sx = a.x() + b.x() + c.x();
  const double sy = a.y() + b.y() + c.y();
  w.area += av.norm();
  // Volume and its first moments by the divergence theorem (the lid at d = 0 adds nothing).
  w.volume += az * sd / 3.0;
  w.vx += az * (a.x() * da + b.x() * db + c.x() * dc + sx * sd) / 12.0;
  w.vy += az * (a.y() * da + b.y() * db + c.y() * dc + sy * sd) / 12.0;
  w.vd += az * (da * da + db * db + dc * dc + sd * sd) / 24.0;
  // Waterplane integrals: the closed-surface integral of n_z f(x, y) vanishes, so the lid's
  // integral equals minus the wetted one.
  w.awp -= az;
  w.sx -= az * sx / 3.0;
  w.sy -= az * sy / 3.0;
  w.sxx -= az * (a.x() * a.x() + b.x() * b.x() + c.x() * c.x() + sx * sx) / 12.0;
  w.syy -= az * (a.y() * a.y() + b.y() * b.y() + c.y() * c.y() + sy * sy) / 12.0;
  w.sxy -= az * (a.x() * a.y() + b.x() * b.y() + c.x() * c.y() + sx * sy) / 12.0;
  w.nx += av.x();
  w.ny += av.y();
  // Pressure p = -rho g d: int d n dS and int d q x n dS (n constant over the triangle).
  w.force += av * (sd / 3.0);
  const Vec3 dq = (a * da + b * db + c * dc + (a + b + c) * sd) / 12.0;
  w.moment += dq.cross(av);
  // Extents of the wetted surface.
  for (const Vec3* p : {&a, &b, &c}) {
    w.xmin = std::min(w.xmin, p->x());
    w.xmax = std::max(w.xmax, p->x());
    w.ymin = std::min(w.ymin, p->y());
    w.ymax = std::max(w.ymax, p->y());
  }
  w.dmin = std::min({w.dmin, da, db, dc});
}

// Clips every face against the free surface and integrates the wetted part.
WetIntegrals integrate(const Mesh& mesh, const Pose& pose) {
  const std::vector<Vec3>& verts = mesh.vertices();
  std::vector<Vec3> q(verts.size());
  std::vector<double> d(verts.size());
  for (std::size_t i = 0; i < verts.size(); ++i) {
    q[i] = pose.r * verts[i];
    d[i] = q[i].z() - pose.zw;
  }
  WetIntegrals w;
  const double zw = pose.zw;
  auto emit = [&](const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
    addWetTriangle(w, a.p, b.p, c.p, std::min(a.p.z() - zw, 0.0), std::min(b.p.z() - zw, 0.0),
                   std::min(c.p.z() - zw, 0.0));
  };
  auto clip = [&](int i, int j, int k) {
    const auto ui = static_cast<std::size_t>(i);
    const auto uj = static_cast<std::size_t>(j);
    const auto uk = static_cast<std::size_t>(k);
    if (d[ui] > 0.0 && d[uj] > 0.0 && d[uk] > 0.0)
      return;
    clipTriangle(q[ui], q[uj], q[uk], d[ui], d[uj], d[uk], emit);
  };
  for (const Face& f : mesh.faces()) {
    clip(f.v[0], f.v[1], f.v[2]);
    if (f.isQuad())
      clip(f.v[0], f.v[2], f.v[3]);
  }
  return w;
}

void checkMesh(const Mesh& mesh) {
  if (mesh.empty())
    throw InputError("the hull mesh has no faces");
}

void checkDensity(double rho, double g) {
  if (!(rho > 0.0) || !std::isfinite(rho))
    throw InputError("water density must be positive");
  if (!(g > 0.0) || !std::isfinite(g))
    throw InputError("gravity must be positive");
}

void checkAngles(const FloatingPosition& pos) {
  const double lim = 0.5 * kPi;
  if (!std::isfinite(pos.heel) || !std::isfinite(pos.trim) || !std::isfinite(pos.draft)) {
    throw InputError("draft, heel and trim must be finite");
  }
  if (std::abs(pos.heel) >= lim || std::abs(pos.trim) >= lim) {
    throw InputError("heel and trim must lie strictly between -90 and 90 deg");
  }
}

// Size of the hull for relative tolerances: the largest extent of its bounding box.
double hullSize(const Mesh& mesh) {
  const double s = mesh.bounds().extent().maxCoeff();
  return s > 0.0 ? s : 1.0;
}

// Linear restoring matrix about the body origin in earth-aligned axes (WAMIT User Manual v7,
// section 3.1; Newman 1977, Marine Hydrodynamics, section 6.16). Body-frame rotations are
// right-handed about x (heel, starboard down) and y (trim, bow down), as WAMIT's, so the
// formulas apply unchanged: with the waterplane integrals Awp, Sx = int x dA, Sy = int y dA,
// Sxx, Syy, Sxy and the centre of buoyancy B,
//   C33 = rho g Awp, C34 = C43 = rho g Sy, C35 = C53 = -rho g Sx,
//   C44 = rho g (V zB + Syy) - m g zG, C55 = rho g (V zB + Sxx) - m g zG,
//   C45 = C54 = -rho g Sxy, C46 = -rho g V xB + m g xG, C56 = -rho g V yB + m g yG.
// For example a trim theta > 0 immerses the bow (x > 0) by x theta, so the heave force grows by
// rho g Sx theta and C35 = -rho g Sx. Without G (hasG false) the m g terms are left out.
Mat6 restoringMatrix(const WetIntegrals& w, double zw, double rho, double g, double mass,
                     const Vec3& gq, bool hasG) {
  const double rg = rho * g;
  const double v = w.volume;
  const Vec3 bq = v > 0.0 ? Vec3(w.vx / v, w.vy / v, zw + w.vd / v) : Vec3::Zero();
  Mat6 c = Mat6::Zero();
  c(2, 2) = rg * w.awp;
  c(2, 3) = c(3, 2) = rg * w.sy;
  c(2, 4) = c(4, 2) = -rg * w.sx;
  c(3, 3) = rg * (v * bq.z() + w.syy);
  c(4, 4) = rg * (v * bq.z() + w.sxx);
  c(3, 4) = c(4, 3) = -rg * w.sxy;
  c(3, 5) = -rg * v * bq.x();
  c(4, 5) = -rg * v * bq.y();
  if (hasG) {
    const double mg = mass * g;
    c(3, 3) -= mg * gq.z();
    c(4, 4) -= mg * gq.z();
    c(3, 5) += mg * gq.x();
    c(4, 5) += mg * gq.y();
  }
  return c;
}

// Free-floating problem: a hull with mass and G, evaluated at floating positions.
class FloatingProblem {
 public:
  FloatingProblem(const Mesh& mesh, double mass, const Vec3& cog, const FloatOptions& opt)
      : m_mesh(mesh), m_mass(mass), m_cog(cog), m_opt(opt) {
    checkMesh(mesh);
    checkDensity(opt.rho, opt.g);
    if (!(mass > 0.0) || !std::isfinite(mass))
      throw InputError("mass must be positive");
    if (!cog.allFinite())
      throw InputError("centre of gravity must be finite");
    m_zBase = baselineZ(mesh);
    m_size = hullSize(mesh);
  }

  double zBase() const { return m_zBase; }
  double targetVolume() const { return m_mass / m_opt.rho; }

  // Residual (net vertical force, moments about earth x and y) and its Jacobian with respect to
  // (draft, heel, trim). The moments are the pressure's on the wetted faces, rho g int d (q x n)
  // dS, the integral the time domain's pressure force takes: on a closed hull they are the
  // buoyancy's at the centre of the displaced volume (rho g (V yB, -V xB)); on a mesh with an
  // opening (an imported shell with a gap at the transom or the keel) the two differ, and the
  // pressure's is the one the ship feels, so that a run starts at rest.
  FloatingResidual evaluate(const FloatingPosition& pos) const {
    const Pose pose = makePose(m_zBase, pos);
    const WetIntegrals w = integrate(m_mesh, pose);
    const double rg = m_opt.rho * m_opt.g;
    const double mg = m_mass * m_opt.g;
    const Vec3 gq = pose.r * m_cog;
    FloatingResidual out;
    out.residual(0) = rg * w.volume - mg;
    out.residual(1) = rg * w.moment.x() - mg * gq.y();
    out.residual(2) = rg * w.moment.y() + mg * gq.x();
    const Mat6 c = restoringMatrix(w, pose.zw, m_opt.rho, m_opt.g, m_mass, gq, true);
    // Small motions (heave, roll, pitch, yaw about the body origin, earth axes) caused by
    // (dT, dphi, dtheta). R = Ry(theta) Rx(phi): dtheta turns about earth y, dphi about the
    // body x axis R e_x = (cos theta, 0, -sin theta). The body origin sits at earth height
    // -s n_z with s = zBaseline + T, n_z = cos theta cos phi.
    const double cp = std::cos(pos.heel), sp = std::sin(pos.heel);
    const double ct = std::cos(pos.trim), st = std::sin(pos.trim);
    Eigen::Matrix<double, 4, 3> dm = Eigen::Matrix<double, 4, 3>::Zero();
    dm(0, 0) = -ct * cp;
    dm(0, 1) = pose.s * ct * sp;
    dm(0, 2) = pose.s * st * cp;
    dm(1, 1) = ct;
    dm(2, 2) = 1.0;
    dm(3, 1) = -st;
    out.jacobian = -c.block<3, 4>(2, 2) * dm;
    return out;
  }

  // Residual scaled to be dimensionless: force / (m g), moments / (m g size).
  Vec3 scaled(const Vec3& r) const {
    const double mg = m_mass * m_opt.g;
    return Vec3(r(0) / mg, r(1) / (mg * m_size), r(2) / (mg * m_size));
  }

  // Range of drafts between the hull just dry and just submerged, at a heel and trim.
  std::pair<double, double> draftRange(double heel, double trim) const {
    const Pose pose = makePose(m_zBase, {0.0, heel, trim});
    double lo = kInf, hi = -kInf;
    for (const Vec3& p : m_mesh.vertices()) {
      const double h = pose.n.dot(p);
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
    return {lo / pose.n.z() - m_zBase, hi / pose.n.z() - m_zBase};
  }

  // Draft giving the target volume at a heel and trim: safeguarded Newton (dV/dT = Awp n_z)
  // inside a bracket kept by bisection. Throws InputError when the hull cannot float the mass.
  double solveDraft(double heel, double trim, double guess) const {
    auto [lo, hi] = draftRange(heel, trim);
    const double target = targetVolume();
    auto volumeAt = [&](double t, double* slope) {
      const Pose pose = makePose(m_zBase, {t, heel, trim});
      const WetIntegrals w = integrate(m_mesh, pose);
      if (slope)
        *slope = w.awp * pose.n.z();
      return w.volume;
    };
    const double vmax = volumeAt(hi, nullptr);
    if (target > vmax * (1.0 + 1e-12)) {
      std::ostringstream msg;
      msg << "the hull cannot float a mass of " << m_mass << " kg (its volume is " << vmax
          << " m3, a displacement of " << vmax * m_opt.rho << " kg)";
      throw InputError(msg.str());
    }
    double t = (guess > lo && guess < hi) ? guess : 0.5 * (lo + hi);
    for (int it = 0; it < 200; ++it) {
      double slope = 0.0;
      const double v = volumeAt(t, &slope);
      const double err = v - target;
      if (std::abs(err) <= m_opt.tolerance * target)
        return t;
      if (err > 0.0) {
        hi = t;
      } else {
        lo = t;
      }
      double next = slope > 0.0 ? t - err / slope : kNaN;
      if (!(next > lo && next < hi))
        next = 0.5 * (lo + hi);
      if (hi - lo <= 1e-14 * m_size)
        return next;
      t = next;
    }
    return t;
  }

  // Damped Newton on the free unknowns (mask over draft, heel, trim) with the analytic
  // Jacobian; the other unknowns stay fixed. Steps are limited in size and halved until the
  // scaled residual decreases.
  Equilibrium newton(FloatingPosition pos, const std::array<bool, 3>& free) const {
    std::array<int, 3> idx{};
    int k = 0;
    for (int i = 0; i < 3; ++i) {
      if (free[static_cast<std::size_t>(i)])
        idx[static_cast<std::size_t>(k++)] = i;
    }
    auto merit = [&](const FloatingResidual& fr) {
      const Vec3 e = scaled(fr.residual);
      double m = 0.0;
      for (int i = 0; i < k; ++i)
        m = std::max(m, std::abs(e(idx[static_cast<std::size_t>(i)])));
      return m;
    };
    Equilibrium out;
    FloatingResidual fr = evaluate(pos);
    double m0 = merit(fr);
    const double maxAngleStep = 0.2;
    const double maxDraftStep = 0.25 * m_size;
    for (int it = 0; it < m_opt.maxIterations; ++it) {
      out.iterations = it;
      if (m0 <= m_opt.tolerance) {
        out.converged = true;
        break;
      }
      // Newton step on the free block.
      Eigen::MatrixXd jac(k, k);
      Eigen::VectorXd res(k);
      for (int i = 0; i < k; ++i) {
        res(i) = fr.residual(idx[static_cast<std::size_t>(i)]);
        for (int j = 0; j < k; ++j) {
          jac(i, j) =
              fr.jacobian(idx[static_cast<std::size_t>(i)], idx[static_cast<std::size_t>(j)]);
        }
      }
      const Eigen::VectorXd step = jac.fullPivLu().solve(-res);
      if (!step.allFinite())
        break;
      Vec3 du = Vec3::Zero();
      for (int i = 0; i < k; ++i)
        du(idx[static_cast<std::size_t>(i)]) = step(i);
      // Limit the step: drafts to a quarter of the hull size, angles to 0.2 rad.
      double scale = 1.0;
      if (std::abs(du(0)) > maxDraftStep)
        scale = std::min(scale, maxDraftStep / std::abs(du(0)));
      for (int i = 1; i < 3; ++i) {
        if (std::abs(du(i)) > maxAngleStep)
          scale = std::min(scale, maxAngleStep / std::abs(du(i)));
      }
      du *= scale;
      // Backtracking line search.
      bool accepted = false;
      double lambda = 1.0;
      for (int ls = 0; ls < 12; ++ls) {
        FloatingPosition trial{pos.draft + lambda * du(0), pos.heel + lambda * du(1),
                               pos.trim + lambda * du(2)};
        const double lim = 0.5 * kPi - 1e-6;
        trial.heel = std::clamp(trial.heel, -lim, lim);
        trial.trim = std::clamp(trial.trim, -lim, lim);
        const auto [lo, hi] = draftRange(trial.heel, trial.trim);
        trial.draft = std::clamp(trial.draft, lo, hi);
        const FloatingResidual ft = evaluate(trial);
        const double mt = merit(ft);
        if (mt < m0 * (1.0 - 1e-4 * lambda) || mt <= m_opt.tolerance) {
          pos = trial;
          fr = ft;
          m0 = mt;
          accepted = true;
          break;
        }
        lambda *= 0.5;
      }
      if (!accepted)
        break;
      out.iterations = it + 1;
    }
    if (m0 <= m_opt.tolerance)
      out.converged = true;
    out.position = pos;
    out.residual = fr.residual;
    return out;
  }

  // Positive definite heave-roll-pitch stiffness at a position (symmetric part).
  bool stableAt(const FloatingPosition& pos) const {
    const Pose pose = makePose(m_zBase, pos);
    const WetIntegrals w = integrate(m_mesh, pose);
    const Mat6 c = restoringMatrix(w, pose.zw, m_opt.rho, m_opt.g, m_mass, pose.r * m_cog, true);
    const Mat3 k = c.block<3, 3>(2, 2);
    const Mat3 sym = 0.5 * (k + k.transpose());
    Eigen::LLT<Mat3> llt(sym);
    return llt.info() == Eigen::Success;
  }

  // Draft and trim at a fixed heel for the target volume and no trimming moment, starting
  // from a guess (draft re-solved first so the start has the right volume).
  // An open hull heeled until its deck opening reaches the water may not reach the volume:
  // the point is then reported as not converged.
  Equilibrium freeTrim(double heel, double draftGuess, double trimGuess) const {
    Equilibrium e;
    e.position = FloatingPosition{draftGuess, heel, trimGuess};
    try {
      FloatingPosition start{solveDraft(heel, trimGuess, draftGuess), heel, trimGuess};
      e = newton(start, {true, false, true});
      if (!e.converged && trimGuess != 0.0) {
        start = FloatingPosition{solveDraft(heel, 0.0, draftGuess), heel, 0.0};
        e = newton(start, {true, false, true});
      }
    } catch (const InputError&) {
      e.converged = false;
    }
    return e;
  }

  double size() const { return m_size; }
  double weight() const { return m_mass * m_opt.g; }
  const FloatOptions& options() const { return m_opt; }

 private:
  const Mesh& m_mesh;
  double m_mass;
  Vec3 m_cog;
  FloatOptions m_opt;
  double m_zBase = 0.0;
  double m_size = 1.0;
};

// The stable free-floating equilibrium nearest to upright, by scanning the free-trim heeling
// moment Mx(heel) outward from zero in 2 deg steps on both sides for a downward zero crossing
// (Mx > 0 before, < 0 after: a righting moment either side), then Illinois regula falsi.
std::optional<Equilibrium> scanHeel(const FloatingProblem& prob, double draft0, int* iterations) {
  struct Sample {
    double heel;
    double mx;
    double draft;
    double trim;
    bool ok;
  };
  auto sample = [&](double heel, double dGuess, double tGuess) {
    const Equilibrium e = prob.freeTrim(heel, dGuess, tGuess);
    *iterations += e.iterations;
    return Sample{heel, e.residual(1), e.position.draft, e.position.trim, e.converged};
  };
  const double step = deg2rad(2.0);
  const int nSteps = 44;
  const Sample s0 = sample(0.0, draft0, 0.0);
  Sample prevPos = s0;
  Sample prevNeg = s0;
  for (int k = 1; k <= nSteps; ++k) {
    for (int side = 0; side < 2; ++side) {
      Sample& prev = side == 0 ? prevPos : prevNeg;
      const double heel = (side == 0 ? 1.0 : -1.0) * k * step;
      const Sample cur = sample(heel, prev.draft, prev.trim);
      // Bracket ordered by heel: a = lower heel, b = higher heel.
      const Sample a = side == 0 ? prev : cur;
      const Sample b = side == 0 ? cur : prev;
      prev = cur;
      if (!(a.ok && b.ok && a.mx >= 0.0 && b.mx <= 0.0 && (a.mx > 0.0 || b.mx < 0.0)))
        continue;
      // Illinois regula falsi on Mx(heel).
      Sample lo = a, hi = b;
      int lastSide = 0;
      Sample best = std::abs(a.mx) < std::abs(b.mx) ? a : b;
      for (int it = 0; it < 60; ++it) {
        if (std::abs(best.mx) <= prob.options().tolerance * prob.weight() * prob.size())
          break;
        double fl = lo.mx, fh = hi.mx;
        if (lastSide == 1)
          fl *= 0.5;
        if (lastSide == -1)
          fh *= 0.5;
        double h = lo.heel - fl * (hi.heel - lo.heel) / (fh - fl);
        if (!(h > lo.heel && h < hi.heel))
          h = 0.5 * (lo.heel + hi.heel);
        const Sample mid = sample(h, 0.5 * (lo.draft + hi.draft), 0.5 * (lo.trim + hi.trim));
        if (!mid.ok)
          break;
        if (std::abs(mid.mx) < std::abs(best.mx))
          best = mid;
        if (mid.mx > 0.0) {
          lo = mid;
          lastSide = -1;
        } else {
          hi = mid;
          lastSide = 1;
        }
        if (hi.heel - lo.heel < 1e-13)
          break;
      }
      Equilibrium e;
      e.position = FloatingPosition{best.draft, best.heel, best.trim};
      return e;
    }
  }
  return std::nullopt;
}

}  // namespace

double baselineZ(const Mesh& mesh) {
  checkMesh(mesh);
  double z = kInf;
  for (const Face& f : mesh.faces()) {
    for (int i = 0; i < f.size(); ++i) {
      z = std::min(z,
                   mesh.vertices()[static_cast<std::size_t>(f.v[static_cast<std::size_t>(i)])].z());
    }
  }
  return z;
}

double designDraft(const Mesh& mesh) {
  return -baselineZ(mesh);
}

Hydrostatics hydrostatics(const Mesh& mesh, const FloatingPosition& position,
                          const HydrostaticsOptions& options) {
  checkMesh(mesh);
  checkDensity(options.rho, options.g);
  checkAngles(position);
  Hydrostatics h;
  h.position = position;
  h.zBaseline = baselineZ(mesh);
  const Pose pose = makePose(h.zBaseline, position);
  const WetIntegrals w = integrate(mesh, pose);
  const double size = hullSize(mesh);
  if (!(w.volume > 1e-12 * size * size * size) || !(w.area > 0.0)) {
    std::ostringstream msg;
    if (w.area > 0.0 && w.volume < -1e-12 * size * size * size) {
      // A negative displaced volume: the faces are turned inside out (or an opening lets the
      // waterplane close the wrong side), not a hull that floats too high.
      msg << "the wetted part encloses a negative volume (" << w.volume
          << " m3): the mesh's normals point into the hull, or it is open under water; "
             "`seaway mesh info` diagnoses it and `seaway mesh convert --repair` turns the "
             "faces outward";
    } else {
      msg << "the hull is not immersed at draft " << position.draft
          << " m (its lowest point is at z = " << h.zBaseline << " m)";
    }
    throw InputError(msg.str());
  }
  const Mat3 rt = pose.r.transpose();
  const double v = w.volume;
  const double rho = options.rho;
  // Volume and centre of buoyancy.
  h.volume = v;
  h.displacement = rho * v;
  const Vec3 bq(w.vx / v, w.vy / v, pose.zw + w.vd / v);
  h.centreOfBuoyancy = rt * bq;
  h.lcb = h.centreOfBuoyancy.x();
  h.tcb = h.centreOfBuoyancy.y();
  h.vcb = h.centreOfBuoyancy.z();
  h.kb = h.vcb - h.zBaseline;
  // Waterplane: area, centre of flotation and second moments about it (parallel axes).
  h.waterplaneArea = w.awp;
  Vec3 fq(0.0, 0.0, pose.zw);
  if (w.awp > 0.0) {
    fq.x() = w.sx / w.awp;
    fq.y() = w.sy / w.awp;
  }
  h.centreOfFlotation = rt * fq;
  h.lcf = h.centreOfFlotation.x();
  h.tcf = h.centreOfFlotation.y();
  h.it = w.syy - w.awp * fq.y() * fq.y();
  h.il = w.sxx - w.awp * fq.x() * fq.x();
  h.ixy = w.sxy - w.awp * fq.x() * fq.y();
  h.bmt = h.it / v;
  h.bml = h.il / v;
  h.kmt = h.kb + h.bmt;
  h.kml = h.kb + h.bml;
  // Centre of gravity: given, or at height kg on the earth vertical through B.
  bool hasG = false;
  Vec3 gq = Vec3::Zero();
  if (options.cog) {
    h.centreOfGravity = *options.cog;
    hasG = true;
  } else if (options.kg) {
    const double zg = h.zBaseline + *options.kg;
    const double lambda = (zg - h.centreOfBuoyancy.z()) / pose.n.z();
    h.centreOfGravity = h.centreOfBuoyancy + lambda * pose.n;
    hasG = true;
  }
  if (hasG) {
    gq = pose.r * h.centreOfGravity;
    h.gmt = bq.z() - gq.z() + h.bmt;
    h.gml = bq.z() - gq.z() + h.bml;
  }
  // Surface, sections and form coefficients from the wetted extents.
  h.wettedArea = w.area;
  h.midshipArea = sectionArea(mesh, position, options.midshipX);
  h.wettedLength = w.xmax - w.xmin;
  h.wettedBeam = w.ymax - w.ymin;
  h.wettedDepth = -w.dmin;
  const double len = options.lpp ? *options.lpp : h.wettedLength;
  const double beam = h.wettedBeam;
  const double depth = h.wettedDepth;
  if (len > 0.0 && beam > 0.0 && depth > 0.0) {
    h.cb = v / (len * beam * depth);
    h.cw = w.awp / (len * beam);
    h.cm = h.midshipArea / (beam * depth);
    h.cp = h.midshipArea > 0.0 ? v / (h.midshipArea * len) : kNaN;
  }
  h.closureError = std::hypot(w.nx, w.ny);
  h.restoring = restoringMatrix(w, pose.zw, rho, options.g, rho * v, gq, hasG);
  return h;
}

double sectionArea(const Mesh& mesh, const FloatingPosition& position, double x) {
  checkMesh(mesh);
  checkAngles(position);
  const double zBase = baselineZ(mesh);
  const Pose pose = makePose(zBase, position);
  const Vec3& n = pose.n;
  const double g2 = n.y() * n.y() + n.z() * n.z();
  if (!(g2 > 1e-12))
    return kNaN;
  double area = 0.0;
  // Area of the immersed section by the 2-D divergence theorem with F = t grad t / |grad t|^2
  // (div F = 1), t the height above the free surface in the section plane: F vanishes on the
  // waterline, so only the hull's cut segments contribute, int t (grad t . nu) dl / |grad t|^2
  // with nu the outward normal of the section (the face normal projected on the plane).
  auto emit = [&](const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
    const Vec3* p[3] = {&a.p, &b.p, &c.p};
    const Vec3 normal = (b.p - a.p).cross(c.p - a.p);
    const double ny = normal.y(), nz = normal.z();
    const double len = std::hypot(ny, nz);
    if (!(len > 1e-14 * normal.norm()) || len == 0.0)
      return;
    Vec3 cut[2];
    int nCut = 0;
    for (int i = 0; i < 3; ++i) {
      const Vec3& pi = *p[i];
      const Vec3& pj = *p[(i + 1) % 3];
      const bool si = pi.x() >= x;
      const bool sj = pj.x() >= x;
      if (si == sj || nCut == 2)
        continue;
      const double t = (x - pi.x()) / (pj.x() - pi.x());
      cut[nCut++] = pi + t * (pj - pi);
    }
    if (nCut != 2)
      return;
    const double seg = std::hypot(cut[1].y() - cut[0].y(), cut[1].z() - cut[0].z());
    const double t0 = n.dot(cut[0]) - pose.zw;
    const double t1 = n.dot(cut[1]) - pose.zw;
    area += seg * 0.5 * (t0 + t1) * (n.y() * ny + n.z() * nz) / (len * g2);
  };
  const std::vector<Vec3>& verts = mesh.vertices();
  auto clip = [&](int i, int j, int k) {
    const Vec3& a = verts[static_cast<std::size_t>(i)];
    const Vec3& b = verts[static_cast<std::size_t>(j)];
    const Vec3& c = verts[static_cast<std::size_t>(k)];
    const bool ga = a.x() >= x, gb = b.x() >= x, gc = c.x() >= x;
    if (ga == gb && gb == gc)
      return;
    clipTriangle(a, b, c, n.dot(a) - pose.zw, n.dot(b) - pose.zw, n.dot(c) - pose.zw, emit);
  };
  for (const Face& f : mesh.faces()) {
    clip(f.v[0], f.v[1], f.v[2]);
    if (f.isQuad())
      clip(f.v[0], f.v[2], f.v[3]);
  }
  return area;
}

Vec6 hydrostaticForce(const Mesh& mesh, const FloatingPosition& position, const Vec3& ref,
                      double rho, double g) {
  checkMesh(mesh);
  checkDensity(rho, g);
  checkAngles(position);
  const Pose pose = makePose(baselineZ(mesh), position);
  const WetIntegrals w = integrate(mesh, pose);
  // F = rho g int d n dS, M = rho g int d (q - ref) x n dS in earth-aligned axes, then to body.
  const double rg = rho * g;
  const Vec3 refq = pose.r * ref;
  const Vec3 f = rg * w.force;
  const Vec3 m = rg * w.moment - refq.cross(f);
  const Mat3 rt = pose.r.transpose();
  Vec6 out;
  out.head<3>() = rt * f;
  out.tail<3>() = rt * m;
  return out;
}

FloatingResidual floatingResidual(const Mesh& mesh, double mass, const Vec3& cog,
                                  const FloatingPosition& position, const FloatOptions& options) {
  checkAngles(position);
  const FloatingProblem prob(mesh, mass, cog, options);
  return prob.evaluate(position);
}

double draftForDisplacement(const Mesh& mesh, double mass, double heel, double trim,
                            const FloatOptions& options) {
  checkAngles({0.0, heel, trim});
  const FloatingProblem prob(mesh, mass, Vec3::Zero(), options);
  return prob.solveDraft(heel, trim, kNaN);
}

std::vector<GzPoint> gzCurve(const Mesh& mesh, double mass, const Vec3& cog,
                             const std::vector<double>& heels, const FloatOptions& options) {
  const FloatingProblem prob(mesh, mass, cog, options);
  for (double heel : heels)
    checkAngles({0.0, heel, 0.0});
  std::vector<GzPoint> out;
  out.reserve(heels.size());
  // Upright free-trim start, then continuation from the previous heel.
  double draft = prob.solveDraft(0.0, 0.0, kNaN);
  double trim = 0.0;
  for (double heel : heels) {
    const Equilibrium e = prob.freeTrim(heel, draft, trim);
    GzPoint p;
    p.heel = heel;
    p.draft = e.position.draft;
    p.trim = e.position.trim;
    p.converged = e.converged;
    p.gz = e.converged ? -e.residual(1) / prob.weight() : kNaN;
    out.push_back(p);
    if (e.converged) {
      draft = e.position.draft;
      trim = e.position.trim;
    }
  }
  return out;
}

Equilibrium equilibrium(const Mesh& mesh, double mass, const Vec3& cog,
                        const FloatOptions& options) {
  const FloatingProblem prob(mesh, mass, cog, options);
  const double draft0 = prob.solveDraft(0.0, 0.0, kNaN);
  Equilibrium e = prob.newton(FloatingPosition{draft0, 0.0, 0.0}, {true, true, true});
  if (e.converged)
    e.stable = prob.stableAt(e.position);
  if (e.converged && e.stable)
    return e;
  // Fallback: bracket the stable heel by the free-trim heeling moment, then polish.
  int iterations = e.iterations;
  const std::optional<Equilibrium> scan = scanHeel(prob, draft0, &iterations);
  if (!scan) {
    e.iterations = iterations;
    return e;
  }
  Equilibrium polished = prob.newton(scan->position, {true, true, true});
  polished.iterations += iterations;
  if (!polished.converged) {
    polished.position = scan->position;
    const FloatingResidual fr = prob.evaluate(scan->position);
    polished.residual = fr.residual;
    const Vec3 sc = prob.scaled(fr.residual);
    polished.converged = sc.cwiseAbs().maxCoeff() <= 1e3 * options.tolerance;
  }
  polished.stable = prob.stableAt(polished.position);
  return polished;
}

SectionShape sectionShape(const Mesh& wetted, double x) {
  SectionShape out;
  out.x = x;
  if (wetted.empty())
    return out;
  const double tol = 1e-6 * std::max(1.0, wetted.bounds().extent().norm());
  const std::vector<Vec3>& vs = wetted.vertices();
  double ymin = std::numeric_limits<double>::infinity(), ymax = -ymin, zmin = 0.0;
  double twiceArea = 0.0;
  bool any = false;
  for (const Face& f : wetted.faces()) {
    const int n = f.size();
    Vec3 cut[2];
    int nCut = 0;
    for (int k = 0; k < n && nCut < 2; ++k) {
      const Vec3& a = vs[f.v[k]];
      const Vec3& b = vs[f.v[(k + 1) % n]];
      if ((a.x() >= x) == (b.x() >= x))
        continue;
      const double t = (x - a.x()) / (b.x() - a.x());
      cut[nCut++] = a + t * (b - a);
    }
    if (nCut != 2)
      continue;
    any = true;
    // Orient the segment along n x e_x, which runs one way round the section for an outward
    // normal, so that the shoelace sum gives the enclosed area (the waterline adds nothing).
    const Vec3 normal = (vs[f.v[1]] - vs[f.v[0]]).cross(vs[f.v[2]] - vs[f.v[0]]);
    const Vec3 along = normal.cross(Vec3::UnitX());
    if ((cut[1] - cut[0]).dot(along) < 0.0)
      std::swap(cut[0], cut[1]);
    twiceArea += cut[0].y() * cut[1].z() - cut[0].z() * cut[1].y();
    for (const Vec3& c : cut) {
      zmin = std::min(zmin, c.z());
      if (c.z() > -tol) {
        ymin = std::min(ymin, c.y());
        ymax = std::max(ymax, c.y());
      }
    }
  }
  if (!any)
    return out;
  out.area = std::abs(0.5 * twiceArea);
  out.beam = ymax > ymin ? ymax - ymin : 0.0;
  out.draft = -zmin;
  return out;
}

}  // namespace seaway::geometry
