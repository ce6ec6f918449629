#include "seaway/build/hull_girder_loads.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "seaway/build/hull_modes.h"
#include "seaway/control/sensor.h"
#include "seaway/dynamics/control_system.h"
#include "seaway/error.h"
#include "seaway/forces/roll_damping.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/bem_cache.h"
#include "seaway/hydro/irf.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway/hydro/radiation_forces.h"

namespace seaway::build {

CaseMassDistribution caseMassDistribution(const Case& c, const geometry::Mesh& hull) {
  const LoadsSpec& spec = loadsSpec(c);
  if (!spec.enabled)
    throw InputError("the case has no `loads` section (stations and mass items)", c.path, 0,
                     "loads");
  const geometry::BoundingBox box = hull.bounds();
  const build::CaseMass ship = build::caseMass(c, hull);
  CaseMassDistribution out;
  out.shipMass = ship.mass;
  out.shipCog = ship.cog;
  out.length = box.extent().x();
  out.neutralAxis = spec.neutralAxis.value_or(0.5 * (box.min.z() + box.max.z()));
  hydro::Moments all;
  for (const MassItemSpec& m : spec.items) {
    geometry::MassItem item{m.name,  m.mass,      m.xAft, m.xFore, m.y, m.z.value_or(ship.cog.z()),
                            m.slope, m.rollRadius};
    all += hydro::massAft(item, std::numeric_limits<double>::infinity());
    out.items.push_back(item);
  }
  out.mass = all.total;
  if (!(std::abs(out.mass - ship.mass) <= 0.005 * ship.mass)) {
    std::ostringstream o;
    o << "the mass items weigh " << out.mass / 1000.0 << " t; the ship's mass is "
      << ship.mass / 1000.0 << " t (they must agree within 0.5 %)";
    throw InputError(o.str(), c.path, spec.itemsLine, "loads.mass_items");
  }
  out.cog = all.first / out.mass;
  if (!(std::abs(out.cog.x() - ship.cog.x()) <= 0.005 * out.length)) {
    std::ostringstream o;
    o << "the mass items' centre lies at x = " << out.cog.x()
      << " m; the ship's centre of gravity at " << ship.cog.x()
      << " m (they must agree within 0.5 % of the length)";
    throw InputError(o.str(), c.path, spec.itemsLine, "loads.mass_items");
  }
  // About the centre: J_o - m (|c|^2 I - c c^T).
  const Vec3& g = out.cog;
  out.inertia = all.inertia() - out.mass * (g.squaredNorm() * Mat3::Identity() - g * g.transpose());
  return out;
}

std::string stationColumns(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "load_%gm_", x);
  return buf;
}

Vec3 radiiOfGyration(const Mat3& inertiaCog, double mass) {
  Vec3 r = Vec3::Zero();
  if (mass > 0.0)
    for (int i = 0; i < 3; ++i)
      r[i] = std::sqrt(std::max(inertiaCog(i, i), 0.0) / mass);
  return r;
}

