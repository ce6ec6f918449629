// Model-building step for frequency-dependent radiation (see model_sections.h).

#include <cmath>
#include <complex>
#include <sstream>

#include "model_sections.h"
#include "seaway/error.h"
#include "seaway/hydro/bem_cache.h"
#include "seaway/hydro/interchange.h"
#include "seaway/hydro/irf.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway/hydro/radiation_forces.h"
#include "seaway/waves/dispersion.h"

namespace seaway::build {
namespace {

// The hull at its equilibrium heave, roll and pitch, in axes with z = 0 the mean free surface
// and the body origin at (0, 0, heave): the frame of the panel method.
geometry::Mesh hullAtEquilibrium(const Model& m, const Vec6& eq) {
  geometry::Mesh hull = m.hull;
  hull.transform(rotationEB(eq[kRoll], eq[kPitch], 0.0), Vec3(0.0, 0.0, eq[kHeave]));
  return hull;
}

// Froude-Krylov excitation per unit amplitude on a wetted mesh (centroid rule), about ref,
// for every frequency and heading of a database (e^{+i omega t}), in water of the given depth.
std::vector<std::vector<hydro::Vec6c>> froudeKrylovTable(const geometry::Mesh& wetted,
                                                         const hydro::CoefficientDatabase& db,
                                                         const Vec3& ref, double depth) {
  const geometry::Mesh tri = wetted.triangulated();
  std::vector<std::vector<hydro::Vec6c>> out(db.omegas.size(),
                                             std::vector<hydro::Vec6c>(db.headings.size()));
  for (std::size_t i = 0; i < db.omegas.size(); ++i) {
    const double k = waves::waveNumber(db.omegas[i], depth, db.g);
    for (std::size_t j = 0; j < db.headings.size(); ++j)
      out[i][j] = hydro::froudeKrylovUnit(tri, Mat3::Identity(), Vec3::Zero(), k, depth,
                                          db.headings[j], db.rho, db.g, ref);
  }
  return out;
}

std::vector<double> bemFrequencies(const RadiationSpec& rad, const geometry::Mesh& wetted,
                                   double g) {
  if (!rad.omegas.empty())
    return rad.omegas;
  double wMax = rad.omegaMax;
  if (wMax <= 0.0) {
    // Shortest wave six mean panel sizes long.
    const double h =
        std::sqrt(wetted.totalArea() / double(std::max<std::size_t>(wetted.faceCount(), 1)));
    wMax = std::sqrt(2.0 * kPi * g / (6.0 * h));
  }
  std::vector<double> w(static_cast<std::size_t>(rad.count));
  for (int i = 0; i < rad.count; ++i) {
    w[static_cast<std::size_t>(i)] =
        rad.omegaMin > 0.0 ? rad.omegaMin + (wMax - rad.omegaMin) * double(i) / (rad.count - 1)
                           : wMax * double(i + 1) / rad.count;
  }
  return w;
}

}  // namespace

CaseBemProblem caseBemProblem(const Case& c, const BuiltModel& built) {
  const RadiationSpec& rad = c.hydro.radiation;
  const Model& m = *built.model;
  CaseBemProblem p;
  p.bodyAxes = rotationEB(built.equilibrium[kRoll], built.equilibrium[kPitch], 0.0);
  p.wetted = hydro::wettedSurface(hullAtEquilibrium(m, built.equilibrium));
  p.options.rho = m.rho;
  p.options.g = m.g;
  p.options.referencePoint = Vec3(0.0, 0.0, built.equilibrium[kHeave]);
  p.options.lid = rad.lid;
  // The case's water depth (waves.depth; infinite unless given).
  p.options.depth = c.waves.depth;
  const int nh = static_cast<int>(std::lround(2.0 * kPi / rad.headingStep));
  for (int j = 0; j < nh; ++j)
    p.headings.push_back(2.0 * kPi * j / nh);
  p.omegas = bemFrequencies(rad, p.wetted, m.g);
  return p;
}

void loadRadiationCoefficients(const Case& c, BuiltModel& built) {
  const RadiationSpec& rad = c.hydro.radiation;
  if (rad.source == RadiationSource::kNone)
    return;
  const Model& m = *built.model;
  const geometry::Mesh hull = hullAtEquilibrium(m, built.equilibrium);
  const geometry::Mesh wetted = hydro::wettedSurface(hull);
  const Vec3 ref(0.0, 0.0, built.equilibrium[kHeave]);
  auto db = std::make_shared<hydro::CoefficientDatabase>();
  if (rad.source == RadiationSource::kBem) {
    const CaseBemProblem problem = caseBemProblem(c, built);
    const std::vector<double>& headings = problem.headings;
    hydro::CachedCoefficients cc;
    try {
      cc = hydro::cachedBem(problem.wetted, problem.omegas, headings, problem.options);
    } catch (const InputError& e) {
      throw InputError(std::string("panel method: ") + e.what(), c.path, 0,
                       "hydrodynamics.radiation");
    }
    *db = std::move(cc.database);
    built.bemSeconds = cc.solveSeconds;
    std::ostringstream s;
    s << "panel method, " << wetted.faceCount() << " wetted panels, " << db->omegas.size()
      << " frequencies " << db->omegas.front() << "-" << db->omegas.back() << " rad/s, "
      << headings.size() << " headings"
      << (cc.fromCache           ? ", from the cache " + cc.cacheFile
          : cc.cacheFile.empty() ? std::string(", not cached")
                                 : ", cached in " + cc.cacheFile);
    built.coefficientsSource = s.str();
  } else {
    // Coefficient files: WAMIT's (nondimensional, dimensionalised with the case's rho and g),
    // or a Capytaine or BEMIO database (dimensional, with its own rho, g and depth).
    const bool wamit = rad.source == RadiationSource::kWamit;
    const std::string key = wamit ? "hydrodynamics.radiation.wamit"
                            : rad.source == RadiationSource::kCapytaine
                                ? "hydrodynamics.radiation.capytaine"
                                : "hydrodynamics.radiation.bemio";
    const std::string file = wamit ? rad.wamitPrefix : rad.coefficientFile;
    try {
      if (wamit)
        *db = hydro::readWamit(rad.wamitPrefix, m.rho, m.g, rad.wamitLength);
      else if (rad.source == RadiationSource::kCapytaine)
        *db = hydro::readCapytaineNetcdf(rad.coefficientFile);
      else
        *db = hydro::readBemioHdf5(rad.coefficientFile);
    } catch (const InputError& e) {
      throw InputError(e.what(), c.path, 0, key);
    }
    const std::string kind = wamit                                       ? "WAMIT files"
                             : rad.source == RadiationSource::kCapytaine ? "Capytaine dataset"
                                                                         : "BEMIO file";
    if (db->omegas.size() < 3)
      throw InputError(wamit ? std::string("the WAMIT files hold fewer than three frequencies")
                             : "the " + kind + " " + file + " holds fewer than three frequencies",
                       c.path, 0, key);
    std::ostringstream note;
    if (!wamit) {
      // The wave numbers of the file's solution depend on g and the depth: they must be the
      // case's. The coefficients are linear in rho: they are scaled to the case's.
      if (std::abs(db->g - m.g) > 1e-6 * m.g) {
        std::ostringstream s;
        s << file << " was computed with g = " << db->g << " m/s2, the case has hydrodynamics.g "
          << m.g << " m/s2";
        throw InputError(s.str(), c.path, 0, key);
      }
      const double depth = c.waves.depth;
      if (db->depth && !(std::isinf(*db->depth) && std::isinf(depth)) &&
          !(std::abs(*db->depth - depth) <= 1e-6 * std::abs(depth))) {
        std::ostringstream s;
        s << file << " was computed for the water depth " << *db->depth
          << " m, the case's waves.depth is " << depth << " m";
        throw InputError(s.str(), c.path, 0, key);
      }
      if (db->rho != m.rho) {
        const double f = m.rho / db->rho;
        note << ", scaled from rho " << db->rho << " to " << m.rho << " kg/m3";
        for (Mat6& a : db->addedMass)
          a *= f;
        for (Mat6& b : db->damping)
          b *= f;
        for (auto* table : {&db->excitation, &db->scattering})
          for (auto& row : *table)
            for (hydro::Vec6c& x : row)
              x *= f;
        if (db->addedMassZero)
          *db->addedMassZero *= f;
        if (db->addedMassInfinite)
          *db->addedMassInfinite *= f;
        db->restoring *= f;
        db->rho = m.rho;
      }
    }
    // The time domain's linear excitation is the Froude-Krylov force on the case's own wetted
    // hull plus the scattering: taken as the file's excitation less that force, the sum is the
    // file's excitation (the frequency domain's) exactly. A file's own diffraction part pairs
    // with the Froude-Krylov force on its own mesh; with the case's it does not sum to the
    // excitation (the two discretisations differ by a few per cent, and in beam seas the roll
    // moment is the small difference of two large parts: a Capytaine dataset's diffraction
    // part with the case's Froude-Krylov force gave a box's roll 28 % below its RAO).
    if (!db->excitation.empty()) {
      const auto fk = froudeKrylovTable(wetted, *db, ref, c.waves.depth);
      auto derived = db->excitation;
      Vec6 largest = Vec6::Zero(), apart = Vec6::Zero();  // per degree of freedom
      for (std::size_t i = 0; i < derived.size(); ++i)
        for (std::size_t j = 0; j < derived[i].size(); ++j) {
          derived[i][j] -= fk[i][j];
          largest = largest.cwiseMax(db->excitation[i][j].cwiseAbs());
          if (!db->scattering.empty())
            apart = apart.cwiseMax((db->scattering[i][j] - derived[i][j]).cwiseAbs());
        }
      if (!wamit) {
        note << ", the scattering as its excitation less the hull's Froude-Krylov force";
        if (!db->scattering.empty()) {
          double worst = 0.0;
          for (int d = 0; d < 6; ++d)
            if (largest(d) > 0.0)
              worst = std::max(worst, apart(d) / largest(d));
          note << " (its own diffraction part differs from that by up to " << 100.0 * worst
               << " % of the largest excitation of a degree of freedom: the meshes' "
                  "Froude-Krylov forces)";
        }
      }
      db->scattering = std::move(derived);
    }
    built.coefficientsSource = kind + " " + file + note.str();
  }
  built.coefficients = db;
}

void addRadiationModels(const Case& c, BuiltModel& built) {
  if (!built.coefficients)
    return;
  Model& m = *built.model;
  hydro::ImpulseResponseOptions io;
  io.duration = c.hydro.radiation.memory;
  const hydro::ImpulseResponse irf = hydro::impulseResponse(*built.coefficients, io);
  built.memoryDuration = irf.duration();
  m.add(std::make_unique<hydro::RadiationMemoryForce>(irf, c.simulation.dt, m.speed));
  if (m.waves && c.hydro.radiation.diffraction && !built.coefficients->scattering.empty()) {
    m.add(std::make_unique<hydro::LinearScatteringForce>(*built.coefficients, *m.waves, m.speed,
                                                         m.course));
  }
}

}  // namespace seaway::build
