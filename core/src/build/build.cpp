#include "seaway/build/build.h"
#include "seaway/build/section_builders.h"

#include "seaway/dynamics/control_system.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "model_sections.h"
#include "seaway/control/sensor.h"
#include "seaway/dynamics/control_system.h"
#include "seaway/error.h"
#include "seaway/geometry/hull_spec.h"
#include "seaway/geometry/hydrostatics.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway/hydro/rao.h"
#include "seaway/waves/dispersion.h"
#include "seaway/waves/wave_factory.h"

namespace seaway::build {
namespace {

// Loads the hull of a case in the body frame: a mesh file with its mapping, or a generator
// with the case's panel count.
geometry::Mesh loadCaseHull(const Case& c) {
  const HullSpec& h = c.ship.hull;
  // The hull's errors name the case file and its key, then what the reader said (a generator's
  // parameter, the mesh file and its line).
  const std::string key = h.file.empty() ? "ship.hull.generate" : "ship.hull.file";
  try {
    geometry::ImportOptions opt;
    opt.scale = h.scale;
    opt.axes = geometry::parseAxes(h.axes);
    opt.origin = h.origin;
    if (!h.file.empty()) {
      std::error_code ec;
      if (std::filesystem::is_directory(h.file, ec))
        throw InputError("is a folder, not a mesh file", h.file);
      return geometry::loadHull(h.file, opt);
    }
    std::string spec = h.generate;
    if (spec.find('@') == std::string::npos)
      spec += "@" + std::to_string(h.panels);
    return geometry::loadHull(spec, opt);
  } catch (const InputError& e) {
    const std::string where = e.file().empty() || e.file() == c.path ? "" : e.file() + ": ";
    const std::string inner = e.key().empty() ? "" : "'" + e.key() + "': ";
    throw InputError(where + inner + e.detail(), c.path, 0,
                     e.key() == "axes" ? "ship.hull.axes" : key);
  }
}

Vec6 poseOf(const Vec3& zPhiTheta, double course) {
  Vec6 p = Vec6::Zero();
  p[kHeave] = zPhiTheta[0];
  p[kRoll] = zPhiTheta[1];
  p[kPitch] = zPhiTheta[2];
  p[kYaw] = course;
  return p;
}

Vec3 heaveRollPitch(const Vec6& tau) {
  return {tau[kHeave], tau[kRoll], tau[kPitch]};
}

}  // namespace

geometry::Mesh caseHull(const Case& c) {
  return loadCaseHull(c);
}

CaseMass caseMass(const Case& c, const geometry::Mesh& hull) {
  const geometry::BoundingBox box = hull.bounds();
  const double zBase = box.min.z();
  const double designDraft = -zBase;
  CaseMass out;
  out.draft = c.ship.draft.value_or(designDraft);
  const double draft = out.draft;
  // Buoyancy at the given draft, upright: volume and centre of buoyancy.
  hydro::NonlinearPressureForce pressure(hull, c.hydro.rho, c.hydro.g);
  const Vec6 tau0 = pressure.force(0.0, Vec3(0, 0, designDraft - draft), Mat3::Identity(), nullptr);
  out.volume = tau0[kHeave] / (c.hydro.rho * c.hydro.g);
  if (!(out.volume > 0.0)) {
    throw InputError("the hull is not immersed at draft " + std::to_string(draft) + " m", c.path, 0,
                     "ship.draft");
  }
  out.centreOfBuoyancy = Vec3(-tau0[kPitch] / tau0[kHeave], tau0[kRoll] / tau0[kHeave], 0.0);
  // A draft at or above the hull's top puts it wholly under water: it floats nowhere.
  if (draft >= box.max.z() - zBase) {
    throw InputError("a draft of " + std::to_string(draft) + " m puts the whole hull (" +
                         std::to_string(box.max.z() - zBase) + " m deep) under water",
                     c.path, 0, "ship.draft");
  }
  out.mass = c.ship.mass.value_or(c.hydro.rho * out.volume);
  if (c.ship.cog)
    out.cog = *c.ship.cog;
  else
    out.cog = Vec3(c.ship.lcg.value_or(out.centreOfBuoyancy.x()), 0.0, zBase + *c.ship.kg);
  return out;
}

Vec6 calmWaterForce(const geometry::Mesh& hull, double rho, double g, double mass, const Vec3& cog,
                    const Vec6& pose) {
  hydro::NonlinearPressureForce pressure(hull, rho, g);
  const Mat3 R = rotationEB(pose[kRoll], pose[kPitch], pose[kYaw]);
  Vec6 tau = pressure.force(0.0, pose.head<3>(), R, nullptr);
  const Vec3 w = R.transpose() * Vec3(0.0, 0.0, -mass * g);
  tau.head<3>() += w;
  tau.tail<3>() += cog.cross(w);
  return tau;
}

namespace {

// The steps of buildModel, in their order. Each reads what the steps before it filled in.

// The model's settings from the case, the hull, and the rigid body: mass (the displacement by
// default), centre of gravity (the LCB and kg by default) and gyradii.
void startModel(const Case& c, BuiltModel& out) {
  out.model = std::make_unique<Model>();
  Model& m = *out.model;
  m.name = c.name;
  m.rho = c.hydro.rho;
  m.g = c.hydro.g;
  m.speed = c.ship.speed;
  m.course = c.ship.heading;
  m.freeDofs = c.simulation.freeDofs;
  m.divergenceAngle = c.simulation.divergenceAngle;
  m.waveRamp = c.simulation.waveRamp;
  m.hull = loadCaseHull(c);
  const CaseMass mass = caseMass(c, m.hull);
  out.centreOfBuoyancy = mass.centreOfBuoyancy;
  system::RigidBody& body = m.body;
  body.mass = mass.mass;
  body.cog = mass.cog;
  const Vec3 k = c.ship.gyradius;
  body.inertiaCog = body.mass * Vec3(k.x() * k.x(), k.y() * k.y(), k.z() * k.z()).asDiagonal();
}

// The finite-difference Jacobian of heave, roll and pitch of pressure plus gravity in calm
// water at (z, phi, theta).
Mat3 calmJacobian(const Model& m, const Vec3& x) {
  auto residual = [&](const Vec3& at) {
    return heaveRollPitch(
        calmWaterForce(m.hull, m.rho, m.g, m.body.mass, m.body.cog, poseOf(at, 0.0)));
  };
  const Vec3 steps(1e-3, 1e-4, 1e-4);
  Mat3 J;
  for (int j = 0; j < 3; ++j) {
    Vec3 a = x, b = x;
    a[j] += steps[j];
    b[j] -= steps[j];
    J.col(j) = (residual(a) - residual(b)) / (2.0 * steps[j]);
  }
  return J;
}

// The calm-water equilibrium of heave, roll and pitch, the keel's clearance of the sea bottom,
// and the linearised restoring there (C = -d(tau)/d(eta)) with the displaced volume and the
// metacentric heights. Returns (z, phi, theta). The equilibrium is the hull's free-floating one
// (geometry::equilibrium: Newton on the mesh's exact integrals of the pressure on its wetted
// faces, the force the run integrates, with its heel scan for a list or an angle of loll), so
// that the run starts at rest. A hull with no stable equilibrium is refused.
Vec3 findEquilibrium(const Case& c, BuiltModel& out) {
  const Model& m = *out.model;
  const double zBase = m.hull.bounds().min.z();
  geometry::FloatOptions floating;
  floating.rho = m.rho;
  floating.g = m.g;
  geometry::Equilibrium hydrostatic;
  try {
    hydrostatic = geometry::equilibrium(m.hull, m.body.mass, m.body.cog, floating);
  } catch (const InputError& e) {
    throw InputError(e.detail(), c.path, 0, "ship");
  }
  if (!hydrostatic.converged) {
    throw InputError(
        "no calm-water equilibrium found for this mass and centre of gravity "
        "(the hull sinks, or is unstable upright)",
        c.path, 0, "ship");
  }
  const geometry::FloatingPosition& p = hydrostatic.position;
  // The free surface through the body point (0, 0, zBase + T): the body origin at
  // z = -(zBase + T) cos(phi) cos(theta) (geometry/hydrostatics.h).
  const Vec3 x(-(zBase + p.draft) * std::cos(p.heel) * std::cos(p.trim), p.heel, p.trim);
  out.equilibrium = poseOf(x, m.course);
  // The keel above the sea bottom at equilibrium (finite depth).
  if (!waves::isDeepWater(c.waves.depth)) {
    double keel = 0.0;
    const Mat3 R = rotationEB(x[1], x[2], 0.0);
    for (const Vec3& v : m.hull.vertices())
      keel = std::min(keel, (R * v).z() + x[0]);
    if (-keel >= c.waves.depth) {
      throw InputError("the hull reaches " + std::to_string(-keel) +
                           " m below the surface, through the sea bottom at " +
                           std::to_string(c.waves.depth) + " m",
                       c.path, 0, "waves.depth");
    }
  }
  const Mat3 J = calmJacobian(m, x);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      out.restoring(2 + i, 2 + j) = -J(i, j);
  }
  const double rhoG = m.rho * m.g;
  hydro::NonlinearPressureForce pressure(m.hull, m.rho, m.g);
  const Vec6 eqForce = pressure.force(0.0, Vec3(0, 0, x[0]), rotationEB(x[1], x[2], 0.0), nullptr);
  out.displacedVolume = eqForce.head<3>().norm() / rhoG;  // the buoyancy, at any heel and trim
  out.gmt = out.restoring(kRoll, kRoll) / (rhoG * out.displacedVolume);
  out.gml = out.restoring(kPitch, kPitch) / (rhoG * out.displacedVolume);
  if (out.restoring(kRoll, kRoll) <= 0.0) {
    // The hull's solver found no stable heel either (else it would have returned it).
    throw InputError("the ship is unstable upright (GMt = " + std::to_string(out.gmt) +
                         " m) and has no stable heel (no angle of loll: `seaway hydrostatics "
                         "--gz` shows its GZ curve); lower the centre of gravity",
                     c.path, 0, "ship.kg");
  }
  if (!hydrostatic.stable) {
    throw InputError("the ship has no stable calm-water equilibrium (GMt = " +
                         std::to_string(out.gmt) + " m, GMl = " + std::to_string(out.gml) +
                         " m at its equilibrium); move the centre of gravity",
                     c.path, 0, "ship.kg");
  }
  return x;
}

// Natural periods from the generalized eigenproblem of (M_RB + A, C), heave-roll-pitch. With
// frequency-dependent coefficients, A_inf off the diagonal and A_ii at each mode's own
// natural frequency (fixed point of omega = sqrt(C_ii / (M_ii + A_ii(omega)))). Returns that
// mass matrix M_RB + A.
Mat6 findNaturalPeriods(const Case& c, BuiltModel& out) {
  Mat6 Mtot = out.model->body.massMatrix() + c.hydro.addedMass;
  if (out.coefficients) {
    const hydro::CoefficientDatabase& db = *out.coefficients;
    const Mat6 Mrb = Mtot;
    Mtot += db.addedMassInfinite.value_or(db.addedMass.back());
    for (int d = kHeave; d <= kPitch; ++d) {
      double a = Mtot(d, d) - Mrb(d, d);
      for (int it = 0; it < 30 && out.restoring(d, d) > 0.0; ++it) {
        const double w = std::sqrt(out.restoring(d, d) / (Mrb(d, d) + a));
        a = hydro::interpolateAddedMass(db, w)(d, d);
      }
      Mtot(d, d) = Mrb(d, d) + a;
    }
  }
  const Mat3 M3 = Mtot.block<3, 3>(2, 2);
  const Mat3 C3 = out.restoring.block<3, 3>(2, 2);
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat3> eig(0.5 * (C3 + C3.transpose()),
                                                     0.5 * (M3 + M3.transpose()));
  for (int mode = 0; mode < 3; ++mode) {
    int dof = 0;
    const Vec3 vec = eig.eigenvectors().col(mode);
    vec.cwiseAbs().cwiseProduct(M3.diagonal().cwiseSqrt()).maxCoeff(&dof);
    const double w2 = eig.eigenvalues()[mode];
    out.naturalPeriods[dof] = w2 > 0.0 ? 2.0 * kPi / std::sqrt(w2) : 0.0;
  }
  return Mtot;
}

// The time step against the fastest free mode: an explicit integrator diverges once omega dt
// passes its stability limit (classic RK4 near 2.8 for an undamped oscillator; the
// Adams-Bashforth-Moulton predictor-corrector far earlier), which a run would report as a
// capsize or as a heave of tens of metres. Refused beyond omega dt = 2 (RK4) or 0.5.
void checkTimeStep(const Case& c, const BuiltModel& out) {
  const double limit = c.simulation.integrator == IntegratorKind::kRk4 ? 2.0 : 0.5;
  const char* names[3] = {"heave", "roll", "pitch"};
  for (int d = 0; d < 3; ++d) {
    const double t = out.naturalPeriods[d];
    if (!(t > 0.0) || !c.simulation.freeDofs[static_cast<std::size_t>(kHeave + d)])
      continue;
    const double wdt = 2.0 * kPi / t * c.simulation.dt;
    if (wdt > limit) {
      std::ostringstream msg;
      msg << "the time step " << c.simulation.dt << " s is too long for the " << names[d]
          << " period of " << t << " s (omega dt = " << wdt << ", the integrator is stable to "
          << limit << "): use at most " << limit * t / (2.0 * kPi) << " s, better " << t / 20.0
          << " s";
      throw InputError(msg.str(), c.path, 0, "simulation.dt");
    }
  }
}

// The waves, the hydrostatic and Froude-Krylov forces at the case's level (on the
// instantaneous wetted hull, or linear about the equilibrium x), and the constant added mass
// and damping.
void addWaveAndPressureModels(const Case& c, BuiltModel& out, const Vec3& x) {
  Model& m = *out.model;
  if (c.waves.type != waves::WaveType::kCalm) {
    m.waves = waves::makeWaveField(c.waves);
  }
  if (c.hydro.level == HydroLevel::kBodyNonlinearFk) {
    m.add(std::make_unique<hydro::NonlinearPressureForce>(m.hull, m.rho, m.g));
    m.add(std::make_unique<hydro::GravityForce>(m.body.mass, m.body.cog, m.g));
  } else {
    m.add(std::make_unique<hydro::LinearRestoringForce>(out.restoring, out.equilibrium,
                                                        Vec6::Zero()));
    if (m.waves) {
      // The mean wetted surface, in B. With the panel method's coefficients its own panels (its
      // wetted surface at the equilibrium, brought back to B): the scattering added to this
      // Froude-Krylov force is the panel method's, and on its panels the two sum to its
      // excitation, which the frequency domain takes whole. On the hull split into triangles
      // instead the roll moment differs by a few per cent on a coarse hull (the pressure's
      // variation across a wide bottom panel sampled otherwise), and the time domain's roll in
      // beam seas came out about 5 % above the frequency domain's
      // (FroudeKrylov.ThePanelMethodsIsTheCentroidRuleOnItsPanels).
      const Mat3 R = rotationEB(x[1], x[2], 0.0);
      const Vec3 p0(0.0, 0.0, x[0]);
      geometry::Mesh wetted;
      if (c.hydro.radiation.source == RadiationSource::kBem && out.coefficients) {
        geometry::Mesh placed = m.hull;
        placed.transform(R, p0);
        wetted = hydro::wettedSurface(placed);
        wetted.transform(R.transpose(), -(R.transpose() * p0));
      } else {
        wetted = hydro::clipBelowWaterplane(m.hull, p0, R).triangulated();
      }
      m.add(std::make_unique<hydro::LinearFroudeKrylovForce>(wetted, out.equilibrium, *m.waves,
                                                             m.rho, m.g, m.speed, m.course));
    }
  }
  if (!c.hydro.addedMass.isZero() || !c.hydro.damping.isZero()) {
    m.add(std::make_unique<hydro::ConstantRadiationForce>(c.hydro.addedMass, c.hydro.damping));
  }
}

}  // namespace