HullGirderLoads::HullGirderLoads(const Case& c, const BuiltModel& built)
    : m_f(Eigen::VectorXd::Zero(6)),
      m_zDot(Eigen::VectorXd::Zero(0)),
      m_empty(Eigen::VectorXd::Zero(0)),
      m_M(Eigen::MatrixXd::Zero(6, 6)) {
  const Model& m = *built.model;
  const LoadsSpec& spec = loadsSpec(c);
  const std::string key = "loads.time_series";
  const int line = spec.line;
  if (m.speed != 0.0)
    throw InputError(
        "the time-domain loads are for zero speed (the panel method's pressures are "
        "the zero-speed ones): set ship.speed to 0",
        c.path, line, key);
  const CaseMassDistribution dist = caseMassDistribution(c, m.hull);
  m_stations = spec.stations;
  m_g = m.g;
  const geometry::BoundingBox box = m.hull.bounds();
  const std::size_t nc = m_stations.size() + 1;
  for (std::size_t s = 0; s < nc; ++s) {
    const double x =
        s < m_stations.size() ? m_stations[s] : std::numeric_limits<double>::infinity();
    m_points.emplace_back(s < m_stations.size() ? x : box.max.x() + 0.01 * box.extent().norm(), 0.0,
                          dist.neutralAxis);
    hydro::Moments aft;
    for (const geometry::MassItem& item : dist.items)
      aft += hydro::massAft(item, x);
    m_massAft.push_back(aft);
  }
  // The ship's models: each must be one the loads place along the ship.
  bool pressure = false, radiation = false, scattering = false;
  for (const system::ModelSlot& slot : m.forces) {
    system::ForceModel* fm = slot.model.get();
    if (dynamic_cast<hydro::NonlinearPressureForce*>(fm)) {
      pressure = true;
    } else if (dynamic_cast<hydro::GravityForce*>(fm) || dynamic_cast<control::Sensor*>(fm) ||
               dynamic_cast<dynamics::ControlSystem*>(fm)) {
      // The weight comes from the mass distribution; sensors and control laws add no force.
    } else if (fm->loadPlacement() != system::LoadPlacement::kNone) {
      // Appendages and devices: their forces where they act (place()).
      m_placedModels.push_back(fm);
    } else if (dynamic_cast<hydro::RadiationMemoryForce*>(fm)) {
      radiation = true;
    } else if (dynamic_cast<hydro::LinearScatteringForce*>(fm)) {
      scattering = true;
    } else if (dynamic_cast<forces::RollDampingForce*>(fm)) {
      m_rollDamping = fm;
    } else if (dynamic_cast<hydro::LinearRestoringForce*>(fm) ||
               dynamic_cast<hydro::LinearFroudeKrylovForce*>(fm)) {
      throw InputError(
          "the time-domain loads take the pressure on the instantaneous hull: set "
          "hydrodynamics.level: body-nonlinear-fk",
          c.path, line, key);
    } else {
      throw InputError("the time-domain loads cannot place the forces of '" + fm->name() +
                           "' along the ship yet: leave it out of the case, or the loads",
                       c.path, line, key);
    }
  }
  std::vector<geometry::Mesh> slabs;
  try {
    slabs = geometry::slabsAlongX(m.hull, m_stations);
  } catch (const InputError& e) {
    throw InputError(e.detail(), c.path, line, "loads.stations");
  }
  if (pressure) {
    for (const geometry::Mesh& slab : slabs)
      m_slabs.push_back(std::make_unique<hydro::NonlinearPressureForce>(slab, m.rho, m.g));
    m_slabbedHull = geometry::joinSlabs(slabs);
  }
  // The part coefficients from the panel method solved again with its panel potentials.
  CaseBemProblem problem = caseBemProblem(c, built);
  const hydro::SectionCuts cuts(problem.wetted, problem.bodyAxes, problem.options.referencePoint,
                                m_stations, dist.neutralAxis);
  for (int k = 0; k < cuts.cuts(); ++k)
    m_areaFraction.push_back(cuts.areaFraction(k));
  if (radiation || scattering) {
    if (c.hydro.radiation.source != RadiationSource::kBem || !built.coefficients)
      throw InputError(
          "the time-domain loads need the panel method's pressures on the hull: "
          "hydrodynamics.radiation: bem",
          c.path, line, key);
    hydro::CachedParts cached;
    try {
      cached = hydro::cachedPartDatabases(problem.wetted, problem.omegas, problem.headings,
                                          problem.options, m_stations, dist.neutralAxis,
                                          problem.bodyAxes);
    } catch (const InputError& e) {
      throw InputError(std::string("panel method: ") + e.what(), c.path, 0,
                       "hydrodynamics.radiation");
    }
    const std::vector<hydro::CoefficientDatabase>& parts = cached.parts;
    m_partsFromCache = cached.fromCache;
    hydro::ImpulseResponseOptions io;
    io.duration = c.hydro.radiation.memory;
    const hydro::ImpulseResponse whole = hydro::impulseResponse(*built.coefficients, io);
    for (const hydro::CoefficientDatabase& part : parts)
      if (radiation)
        m_radiation.push_back(std::make_unique<hydro::RadiationMemoryForce>(
            hydro::impulseResponseOfPart(part, whole, io), c.simulation.dt, m.speed));
    if (scattering) {
      // The scattering slab by slab (the parts' differences), each interpolated about its
      // middle (hydro::ScatteringPiece), summed aft of each cut; the ship's own the sum of all
      // (addHullGirderLoads puts it in place of the ship's).
      std::vector<hydro::CoefficientDatabase> slabDb(parts.size());
      std::vector<hydro::ScatteringPiece> pieces;
      for (std::size_t k = 0; k < parts.size(); ++k) {
        hydro::CoefficientDatabase& d = slabDb[k];
        d.omegas = parts[k].omegas;
        d.headings = parts[k].headings;
        d.scattering = parts[k].scattering;
        if (k > 0)
          for (std::size_t i = 0; i < d.scattering.size(); ++i)
            for (std::size_t h = 0; h < d.scattering[i].size(); ++h)
              d.scattering[i][h] -= parts[k - 1].scattering[i][h];
        const double aft = k == 0 ? box.min.x() : m_stations[k - 1];
        const double fore = k < m_stations.size() ? m_stations[k] : box.max.x();
        pieces.push_back({&d, 0.5 * (aft + fore)});
        m_scattering.push_back(
            std::make_unique<hydro::LinearScatteringForce>(pieces, *m.waves, m.course));
      }
      m_shipScattering = std::make_unique<hydro::LinearScatteringForce>(pieces, *m.waves, m.course);
    }
  }
  m_slabForce.assign(slabs.size(), Vec6::Zero());
  m_stationLoads.assign(m_stations.size(), Vec6::Zero());
  if (spec.elastic.enabled) {
    m_elastic = std::make_unique<ModalResponse>(caseHullModes(c, built), m_stations);
    // The loads drive the modes at the recorded instants: ten of them per period at least.
    const double dt = c.simulation.dt;
    const double h = std::max(1.0, std::round(c.output.every / dt)) * dt;
    const double period = m_elastic->shortestPeriod();
    if (h > 0.1 * period) {
      std::ostringstream o;
      o << "the elastic modes take the loads at the recorded instants, ten per period of the "
           "highest mode at least (its period "
        << period << " s): set output.every to " << 0.1 * period
        << " s or less, or ask for fewer modes (loads.elastic.modes)";
      throw InputError(o.str(), c.path, spec.elastic.line, "output.every");
    }
  }
  const int n = m.dofCount();
  m_fAll = Eigen::VectorXd::Zero(n);
  m_MAll = Eigen::MatrixXd::Zero(n, n);
  int states = 0;
  for (const system::ModelSlot& slot : m.forces)
    states = std::max(states, slot.model->stateCount());
  m_zAll = Eigen::VectorXd::Zero(states);
}

