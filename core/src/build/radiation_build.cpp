// Model-building step for frequency-dependent radiation (see model_sections.h).

#include <cmath>
#include <complex>
#include <sstream>

#include "model_sections.h"
#include "seaway/error.h"
#include "seaway/hydro/bem_cache.h"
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
    hydro::BemOptions o;
    o.rho = m.rho;
    o.g = m.g;
    o.referencePoint = ref;
    o.lid = rad.lid;
    // The case's water depth (waves.depth; infinite unless given).
    o.depth = c.waves.depth;
    std::vector<double> headings;
    const int nh = static_cast<int>(std::lround(2.0 * kPi / rad.headingStep));
    for (int j = 0; j < nh; ++j)
      headings.push_back(2.0 * kPi * j / nh);
    hydro::CachedCoefficients cc;
    try {
      cc = hydro::cachedBem(wetted, bemFrequencies(rad, wetted, m.g), headings, o);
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
    try {
      *db = hydro::readWamit(rad.wamitPrefix, m.rho, m.g, rad.wamitLength);
    } catch (const InputError& e) {
      throw InputError(e.what(), c.path, 0, "hydrodynamics.radiation.wamit");
    }
    if (db->omegas.size() < 3)
      throw InputError("the WAMIT files hold fewer than three frequencies", c.path, 0,
                       "hydrodynamics.radiation.wamit");
    if (db->scattering.empty() && !db->excitation.empty())
      db->scattering = [&] {
        auto fk = froudeKrylovTable(wetted, *db, ref, c.waves.depth);
        auto s = db->excitation;
        for (std::size_t i = 0; i < s.size(); ++i)
          for (std::size_t j = 0; j < s[i].size(); ++j)
            s[i][j] -= fk[i][j];
        return s;
      }();
    built.coefficientsSource = "WAMIT files " + rad.wamitPrefix;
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
