#include "seaway/hydro/pressure_forces.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "seaway/geometry/clip.h"
#include "seaway/parallel.h"
#include "seaway/system/model.h"
#include "seaway/waves/dispersion.h"
#include "seaway/waves/wave_field.h"

namespace seaway::hydro {

using system::StageContext;
using system::StageOutput;

namespace {

// Integrals of a linear pressure over a triangle (corners r0..r2 relative to the moment
// point, pressures p0..p2): F = -int p n dS, M = -int p (r x n) dS. With linear shape
// functions int N_i N_j dA = A (1 + delta_ij) / 12.
inline void addTriangle(const Vec3& r0, const Vec3& r1, const Vec3& r2, double p0, double p1,
                        double p2, Vec3& force, Vec3& moment) {
  const Vec3 areaVec = 0.5 * (r1 - r0).cross(r2 - r0);
  const double ps = p0 + p1 + p2;
  force -= (ps / 3.0) * areaVec;
  const Vec3 pr = (ps * (r0 + r1 + r2) + p0 * r0 + p1 * r1 + p2 * r2) / 12.0;
  moment -= pr.cross(areaVec);
}

// Linear depth factor of the dynamic pressure at z <= 0: e^{kz} in deep water,
// cosh(k(z + h)) / cosh(kh) at finite depth h.
double depthFactor(double k, double depth, double z) {
  if (!std::isfinite(depth) || k * depth > 30.0)
    return std::exp(k * std::min(z, 0.0));
  const double zc = std::clamp(z, -depth, 0.0);
  return std::cosh(k * (zc + depth)) / std::cosh(k * depth);
}

}  // namespace

Vec6c froudeKrylovUnit(const geometry::Mesh& triangulated, const Mat3& R, const Vec3& p0, double k,
                       double depth, double mu, double rho, double g, const Vec3& ref) {
  Vec6c x = Vec6c::Zero();
  const double cm = std::cos(mu), sm = std::sin(mu);
  for (std::size_t i = 0; i < triangulated.faceCount(); ++i) {
    const Vec3 r = triangulated.faceCentroid(i);
    const Vec3 a = triangulated.faceAreaVector(i);
    const Vec3 rw = R * r + p0;
    const double phase = -k * (rw.x() * cm + rw.y() * sm);
    const std::complex<double> p = rho * g * depthFactor(k, depth, rw.z()) *
                                   std::complex<double>(std::cos(phase), std::sin(phase));
    const Vec3 m = (r - ref).cross(a);
    for (int d = 0; d < 3; ++d) {
      x[d] -= p * a[d];
      x[d + 3] -= p * m[d];
    }
  }
  return x;
}

NonlinearPressureForce::NonlinearPressureForce(const geometry::Mesh& hullBody, double rho, double g)
    : m_rho(rho), m_g(g) {
  const std::size_t nv = hullBody.vertexCount();
  const auto& v = hullBody.vertices();
  m_meshIndex.resize(nv);
  for (std::size_t i = 0; i < nv; ++i)
    m_meshIndex[i] = static_cast<int>(i);
  std::stable_sort(m_meshIndex.begin(), m_meshIndex.end(), [&](int a, int b) {
    return v[static_cast<std::size_t>(a)].z() < v[static_cast<std::size_t>(b)].z();
  });
  std::vector<int> sortedIndex(nv);
  m_vB.resize(3, static_cast<Eigen::Index>(nv));
  for (std::size_t i = 0; i < nv; ++i) {
    const auto m = static_cast<std::size_t>(m_meshIndex[i]);
    sortedIndex[m] = static_cast<int>(i);
    m_vB.col(static_cast<Eigen::Index>(i)) = v[m];
  }
  for (const geometry::Face& f : hullBody.faces()) {
    const int a = sortedIndex[static_cast<std::size_t>(f.v[0])];
    const int b = sortedIndex[static_cast<std::size_t>(f.v[1])];
    const int c = sortedIndex[static_cast<std::size_t>(f.v[2])];
    m_triangles.push_back({a, b, c});
    if (f.isQuad())
      m_triangles.push_back({a, c, sortedIndex[static_cast<std::size_t>(f.v[3])]});
  }
  m_wet.reserve(m_triangles.size());
  for (const auto& tri : m_triangles) {
    const Vec3 r0 = m_vB.col(tri[0]), r1 = m_vB.col(tri[1]), r2 = m_vB.col(tri[2]);
    WetTriangle w;
    w.area = 0.5 * (r1 - r0).cross(r2 - r0);
    w.areaSize = w.area.norm();
    const Vec3 sum = r0 + r1 + r2;
    w.momentWeight[0] = ((sum + r0) / 12.0).cross(w.area);
    w.momentWeight[1] = ((sum + r1) / 12.0).cross(w.area);
    w.momentWeight[2] = ((sum + r2) / 12.0).cross(w.area);
    m_wet.push_back(w);
  }
  m_skipped.assign(nv, 0);
  m_needed.reserve(nv);
  m_neededE.resize(3, static_cast<Eigen::Index>(nv));
  m_neededEta.resize(static_cast<Eigen::Index>(nv));
  m_neededP.resize(static_cast<Eigen::Index>(nv));
  m_vE.resize(3, m_vB.cols());
  m_eta.setZero(m_vB.cols());
  m_pdyn.setZero(m_vB.cols());
  m_pressure.setZero(m_vB.cols());
  m_height.setZero(m_vB.cols());
  m_chunkSums.resize((m_triangles.size() + kChunk - 1) / kChunk);
  m_waiting.resize(m_chunkSums.size());
  for (auto& w : m_waiting)
    w.reserve(kChunk);
}

Eigen::VectorXd NonlinearPressureForce::vertexPressure() const {
  Eigen::VectorXd out(m_pressure.size());
  // Zero where dry (the integration does not read those corners' values).
  for (Eigen::Index i = 0; i < m_pressure.size(); ++i)
    out[m_meshIndex[static_cast<std::size_t>(i)]] = m_height[i] > 0.0 ? 0.0 : m_pressure[i];
  return out;
}

Eigen::Matrix3Xd NonlinearPressureForce::vertexPositions() const {
  Eigen::Matrix3Xd out(3, m_vE.cols());
  for (Eigen::Index i = 0; i < m_vE.cols(); ++i)
    out.col(m_meshIndex[static_cast<std::size_t>(i)]) = m_vE.col(i);
  return out;
}

Vec6 NonlinearPressureForce::force(double t, const Vec3& p_EB_E, const Mat3& R_EB,
                                   const waves::WaveField* waves, double ramp) const {
  // Hull vertices in E, the incident wave at them, the wetted indicator and the pressure.
  m_vE.noalias() = R_EB * m_vB;
  m_vE.colwise() += p_EB_E;
  const bool withWaves = waves && ramp > 0.0;
  thread_local waves::WaveWorkspace workspace;
  if (withWaves) {
    // The wave where a wetted triangle may need it: every block of vertices that is not wholly
    // above the (ramped) wave gets its elevation and pressure; blocks above it keep skipped 1
    // (elevation only) or, where a partial sum of the wave proves them dry (the deck, the
    // upper topsides), skipped 3 (no elevation: height +infinity). The triangles that need a
    // skipped corner are integrated after those corners are evaluated (below).
    const double r = std::min(ramp, 1.0);
    waves->evaluate(t, m_vE, m_eta, m_pdyn, workspace,
                    waves::WaveField::PressureSkip{m_skipped.data(), r, true});
    if (ramp < 1.0) {
      m_eta *= ramp;
      m_pdyn *= ramp;
    }
    for (Eigen::Index i = 0; i < m_height.size(); ++i) {
      m_height[i] = m_skipped[static_cast<std::size_t>(i)] == 3
                        ? std::numeric_limits<double>::infinity()
                        : m_vE(2, i) - m_eta[i];
    }
  } else {
    m_eta.setZero();
    m_pdyn.setZero();
    m_height = m_vE.row(2).transpose();
  }
  m_pressure = (-m_rho * m_g) * m_vE.row(2).transpose() + m_pdyn;
  // Integrate over the wetted part of each triangle, in B about the body origin (the
  // corners' body coordinates; the pressure is a scalar, so no frame turns): chunks of
  // triangles, each summed on its own, then the chunk sums in order. A wholly wetted triangle
  // takes its precomputed geometry; a triangle cut by the wave is clipped. A triangle not
  // wholly dry with a corner whose pressure was skipped waits in its chunk's list; its corners
  // are evaluated together after the chunks, and it is added to its chunk's sum then, so the
  // result does not depend on the number of threads.
  const std::size_t nTri = m_triangles.size();
  const std::size_t nChunks = m_chunkSums.size();
  // Adds triangle k's wetted part (its corners' heights h and pressures).
  auto integrate = [&](std::size_t k, double h0, double h1, double h2, Vec3& forceB, Vec3& momentB,
                       double& area) {
    const auto& tri = m_triangles[k];
    const double p0 = m_pressure[tri[0]], p1 = m_pressure[tri[1]], p2 = m_pressure[tri[2]];
    if (h0 <= 0.0 && h1 <= 0.0 && h2 <= 0.0) {
      const WetTriangle& w = m_wet[k];
      forceB -= ((p0 + p1 + p2) / 3.0) * w.area;
      momentB -= p0 * w.momentWeight[0] + p1 * w.momentWeight[1] + p2 * w.momentWeight[2];
      area += w.areaSize;
      return;
    }
    const Vec3 pc(p0, p1, p2);
    geometry::clipTriangle(m_vB.col(tri[0]), m_vB.col(tri[1]), m_vB.col(tri[2]), h0, h1, h2,
                           [&](const geometry::ClipVertex& a, const geometry::ClipVertex& b,
                               const geometry::ClipVertex& cv) {
                             addTriangle(a.p, b.p, cv.p, a.w.dot(pc), b.w.dot(pc), cv.w.dot(pc),
                                         forceB, momentB);
                             area += 0.5 * (b.p - a.p).cross(cv.p - a.p).norm();
                           });
  };
  auto chunk = [&](std::size_t c) {
    Vec3 forceB = Vec3::Zero();
    Vec3 momentB = Vec3::Zero();
    double area = 0.0;
    std::vector<int>& waiting = m_waiting[c];
    waiting.clear();
    const std::size_t last = std::min(nTri, (c + 1) * kChunk);
    for (std::size_t k = c * kChunk; k < last; ++k) {
      const auto& tri = m_triangles[k];
      const double h0 = m_height[tri[0]], h1 = m_height[tri[1]], h2 = m_height[tri[2]];
      if (h0 > 0.0 && h1 > 0.0 && h2 > 0.0)
        continue;
      if (withWaves && (m_skipped[static_cast<std::size_t>(tri[0])] |
                        m_skipped[static_cast<std::size_t>(tri[1])] |
                        m_skipped[static_cast<std::size_t>(tri[2])]) != 0) {
        waiting.push_back(static_cast<int>(k));
        continue;
      }
      integrate(k, h0, h1, h2, forceB, momentB, area);
    }
    m_chunkSums[c] = {forceB.x(),  forceB.y(),  forceB.z(), momentB.x(),
                      momentB.y(), momentB.z(), area};
  };
  // Threads where there are at least two chunks each.
  const int threads = static_cast<int>(std::max<std::size_t>(
      1, std::min<std::size_t>(static_cast<std::size_t>(stageThreads()), nChunks / 2)));
  // Every chunk through fn, on the threads. One thread: no parallel region at all (libgomp
  // allocates a team for one even when its `if` clause is false, and the step allocates
  // nothing; StepAllocation checks it).
  auto forEachChunk = [&](const auto& fn) {
    if (threads > 1) {
#if defined(_OPENMP)
#pragma omp parallel for num_threads(threads) schedule(static)
#endif
      for (std::size_t c = 0; c < nChunks; ++c)
        fn(c);
    } else {
      for (std::size_t c = 0; c < nChunks; ++c)
        fn(c);
    }
  };
  forEachChunk(chunk);
  if (withWaves) {
    // The skipped corners of the waiting triangles, each once, in chunk order: their whole
    // elevation and pressure (the same kernel on the same values gives the bits a first-pass
    // evaluation gives), then the waiting triangles into their chunks' sums.
    m_needed.clear();
    for (std::size_t c = 0; c < nChunks; ++c) {
      for (const int k : m_waiting[c]) {
        for (const int v : m_triangles[static_cast<std::size_t>(k)]) {
          unsigned char& s = m_skipped[static_cast<std::size_t>(v)];
          if (s == 1 || s == 3) {
            s = 2;
            m_needed.push_back(v);
          }
        }
      }
    }
    if (!m_needed.empty()) {
      const auto m = static_cast<Eigen::Index>(m_needed.size());
      for (Eigen::Index i = 0; i < m; ++i)
        m_neededE.col(i) = m_vE.col(m_needed[static_cast<std::size_t>(i)]);
      waves->evaluate(t, m_neededE.leftCols(m), m_neededEta.head(m), m_neededP.head(m), workspace);
      for (Eigen::Index i = 0; i < m; ++i) {
        const auto v = m_needed[static_cast<std::size_t>(i)];
        const double e = ramp < 1.0 ? m_neededEta[i] * ramp : m_neededEta[i];
        const double pd = ramp < 1.0 ? m_neededP[i] * ramp : m_neededP[i];
        m_eta[v] = e;
        m_pdyn[v] = pd;
        m_height[v] = m_vE(2, v) - e;
        m_pressure[v] = (-m_rho * m_g) * m_vE(2, v) + pd;
      }
    }
    auto waitingChunk = [&](std::size_t c) {
      if (m_waiting[c].empty())
        return;
      Vec3 forceB = Vec3::Zero();
      Vec3 momentB = Vec3::Zero();
      double area = 0.0;
      for (const int k : m_waiting[c]) {
        const auto& tri = m_triangles[static_cast<std::size_t>(k)];
        integrate(static_cast<std::size_t>(k), m_height[tri[0]], m_height[tri[1]], m_height[tri[2]],
                  forceB, momentB, area);
      }
      auto& sum = m_chunkSums[c];
      const double add[7] = {forceB.x(),  forceB.y(),  forceB.z(), momentB.x(),
                             momentB.y(), momentB.z(), area};
      for (std::size_t d = 0; d < 7; ++d)
        sum[d] += add[d];
    };
    forEachChunk(waitingChunk);
  }
  Vec6 tau = Vec6::Zero();
  double area = 0.0;
  for (const auto& s : m_chunkSums) {
    for (int d = 0; d < 6; ++d)
      tau[d] += s[static_cast<std::size_t>(d)];
    area += s[6];
  }
  m_wettedArea = area;
  return tau;
}

void NonlinearPressureForce::evaluate(const StageContext& ctx, StageOutput& out) const {
  const auto& s = ctx.ship;
  out.f.head<6>() += force(s.t, s.eta.head<3>(), s.R_EB, s.waves, s.model->rampFactor(s.t));
}

LinearRestoringForce::LinearRestoringForce(const Mat6& restoring, const Vec6& eta0,
                                           const Vec6& tau0)
    : m_C(restoring), m_eta0(eta0), m_tau0(tau0) {}

Vec6 LinearRestoringForce::delta(const system::ShipKinematics& ship) const {
  // Only heave, roll and pitch have hydrostatic stiffness; the horizontal position and yaw
  // enter through the columns of C, which are zero.
  Vec6 d = ship.eta - m_eta0;
  d[kSurge] = d[kSway] = d[kYaw] = 0.0;
  return d;
}

void LinearRestoringForce::evaluate(const StageContext& ctx, StageOutput& out) const {
  // The restoring forces derive from the potential V = 1/2 d^T C d - tau0^T d in the pose
  // coordinates; their body-frame generalized forces are tau = -J(eta)^T dV/d(eta), with
  // J = diag(R_EB, T(phi, theta)) the kinematic transform (eta_dot = J nu). For small angles
  // this is tau0 - C d; the form keeps the model exactly conservative at any attitude.
  const Vec6 grad = m_C * delta(ctx.ship) - m_tau0;
  system::addPoseForce(ctx.ship, -grad, out.f);
}

double LinearRestoringForce::energy(const StageContext& ctx) const {
  const Vec6 d = delta(ctx.ship);
  return 0.5 * d.dot(m_C * d) - m_tau0.dot(d);
}

LinearFroudeKrylovForce::LinearFroudeKrylovForce(const geometry::Mesh& meanWetted, const Vec6& eta0,
                                                 const waves::WaveField& waves, double rho,
                                                 double g, double speed, double course) {
  // Each component's pressure amplitude rho g a f(z) e^{i(eps - k (x cos mu + y sin mu))} on the
  // mean surface at t = 0 (ship on its course through the origin), integrated with the panel
  // centroid rule face by face as given; the surface moves at `speed` so the phase advances at the
  // encounter frequency omega - k U cos(mu - course).
  const Mat3 Rc = rotationEB(eta0[kRoll], eta0[kPitch], course);
  const Vec3 p0(0.0, 0.0, eta0[kHeave]);
  const geometry::Mesh& tri = meanWetted;
  for (const waves::WaveComponent& wc : waves.components()) {
    HarmonicComponent c;
    c.omegaE = waves::encounterFrequency(wc.omega, wc.waveNumber, speed, wc.direction - course);
    c.x = wc.amplitude * std::complex<double>(std::cos(wc.phase), std::sin(wc.phase)) *
          froudeKrylovUnit(tri, Rc, p0, wc.waveNumber, waves.depth(), wc.direction, rho, g,
                           Vec3::Zero());
    m_components.push_back(c);
  }
}

Vec6 LinearFroudeKrylovForce::force(double t) const {
  return harmonicSum(m_components, t);
}

void LinearFroudeKrylovForce::evaluate(const StageContext& ctx, StageOutput& out) const {
  system::addPoseForce(ctx.ship, ctx.ship.model->rampFactor(ctx.ship.t) * force(ctx.ship.t), out.f);
}

void GravityForce::evaluate(const StageContext& ctx, StageOutput& out) const {
  const Vec3 w = ctx.ship.R_EB.transpose() * Vec3(0.0, 0.0, -m_mass * m_g);
  out.f.head<3>() += w;
  out.f.segment<3>(3) += m_cog.cross(w);
}

double GravityForce::energy(const StageContext& ctx) const {
  return m_mass * m_g * (ctx.ship.eta[kHeave] + (ctx.ship.R_EB * m_cog).z());
}

void ConstantRadiationForce::evaluate(const StageContext& ctx, StageOutput& out) const {
  // In the radiation frame (system::radiationFrame): F = -A nu_u' - B nu_u,perturbation.
  const system::RadiationFrame rf = system::radiationFrame(ctx.ship);
  out.M.topLeftCorner<6, 6>() += rf.Q.transpose() * m_A * rf.Q;
  out.f.head<6>() -=
      rf.Q.transpose() * (m_A * rf.qDotNu + m_B * (rf.Q * ctx.ship.nuPerturbation()));
}

geometry::Mesh clipBelowWaterplane(const geometry::Mesh& hullBody, const Vec3& p_EB_E,
                                   const Mat3& R_EB) {
  geometry::Mesh out;
  const geometry::Mesh tri = hullBody.triangulated();
  const auto& v = tri.vertices();
  for (const geometry::Face& f : tri.faces()) {
    const Vec3& a = v[static_cast<std::size_t>(f.v[0])];
    const Vec3& b = v[static_cast<std::size_t>(f.v[1])];
    const Vec3& c = v[static_cast<std::size_t>(f.v[2])];
    const double ha = (R_EB * a + p_EB_E).z();
    const double hb = (R_EB * b + p_EB_E).z();
    const double hc = (R_EB * c + p_EB_E).z();
    geometry::clipTriangle(a, b, c, ha, hb, hc,
                           [&](const geometry::ClipVertex& x, const geometry::ClipVertex& y,
                               const geometry::ClipVertex& z) {
                             const int i = out.addVertex(x.p);
                             const int j = out.addVertex(y.p);
                             const int k = out.addVertex(z.p);
                             out.addTriangle(i, j, k);
                           });
  }
  return out;
}

}  // namespace seaway::hydro