void HullGirderLoads::beginInstant() const {
  m_placed.clear();
}

void HullGirderLoads::place(const system::ForceModel& model, const system::StageContext& ctx,
                            int deviceOffset,
                            Eigen::Ref<const Eigen::VectorXd> accelerations) const {
  if (std::find(m_placedModels.begin(), m_placedModels.end(), &model) == m_placedModels.end())
    return;
  if (model.loadPlacement() == system::LoadPlacement::kParts) {
    model.placedForces(ctx, m_placed);
    return;
  }
  // Its force on the hull: what it adds to the ship's rows less its mass rows times the
  // accelerations (a device's inertia on the hull).
  m_fAll.setZero();
  m_MAll.setZero();
  system::StageOutput out{m_fAll, m_MAll, m_zAll.head(model.stateCount()), 6 + deviceOffset};
  model.evaluate(ctx, out);
  const Vec6 force = m_fAll.head<6>() - m_MAll.topRows<6>() * accelerations;
  m_placed.push_back({model.loadStation(), force});
}

HullGirderLoads::~HullGirderLoads() = default;

std::unique_ptr<hydro::LinearScatteringForce> HullGirderLoads::takeShipScattering() {
  return std::move(m_shipScattering);
}

Vec6 HullGirderLoads::partForce(const system::ForceModel& model, system::ModelData* data,
                                const system::ShipKinematics& ship, const Vec6& nuDot) const {
  m_f.setZero();
  m_M.setZero();
  const system::StageContext ctx{ship, m_empty, m_empty, m_empty, data};
  system::StageOutput out{m_f, m_M, m_zDot, 0};
  model.evaluate(ctx, out);
  return m_f.head<6>() - m_M.topLeftCorner<6, 6>() * nuDot;
}