BuiltModel buildModel(const Case& c) {
  BuiltModel out;
  startModel(c, out);
  const Vec3 x = findEquilibrium(c, out);
  // Frequency-dependent coefficients (panel method or WAMIT files) when asked for.
  loadRadiationCoefficients(c, out);
  out.massMatrix = findNaturalPeriods(c, out);
  checkTimeStep(c, out);
  addWaveAndPressureModels(c, out, x);
  // Radiation memory (impulse responses) and linear scattering.
  addRadiationModels(c, out);
  // Appendages and their controllers.
  addAppendageModels(c, out);
  // Internal devices: each entry builds its own models (case/components.h).
  for (const auto& device : c.devices.entries)
    device->build(c, *out.model);
  // The force-model sections (case/sections.h), each by its registered builder
  // (build/section_builders.h); the hull-girder loads last, after every model whose forces
  // they place.
  for (const auto& section : c.sections) {
    const SectionBuilder* builder = findSectionBuilder(section->key);
    if (!builder)
      throw std::logic_error("no builder for the case's section '" + section->key + "'");
    builder->build(*section, c, out);
  }
  // Sensors last: each reads a signal that a model built before it publishes.
  for (const SensorSpec& sensor : c.control.sensors)
    out.model->add(std::make_unique<control::Sensor>(sensor, c.simulation.dt, c.hydro.g, c.path));
  // The signal bus: sensors and commands declared by their models, then the control laws bound
  // to them (an unknown signal or command is an InputError naming the law's case entry).
  connectSignals(*out.model);
  return out;
}

}  // namespace seaway::build
