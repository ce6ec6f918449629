#include "seaway/build/hull_pressure.h"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

#include "seaway/build/hull_girder_loads.h"
#include "seaway/error.h"
#include "seaway/hydro/bem_cache.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway/hydro/radiation_forces.h"
#include "seaway/hydro/section_loads.h"
#include "seaway/system/model.h"
#include "seaway/waves/wave_field.h"

namespace seaway::build {
namespace {

// The slabs of the time-domain loads' scattering (hull_girder_loads.cpp): per slab between
// stations the pieces of the faces in it, about its middle.
std::vector<hydro::ScatteringGroup> loadSlabGroups(const Case& c, const system::Model& m,
                                                   const CaseBemProblem& problem) {
  const CaseMassDistribution dist = caseMassDistribution(c, m.hull);
  const std::vector<double>& stations = loadsSpec(c).stations;
  const hydro::SectionCuts cuts(problem.wetted, problem.bodyAxes, problem.options.referencePoint,
                                stations, dist.neutralAxis);
  const Eigen::Index nf = Eigen::Index(problem.wetted.faceCount());
  const geometry::BoundingBox box = m.hull.bounds();
  std::vector<hydro::ScatteringGroup> groups;
  hydro::Normals aft = hydro::Normals::Zero(6, nf);
  for (int k = 0; k < cuts.cuts(); ++k) {
    hydro::Normals n = hydro::Normals::Zero(6, nf);
    for (const hydro::SectionCuts::Piece& piece : cuts.pieces(k)) {
      if (!(piece.area.total > 0.0))
        continue;
      n.col(piece.face).head<3>() += piece.areaVector;
      n.col(piece.face).tail<3>() += piece.area.first.cross(piece.areaVector / piece.area.total);
    }
    const auto s = std::size_t(k);
    const double from = k == 0 ? box.min.x() : stations[s - 1];
    const double to = s < stations.size() ? stations[s] : box.max.x();
    groups.push_back({0.5 * (from + to), n - aft});
    aft = n;
  }
  return groups;
}

}  // namespace

HullPressureParts::HullPressureParts(Run& run,
                                     std::shared_ptr<const hydro::PanelPressureTable> given)
    : m_table(std::move(given)) {
  const Case& c = run.spec();
  const BuiltModel& built = run.built();
  const system::Model& m = run.simulator().model();
  if (c.hydro.radiation.source != RadiationSource::kBem || !built.coefficients)
    throw InputError(
        "the radiation and diffraction pressure per panel come from the panel method's "
        "potentials: set hydrodynamics.radiation: bem",
        c.path, 0, "hydrodynamics.radiation");
  if (m.speed != 0.0)
    throw InputError(
        "the radiation and diffraction pressure per panel are the zero-speed ones: set "
        "ship.speed to 0",
        c.path, 0, "ship.speed");
  for (std::size_t i = 0; i < m.forces.size(); ++i) {
    const system::ModelSlot& slot = m.forces[i];
    if (const auto* r = dynamic_cast<const hydro::RadiationMemoryForce*>(slot.model.get())) {
      m_memory = r;
      m_memorySlot = i;
    }
    if (const auto* s = dynamic_cast<const hydro::LinearScatteringForce*>(slot.model.get()))
      m_scatteringModel = s;
  }
  if (!m_memory)
    throw InputError("the case has no radiation memory to take the pressure per panel from", c.path,
                     0, "hydrodynamics.radiation");
  CaseBemProblem problem = caseBemProblem(c, built);
  if (!m_table) {
    hydro::CachedPanelTable cached;
    try {
      cached = hydro::cachedPanelPressureTable(problem.wetted, problem.omegas, problem.headings,
                                               problem.options);
    } catch (const InputError& e) {
      throw InputError(std::string("panel method: ") + e.what(), c.path, 0,
                       "hydrodynamics.radiation");
    }
    m_solveSeconds = cached.solveSeconds;
    m_fromCache = cached.fromCache;
    m_table = std::make_shared<const hydro::PanelPressureTable>(std::move(cached.table));
  }
  const hydro::PanelPressureTable& table = *m_table;
  if (table.faces() != Eigen::Index(problem.wetted.faceCount()))
    throw Error("HullPressureParts: the table is another mesh's");
  m_wetted = problem.wetted;
  m_bodyAxes = problem.bodyAxes;
  m_origin = problem.options.referencePoint;
  m_normals = table.normals;
  // The ship's coefficients must be this solution's (a cache of another mesh would not be).
  const hydro::CoefficientDatabase& db = *built.coefficients;
  if (db.omegas.size() != table.omegas.size())
    throw InputError("the ship's coefficients are not the panel method's of this case", c.path, 0,
                     "hydrodynamics.radiation");
  for (std::size_t i = 0; i < db.omegas.size(); ++i) {
    const Mat6 B = m_normals * table.radiation[i].real();
    const double scale = std::max(db.damping[i].cwiseAbs().maxCoeff(), 1e-30);
    if ((B - db.damping[i]).cwiseAbs().maxCoeff() > 1e-6 * scale)
      throw InputError("the ship's coefficients are not the panel method's of this case", c.path, 0,
                       "hydrodynamics.radiation");
  }
  hydro::ImpulseResponseOptions io;
  io.duration = c.hydro.radiation.memory;
  const hydro::ImpulseResponse irf = hydro::impulseResponse(db, io);
  m_radiation = std::make_unique<hydro::RadiationPanelPressure>(table, irf, c.simulation.dt);
  if (m_scatteringModel && m.waves) {
    std::vector<hydro::ScatteringGroup> groups;
    const LoadsSpec& loads = loadsSpec(c);
    if (loads.enabled && loads.timeSeries)
      groups = loadSlabGroups(c, m, problem);
    try {
      m_scattering = std::make_unique<hydro::ScatteringPanelPressure>(table, *m.waves, m.course,
                                                                      std::move(groups));
    } catch (const InputError& e) {
      throw InputError(e.detail(), c.path, 0, "hydrodynamics.radiation.heading_step");
    }
  } else {
    m_scatteringModel = nullptr;
  }
  // The hull's vertices in the panel method's axes, each to the wetted panels meeting there.
  const Mat3 R = problem.bodyAxes;
  const Vec3 shift = problem.options.referencePoint;
  const double tol = m_tolerance = 1e-6 * std::max(m.hull.bounds().extent().norm(), 1e-9);
  using Key = std::tuple<long long, long long, long long>;
  auto key = [&](const Vec3& p) {
    return Key{std::llround(p.x() / tol), std::llround(p.y() / tol), std::llround(p.z() / tol)};
  };
  std::map<Key, std::vector<Eigen::Index>> facesAt;
  for (std::size_t f = 0; f < m_wetted.faceCount(); ++f) {
    const geometry::Face& face = m_wetted.faces()[f];
    for (int k = 0; k < face.size(); ++k)
      facesAt[key(m_wetted.vertices()[std::size_t(face.v[std::size_t(k)])])].push_back(
          Eigen::Index(f));
  }
  m_vertexFaces.resize(m.hull.vertices().size());
  for (std::size_t v = 0; v < m.hull.vertices().size(); ++v) {
    const Vec3 p = R * m.hull.vertices()[v] + shift;
    if (p.z() > tol)
      continue;
    auto it = facesAt.find(key(p));
    std::vector<std::pair<Eigen::Index, double>>& w = m_vertexFaces[v];
    if (it != facesAt.end()) {
      double sum = 0.0;
      for (Eigen::Index f : it->second)
        sum += table.areas[std::size_t(f)];
      for (Eigen::Index f : it->second)
        if (sum > 0.0)
          w.emplace_back(f, table.areas[std::size_t(f)] / sum);
      continue;
    }
    // A vertex the waterline cut moved: the nearest panel's.
    if (const Eigen::Index nearest = panelAt(p); nearest >= 0)
      w.emplace_back(nearest, 1.0);
  }
}

HullPressureParts::~HullPressureParts() = default;

Eigen::Index HullPressureParts::panelAt(const Vec3& x) const {
  if (x.z() > m_tolerance)
    return -1;
  const hydro::PanelPressureTable& table = *m_table;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Index nearest = -1;
  for (std::size_t f = 0; f < table.centroids.size(); ++f) {
    const double d = (table.centroids[f] - x).squaredNorm();
    if (table.areas[f] > 0.0 && d < best) {
      best = d;
      nearest = Eigen::Index(f);
    }
  }
  return nearest;
}

HullPressureParts::Instant HullPressureParts::at(Run& run) const {
  const system::State& s = run.state();
  const system::Model& m = run.simulator().model();
  const auto& history =
      static_cast<const hydro::RadiationMemoryForce::History&>(*s.data[m_memorySlot]);
  if (std::abs(s.t - history.tLast) > 1e-9 * std::max(1.0, std::abs(s.t)))
    throw Error("HullPressureParts::at: the run is not at an accepted step");
  Instant out;
  out.t = s.t;
  const system::ShipKinematics kin = run.simulator().kinematics(s.t, s.x);
  const Vec6 nuDot = run.accelerations();
  const system::RadiationFrame rf = system::radiationFrame(kin);
  const Vec6 uDot = rf.Q * nuDot + rf.qDotNu;
  out.radiation = m_radiation->pressure(*m_memory, history, uDot);
  out.radiationIntegral = -(m_normals * out.radiation);
  out.radiationForce = -m_memory->addedMassInfinite() * uDot +
                       m_memory->memoryForce(history, s.t, rf.Q * kin.nuPerturbation());
  out.diffraction = Eigen::VectorXd::Zero(out.radiation.size());
  if (m_scattering) {
    const double ramp = m.rampFactor(s.t);
    const hydro::ScatteringPanelPressure::Evaluation e = m_scattering->at(s.t);
    out.diffraction = ramp * e.pressure;
    out.scatteringIntegral = ramp * e.force;
    out.scatteringForce = ramp * m_scatteringModel->force(s.t);
  }
  return out;
}

std::vector<double> HullPressureParts::atHullVertices(const Eigen::VectorXd& perFace) const {
  std::vector<double> v(m_vertexFaces.size(), 0.0);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (const auto& [f, w] : m_vertexFaces[i])
      v[i] += w * perFace[f];
  return v;
}

InstantPressure instantPressure(Run& run, const HullPressureParts* parts) {
  const Case& c = run.spec();
  const system::Model& m = run.simulator().model();
  if (c.hydro.level != HydroLevel::kBodyNonlinearFk)
    throw InputError(
        "the pressure at an instant is taken on the instantaneous wetted hull: set "
        "hydrodynamics.level: body-nonlinear-fk",
        c.path, 0, "hydrodynamics.level");
  const system::State& s = run.state();
  const system::ShipKinematics kin = run.simulator().kinematics(s.t, s.x);
  const double ramp = m.rampFactor(s.t);
  InstantPressure out;
  out.t = s.t;
  hydro::NonlinearPressureForce pressure(m.hull, m.rho, m.g);
  out.nonlinear = pressure.force(s.t, kin.eta.head<3>(), kin.R_EB, m.waves.get(), ramp);
  const Vec3 position = kin.eta.head<3>();
  const Mat3 R = kin.R_EB;
  const double rho = m.rho, g = m.g;
  const std::shared_ptr<const waves::WaveField> waves = m.waves;
  std::function<double(const Vec3&)> linear;
  if (parts) {
    const HullPressureParts::Instant now = parts->at(run);
    const Eigen::VectorXd p = now.radiation + now.diffraction;
    const Mat3 R0 = parts->bodyAxes();
    auto toBody = [&](const Vec6& f) {
      Vec6 b;
      b.head<3>() = R0.transpose() * f.head<3>();
      b.tail<3>() = R0.transpose() * f.tail<3>();
      return b;
    };
    out.radiation = toBody(now.radiationIntegral);
    out.diffraction = toBody(now.scatteringIntegral);
    const Vec3 origin = parts->origin();
    linear = [parts, p, R0, origin](const Vec3& xB) {
      const Eigen::Index f = parts->panelAt(R0 * xB + origin);
      return f >= 0 ? p[f] : 0.0;
    };
  }
  const double t = s.t;
  out.field = [=](const Vec3& xB) {
    const Vec3 xE = position + R * xB;
    double p = 0.0;
    const double eta = waves ? ramp * waves->elevation(t, xE.x(), xE.y()) : 0.0;
    if (xE.z() <= eta)
      p = -rho * g * xE.z() + (waves ? ramp * waves->pressure(t, xE) : 0.0);
    return linear ? p + linear(xB) : p;
  };
  const Vec6 total = out.nonlinear + out.radiation + out.diffraction;
  out.force = total.head<3>();
  out.moment = total.tail<3>();
  return out;
}

}  // namespace seaway::build