struct HullGirderLoads::RunState : system::ModelDataOf<RunState> {
  system::RunData radiation;  // per cut
  std::optional<ModalResponse::State> elastic;
  void save(std::vector<double>& out) const override;
  void load(system::RunStateReader& in) override;
};

std::unique_ptr<system::ModelData> HullGirderLoads::makeData() const {
  auto r = std::make_unique<RunState>();
  for (const auto& part : m_radiation)
    r->radiation.add(part->makeData());
  if (m_elastic)
    r->elastic = m_elastic->start();
  return r;
}

void HullGirderLoads::afterStep(const system::StageContext& ctx, double dt) const {
  RunState& run = ctx.dataAs<RunState>();
  for (std::size_t i = 0; i < m_radiation.size(); ++i) {
    const system::StageContext sub{ctx.ship, m_empty, m_empty, m_empty, run.radiation[i]};
    m_radiation[i]->afterStep(sub, dt);
  }
}

void HullGirderLoads::RunState::save(std::vector<double>& out) const {
  for (std::size_t i = 0; i < radiation.size(); ++i)
    radiation.save(i, out);
  if (elastic)
    elastic->save(out);
}

void HullGirderLoads::RunState::load(system::RunStateReader& in) {
  for (std::size_t i = 0; i < radiation.size(); ++i)
    radiation.load(i, in);
  if (elastic)
    elastic->load(in);
}

std::vector<std::string> HullGirderLoads::columns() const {
  static const char* kParts[6] = {"N_kN", "Qy_kN", "Qz_kN", "T_kNm", "My_kNm", "Mz_kNm"};
  std::vector<std::string> out;
  for (std::size_t s = 0; s <= m_stations.size(); ++s) {
    const std::string at = s < m_stations.size() ? stationColumns(m_stations[s]) : "load_bow_";
    for (const char* p : kParts)
      out.push_back(at + p);
  }
  if (m_elastic)
    for (const std::string& n : m_elastic->columns())
      out.push_back(n);
  return out;
}

