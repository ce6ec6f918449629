#include "seaway/forces/lifting_surface_system.h"

#include <algorithm>
#include <cmath>

#include "seaway/error.h"
#include "seaway/system/model.h"
#include "seaway/waves/wave_field.h"

namespace seaway::forces {

AppendageSystem::AppendageSystem(const AppendagesSpec& spec, double rho)
    : m_spec(spec), m_rho(rho) {
  for (const LiftingSurfaceSpec& s : spec.surfaces) {
    if (!(s.span > 0.0) || !(s.rootChord > 0.0) || !(s.tipChord >= 0.0))
      throw InputError("appendage '" + s.name + "' needs a positive span and chords");
    const int sides = s.mirrored ? 2 : 1;
    // Force-specified fins: no lift model, only the roll lever arm of each fin.
    if (s.model == LiftModelKind::kIdealForce) {
      for (int side = 0; side < sides; ++side) {
        const SurfaceGeometry g = surfaceGeometry(s, side == 0 ? 1 : -1);
        const Vec3 normal = g.span.cross(g.chord);
        const std::string suffix = sides == 2 ? (side == 0 ? "_a" : "_b") : "";
        m_idealFins.push_back(
            {s.name + suffix, s.name, std::abs(g.centre.cross(normal).x()), -1, g.centre.x()});
      }
      continue;
    }
    Entry e;
    e.name = s.name;
    e.role = s.role;
    e.fixedAngle = s.fixedAngle;
    if (s.role != SurfaceRole::kKeel) {
      e.servo.emplace(s.servo);
      e.state = m_stateCount++;
      if (std::abs(s.fixedAngle) > s.servo.maxAngle)
        throw InputError("appendage '" + s.name + "': fixed angle beyond the servo limit");
    }
    m_entries.push_back(e);
    for (int side = 0; side < sides; ++side) {
      Surface surf;
      surf.name = s.name + (sides == 2 ? (side == 0 ? "_a" : "_b") : "");
      surf.entry = static_cast<int>(m_entries.size()) - 1;
      surf.geometry = surfaceGeometry(s, side == 0 ? 1 : -1);
      if (s.model == LiftModelKind::kVortexLattice) {
        LatticeSurface lat;
        lat.planform = finPlanform(s);
        lat.options.spanwise = s.latticeSpanwise;
        lat.options.chordwise = s.latticeChordwise;
        lat.options.maxWakeRows = s.latticeWakeRows;
        lat.options.density = rho;
        latticeGeometry(lat.planform, lat.options);  // checks the planform and the panels now
        lat.mount = finMount(surf.geometry, s.rootChord);
        lat.referenceSpeed = s.latticeReferenceSpeed.value_or(0.0);
        lat.zeroLiftDrag = s.zeroLiftDrag;
        lat.rootWall = s.latticeRootWall;
        surf.lattice = std::move(lat);
      }
      if (s.model == LiftModelKind::kTable) {
        surf.curve = LiftCurve::fromTable(s.table);
      } else {
        surf.curve =
            LiftCurve::lowAspectRatio(surf.geometry.aspectRatio, s.sweep, s.stallAngle,
                                      s.crossFlowDrag, s.zeroLiftDrag, s.sectionEfficiency);
      }
      m_surfaces.push_back(surf);
    }
  }
}

void AppendageSystem::declareSignals(system::SignalBus& bus) {
  for (Entry& e : m_entries) {
    if (!e.servo)
      continue;
    e.channel = bus.declare(e.name + ".angle", "rad", system::ChannelKind::kCommand,
                            e.servo->spec().maxAngle);
  }
  for (IdealFin& f : m_idealFins)
    f.channel = bus.declare(f.entry + ".force", "N", system::ChannelKind::kCommand);
}

double AppendageSystem::idealForce(const IdealFin& f, const system::StageContext& ctx) const {
  return ctx.ship.bus ? ctx.ship.bus->value(f.channel) : 0.0;
}

void AppendageSystem::initialState(Eigen::Ref<Eigen::VectorXd> xi,
                                   Eigen::Ref<Eigen::VectorXd> xiDot,
                                   Eigen::Ref<Eigen::VectorXd> z) const {
  xi.setZero();
  xiDot.setZero();
  z.setZero();
  for (const Entry& e : m_entries) {
    if (e.state >= 0)
      z[e.state] = e.fixedAngle;
  }
}

double AppendageSystem::command(const Entry& e, const system::StageContext& ctx) const {
  // The fixed setting plus what the control laws command (the sum of every law on it).
  const double c = ctx.ship.bus ? ctx.ship.bus->value(e.channel) : 0.0;
  return e.fixedAngle + c;
}

double AppendageSystem::deflection(const Entry& e, const system::StageContext& ctx) const {
  return e.servo ? e.servo->angle(ctx.z[e.state]) : e.fixedAngle;
}

void AppendageSystem::inflow(const Surface& s, const system::StageContext& ctx, Vec3& vSurface,
                             Vec3& vWater) const {
  const system::ShipKinematics& k = ctx.ship;
  const Vec3 r = s.geometry.centre;
  vSurface = k.nu.head<3>() + k.nu.tail<3>().cross(r);
  vWater = Vec3::Zero();
  if (k.waves) {
    const Vec3 p_E = k.eta.head<3>() + k.R_EB * r;
    const double ramp = k.model ? k.model->rampFactor(k.t) : 1.0;
    vWater = ramp * (k.R_EB.transpose() * k.waves->velocity(k.t, p_E));
  }
}

std::unique_ptr<system::ModelData> AppendageSystem::makeData() const {
  if (!drawsRunState())
    return nullptr;
  auto w = std::make_unique<Wakes>();
  w->surfaces.resize(m_surfaces.size());
  for (std::size_t i = 0; i < m_surfaces.size(); ++i)
    if (m_surfaces[i].lattice)
      w->surfaces[i].surface = &*m_surfaces[i].lattice;
  return w;
}

SurfaceLoad AppendageSystem::load(std::size_t i, const system::StageContext& ctx) const {
  const Surface& s = m_surfaces[i];
  // Vortex-lattice surfaces: the load of the last accepted step (a one-step lag).
  if (s.lattice)
    return ctx.dataAs<Wakes>().surfaces[i].load;
  const Entry& e = m_entries[static_cast<std::size_t>(s.entry)];
  Vec3 vSurface, vWater;
  inflow(s, ctx, vSurface, vWater);
  return surfaceLoad(s.geometry, s.curve, deflection(e, ctx), vSurface, vWater, m_rho);
}

// Advances a vortex-lattice surface to the state at the end of an accepted step: the same
// inflow as the quasi-steady model (ship velocity with rotation at the centre, wave orbital
// velocity there, uniform over the fin), the hull's rotation rate, and the servo's deflection
// and rate. The first step (or a change of step) builds the lattice and starts it from the
// steady solution, so a run does not begin with an impulsive start.
void AppendageSystem::advanceLattice(const Surface& s, Lattice& run,
                                     const system::StageContext& ctx, double dt) const {
  const LatticeSurface& lat = *s.lattice;
  const Entry& e = m_entries[static_cast<std::size_t>(s.entry)];
  const system::ShipKinematics& k = ctx.ship;
  Vec3 vSurface, vWater;
  inflow(s, ctx, vSurface, vWater);
  const Mat3& rBF = lat.mount.rotation;
  FinKinematics kin;
  kin.inflow = rBF.transpose() * (vWater - vSurface);
  kin.reference = rBF.transpose() * (s.geometry.centre - lat.mount.origin);
  kin.angularVelocity = rBF.transpose() * k.nu.tail<3>();
  kin.deflection = deflection(e, ctx);
  kin.deflectionRate = e.servo ? e.servo->rate(command(e, ctx), ctx.z[e.state]) : 0.0;
  if (!run.fin || std::abs(run.fin->dt() - dt) > 1e-9 * dt) {
    // U_ref: the given speed, else the steady frame's speed at the surface (the case speed),
    // else the inflow now; at least 0.1 m/s.
    double uRef = lat.referenceSpeed;
    if (!(uRef > 0.0)) {
      Vec3 v = k.nuSteady.head<3>() + k.nuSteady.tail<3>().cross(s.geometry.centre);
      v -= v.dot(s.geometry.span) * s.geometry.span;
      uRef = v.norm();
      if (uRef < 0.1) {
        Vec3 w = kin.inflow;
        w.y() = 0.0;
        uRef = w.norm();
      }
      uRef = std::max(uRef, 0.1);
    }
    run.fin.emplace(lat.planform, lat.options, uRef, dt, lat.zeroLiftDrag, lat.rootWall);
    run.fin->solveSteady(kin);
  } else {
    run.fin->step(kin);
  }
  const FinLoads& l = run.fin->loads();
  SurfaceLoad& out = run.load;
  const Vec3 f = rBF * l.force;
  out.tau.head<3>() = f;
  out.tau.tail<3>() = rBF * l.moment + lat.mount.origin.cross(f);
  out.lift = l.lift;
  out.drag = l.drag;
  out.speed = l.speed;
  // The effective angle as the quasi-steady model defines it (for the output column).
  out.alpha = surfaceLoad(s.geometry, s.curve, kin.deflection, vSurface, vWater, m_rho).alpha;
}

void AppendageSystem::evaluate(const system::StageContext& ctx, system::StageOutput& out) const {
  // Servo rates toward the commands (own states).
  for (const Entry& e : m_entries) {
    if (e.servo)
      out.zDot[e.state] = e.servo->rate(command(e, ctx), ctx.z[e.state]);
  }
  // Quasi-steady lift and drag of every surface, about the body origin.
  for (std::size_t i = 0; i < m_surfaces.size(); ++i)
    out.f.head<6>() += load(i, ctx).tau;
  // Force-specified fins (the paper's section 3.3): the commanded force, no lag, no drag.
  for (const IdealFin& f : m_idealFins)
    out.f[kRoll] += idealForce(f, ctx) * f.lever;
}

void AppendageSystem::placedForces(const system::StageContext& ctx,
                                   std::vector<system::PlacedForce>& out) const {
  for (std::size_t i = 0; i < m_surfaces.size(); ++i)
    out.push_back({m_surfaces[i].geometry.centre.x(), load(i, ctx).tau});
  for (const IdealFin& f : m_idealFins) {
    system::PlacedForce p{f.x, Vec6::Zero()};
    p.force[kRoll] = idealForce(f, ctx) * f.lever;
    out.push_back(p);
  }
}

void AppendageSystem::afterStep(const system::StageContext& ctx, double dt) const {
  // Vortex-lattice surfaces advance with the accepted step.
  for (std::size_t i = 0; i < m_surfaces.size(); ++i) {
    if (m_surfaces[i].lattice)
      advanceLattice(m_surfaces[i], ctx.dataAs<Wakes>().surfaces[i], ctx, dt);
  }
}

void AppendageSystem::Wakes::save(std::vector<double>& out) const {
  for (const Lattice& lat : surfaces) {
    if (!lat.surface)
      continue;
    out.push_back(lat.fin ? 1.0 : 0.0);
    if (lat.fin) {
      // Built at the first step: its reference speed and step, then its state.
      out.push_back(lat.fin->referenceSpeed());
      out.push_back(lat.fin->dt());
      lat.fin->saveState(out);
    }
    out.insert(out.end(), lat.load.tau.data(), lat.load.tau.data() + 6);
    out.insert(out.end(), {lat.load.alpha, lat.load.lift, lat.load.drag, lat.load.speed});
  }
}

void AppendageSystem::Wakes::load(system::RunStateReader& in) {
  for (Lattice& lat : surfaces) {
    if (!lat.surface)
      continue;
    const LatticeSurface& s = *lat.surface;
    if (in.next() != 0.0) {
      const double uRef = in.next();
      const double dt = in.next();
      lat.fin.emplace(s.planform, s.options, uRef, dt, s.zeroLiftDrag, s.rootWall);
      lat.fin->loadState(in);
    } else {
      lat.fin.reset();
    }
    in.next(lat.load.tau.data(), 6);
    lat.load.alpha = in.next();
    lat.load.lift = in.next();
    lat.load.drag = in.next();
    lat.load.speed = in.next();
  }
}

bool AppendageSystem::drawsRunState() const {
  for (const Surface& s : m_surfaces)
    if (s.lattice)
      return true;
  return false;
}

scene::Colour appendageColour(SurfaceRole role) {
  switch (role) {
    case SurfaceRole::kRudder:
      return {0.78, 0.12, 0.12};
    case SurfaceRole::kFin:
      return {0.92, 0.45, 0.05};
    case SurfaceRole::kKeel:
    default:
      return {0.85, 0.75, 0.15};
  }
}

void AppendageSystem::draw(const system::DrawContext& ctx, scene::Scene& scene) const {
  if (!ctx.appendages)
    return;
  // The surfaces as planform quads at their deflection in the frame shown (the recorded
  // <name>_deg column), one mesh per role, each in its own colour; then the wakes.
  scene::SceneMesh parts[3];
  const char* names[3] = {"rudders", "fins", "keels"};
  const SurfaceRole roles[3] = {SurfaceRole::kRudder, SurfaceRole::kFin, SurfaceRole::kKeel};
  for (int k = 0; k < 3; ++k) {
    parts[k].name = names[k];
    parts[k].role = scene::MeshRole::kAppendage;
    parts[k].colour = appendageColour(roles[k]);
  }
  for (const LiftingSurfaceSpec& spec : m_spec.surfaces) {
    scene::SceneMesh& mesh = parts[spec.role == SurfaceRole::kRudder ? 0
                                   : spec.role == SurfaceRole::kFin  ? 1
                                                                     : 2];
    const double delta = deg2rad(ctx.value(spec.name + "_deg").value_or(0.0));
    for (int side : {1, -1}) {
      if (side < 0 && !spec.mirrored)
        continue;
      const SurfaceGeometry g = surfaceGeometry(spec, side);
      // The chord turned about -span by the deflection (as the lift model does).
      const Vec3 chord = Eigen::AngleAxisd(-delta, g.span) * g.chord;
      const Vec3 tip = g.root + spec.span * g.span;
      const Vec3 corners[4] = {
          g.root - 0.25 * spec.rootChord * chord, g.root + 0.75 * spec.rootChord * chord,
          tip + 0.75 * spec.tipChord * chord, tip - 0.25 * spec.tipChord * chord};
      const int base = static_cast<int>(mesh.vertices.size());
      for (const Vec3& c : corners)
        mesh.vertices.push_back(ctx.R_EB * c + ctx.p_EB);
      mesh.faces.push_back(geometry::Face{{base, base + 1, base + 2, base + 3}});
    }
  }
  for (scene::SceneMesh& part : parts) {
    if (!part.faces.empty())
      scene.meshes.push_back(std::move(part));
  }
  for (scene::SceneMesh& w : wakeMeshes(ctx.data, ctx.p_EB, ctx.R_EB))
    scene.meshes.push_back(std::move(w));
}

std::vector<scene::SceneMesh> AppendageSystem::wakeMeshes(const system::ModelData* data,
                                                          const Vec3& p_EB,
                                                          const Mat3& R_EB) const {
  std::vector<scene::SceneMesh> out;
  const auto* wakes = static_cast<const Wakes*>(data);
  if (!wakes)
    return out;
  for (std::size_t i = 0; i < m_surfaces.size(); ++i) {
    const Surface& s = m_surfaces[i];
    const Lattice& run = wakes->surfaces[i];
    if (!s.lattice || !run.fin)
      continue;
    const FinMount& mount = s.lattice->mount;
    out.push_back(wakeSceneMesh(*run.fin, p_EB + R_EB * mount.origin, R_EB * mount.rotation,
                                s.name + "_wake"));
  }
  return out;
}

std::vector<std::string> AppendageSystem::outputNames() const {
  std::vector<std::string> names;
  for (const Entry& e : m_entries) {
    names.push_back(e.name + "_deg");
    if (e.servo)
      names.push_back(e.name + "_command_deg");
  }
  for (const Surface& s : m_surfaces) {
    names.push_back(s.name + "_alpha_deg");
    names.push_back(s.name + "_lift_kN");
    names.push_back(s.name + "_drag_kN");
  }
  for (const IdealFin& f : m_idealFins)
    names.push_back(f.name + "_force_kN");
  return names;
}

void AppendageSystem::outputs(const system::StageContext& ctx, std::vector<double>& values) const {
  for (const Entry& e : m_entries) {
    values.push_back(rad2deg(deflection(e, ctx)));
    if (e.servo) {
      const double c = command(e, ctx);
      values.push_back(rad2deg(std::clamp(c, -e.servo->spec().maxAngle, e.servo->spec().maxAngle)));
    }
  }
  for (std::size_t i = 0; i < m_surfaces.size(); ++i) {
    const SurfaceLoad l = load(i, ctx);
    values.push_back(rad2deg(l.alpha));
    values.push_back(l.lift / 1e3);
    values.push_back(l.drag / 1e3);
  }
  for (const IdealFin& f : m_idealFins)
    values.push_back(idealForce(f, ctx) / 1e3);
}

}  // namespace seaway::forces