void HullGirderLoads::loads(system::ModelData* data, const system::ShipKinematics& ship,
                            const Vec6& nuDot, std::vector<double>& values) const {
  RunState& run = *static_cast<RunState*>(data);
  const Vec3 v = ship.nu.head<3>(), w = ship.nu.tail<3>();
  const Vec3 vDot = nuDot.head<3>(), wDot = nuDot.tail<3>();
  const Vec3 gB = ship.R_EB.transpose() * Vec3(0.0, 0.0, -m_g);
  for (std::size_t k = 0; k < m_slabs.size(); ++k)
    m_slabForce[k] = partForce(*m_slabs[k], nullptr, ship, nuDot);
  const Vec6 roll = m_rollDamping ? partForce(*m_rollDamping, nullptr, ship, nuDot) : Vec6::Zero();
  const Vec3 a0 = vDot + w.cross(v);
  Vec6 pressureAft = Vec6::Zero();
  for (std::size_t c = 0; c < m_points.size(); ++c) {
    if (c < m_slabForce.size())
      pressureAft += m_slabForce[c];
    // External forces on the part aft of the cut, about the origin.
    Vec6 ext = pressureAft + m_areaFraction[c] * roll;
    for (const system::PlacedForce& p : m_placed)
      if (c + 1 == m_points.size() || p.x < m_stations[c])
        ext += p.force;
    if (c < m_radiation.size())
      ext += partForce(*m_radiation[c], run.radiation[c], ship, nuDot);
    if (c < m_scattering.size())
      ext += partForce(*m_scattering[c], nullptr, ship, nuDot);
    const hydro::Moments& ma = m_massAft[c];
    const Vec3& P = m_points[c];
    const Vec3 S1 = ma.first;
    const Mat3 J = ma.inertia();
    const Vec3 arm = S1 - ma.total * P;
    const Vec3 force = ext.head<3>() + ma.total * gB;
    const Vec3 momentP = ext.tail<3>() - P.cross(ext.head<3>()) + arm.cross(gB);
    const Vec3 turn = wDot.cross(S1) + w.cross(w.cross(S1));
    const Vec3 Q = ma.total * a0 + turn - force;
    const Vec3 M = arm.cross(a0) + J * wDot + w.cross(J * w) - P.cross(turn) - momentP;
    for (int i = 0; i < 3; ++i)
      values.push_back(Q[i] / 1e3);
    for (int i = 0; i < 3; ++i)
      values.push_back(M[i] / 1e3);
    if (c < m_stationLoads.size()) {
      m_stationLoads[c].head<3>() = Q;
      m_stationLoads[c].tail<3>() = M;
    }
  }
  if (m_elastic)
    m_elastic->advance(*run.elastic, ship.t, m_stationLoads, values);
}

void addHullGirderLoads(const Case& c, BuiltModel& built) {
  const LoadsSpec& spec = loadsSpec(c);
  if (!spec.enabled || !spec.timeSeries)
    return;
  auto loads = std::make_unique<HullGirderLoads>(c, built);
  const Model& m = *built.model;
  const CaseMassDistribution dist = caseMassDistribution(c, m.hull);
  const Vec3 r = radiiOfGyration(dist.inertia, dist.mass);
  const Vec3 s = radiiOfGyration(m.body.inertiaCog, m.body.mass);
  if ((r - s).cwiseAbs().maxCoeff() > 0.01 * std::max(s.maxCoeff(), 1e-9)) {
    std::ostringstream o;
    o << "the loads' mass items have radii of gyration (" << r.x() << ", " << r.y() << ", " << r.z()
      << ") m, the ship (" << s.x() << ", " << s.y() << ", " << s.z()
      << ") m: the loads do not close past the bow";
    built.warnings.push_back(o.str());
  }
  // The ship's scattering as the slabs' (each interpolated about its own middle): the parts
  // aft of the cuts then sum to it exactly.
  if (std::unique_ptr<hydro::LinearScatteringForce> sc = loads->takeShipScattering())
    for (system::ModelSlot& slot : built.model->forces)
      if (dynamic_cast<hydro::LinearScatteringForce*>(slot.model.get())) {
        slot.model = std::move(sc);
        break;
      }
  // The ship's pressure on the hull cut at the stations, the slabs' triangles joined: the
  // slabs' pressures then sum to the ship's exactly (the same surface, split as they are).
  if (!loads->slabbedHull().empty()) {
    for (system::ModelSlot& slot : built.model->forces)
      if (dynamic_cast<hydro::NonlinearPressureForce*>(slot.model.get()))
        slot.model =
            std::make_unique<hydro::NonlinearPressureForce>(loads->slabbedHull(), m.rho, m.g);
  }
  built.model->add(std::move(loads));
}

}  // namespace seaway::build
