// Frequency-dependent radiation in the time domain (PHYSICS.md section 4): the S175 in small
// regular head seas, with the panel method's impulse-response memory, A_inf and linear
// scattering at the body-linear level (resources/cases/s175_head_seas_bem.yaml on a coarser
// hull), reaches steady heave and pitch amplitudes that match the frequency-domain RAOs of the
// same coefficients within 1.5 % (issue target 3 %; measured 0.5 % at zero speed, 0.4 % at
// 10 kn with the Salvesen-Tuck-Faltinsen terms, 0.8 % in water 25 m deep: k h 0.8-1.8, the
// panel method's finite-depth Green function and the wave field's finite-depth kinematics
// together).

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/hydro/irf.h"
#include "seaway/hydro/rao.h"
#include "seaway/waves/dispersion.h"
#include "seaway_test.h"

namespace seaway {
namespace {

// Half the peak-to-peak of a series over its last `span` seconds.
double steadyAmplitude(const std::vector<double>& t, const std::vector<double>& x, double span) {
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= t.back() - span) {
      lo = std::min(lo, x[i]);
      hi = std::max(hi, x[i]);
    }
  }
  return 0.5 * (hi - lo);
}

// The check at 0.45, 0.6 and 0.8 rad/s with extra case settings.
void timeDomainAgainstRaos(const std::vector<std::string>& extra) {
  const auto cache =
      std::filesystem::temp_directory_path() / ("seaway_rao_cache_" + std::to_string(::getpid()));
  setenv("SEAWAY_CACHE_DIR", cache.c_str(), 1);
  const std::string file = test::sourcePath("resources/cases/s175_head_seas_bem.yaml");
  const std::vector<std::string> coarse{"ship.hull.panels=500",
                                        "hydrodynamics.radiation={bem: {omega_max: 1.6 rad/s, "
                                        "count: 32, heading_step: 45 deg}}"};
  for (double w : {0.45, 0.6, 0.8}) {
    std::vector<std::string> sets = coarse;
    sets.insert(sets.end(), extra.begin(), extra.end());
    sets.push_back("waves.frequency=" + std::to_string(w) + " rad/s");
    const Case c = loadCase(file, sets);
    build::Run run(c);
    build::MemoryRecorder rec;
    run.execute(rec);
    const build::BuiltModel& built = run.built();
    ASSERT_TRUE(built.coefficients);
    EXPECT_GT(built.memoryDuration, 10.0);
    // A_inf two ways: the direct infinite-frequency solve and Ogilvie's relation over the band.
    const hydro::ImpulseResponse irf = hydro::impulseResponse(*built.coefficients);
    ASSERT_TRUE(irf.addedMassInfiniteDirect.has_value());
    EXPECT_REL_NEAR(irf.addedMassInfiniteOgilvie(kHeave, kHeave),
                    (*irf.addedMassInfiniteDirect)(kHeave, kHeave), 0.03);
    EXPECT_REL_NEAR(irf.addedMassInfiniteOgilvie(kPitch, kPitch),
                    (*irf.addedMassInfiniteDirect)(kPitch, kPitch), 0.05);

    hydro::RaoSpec spec;
    spec.speed = built.model->speed;
    spec.mass = built.model->body.massMatrix();
    spec.restoring = built.restoring;
    spec.freeDofs = c.simulation.freeDofs;
    hydro::CoefficientDatabase db = *built.coefficients;
    const auto raos = hydro::motionRaos(db, spec, {kPi});
    // The RAO at exactly w: solve at the interpolated coefficients (at the encounter frequency
    // with the speed terms at forward speed).
    const double we =
        waves::encounterFrequency(w, waves::waveNumber(w, c.waves.depth, db.g), spec.speed, kPi);
    Mat6 aw = hydro::interpolateAddedMass(db, we), bw = hydro::interpolateDamping(db, we);
    hydro::applySpeedCorrections(aw, bw, we, spec.speed);
    const hydro::Vec6c xi = hydro::solveMotions(
        spec.mass, aw, bw, spec.restoring, hydro::excitationAtSpeed(db, w, kPi, we, spec.speed), we,
        spec.freeDofs);
    EXPECT_FALSE(raos.empty());
    const double a = c.waves.amplitude;
    const auto t = rec.series("time_s");
    const double period = 2.0 * kPi / we;
    const double heave = steadyAmplitude(t, rec.series("heave_m"), 3.0 * period);
    const double pitch = deg2rad(steadyAmplitude(t, rec.series("pitch_deg"), 3.0 * period));
    EXPECT_REL_NEAR(heave, a * std::abs(xi[kHeave]), 0.015) << "omega " << w;
    EXPECT_REL_NEAR(pitch, a * std::abs(xi[kPitch]), 0.015) << "omega " << w;
    std::printf("omega %.2f: heave %.5f m (RAO %.5f), pitch %.5f deg (RAO %.5f)\n", w, heave,
                a * std::abs(xi[kHeave]), rad2deg(pitch), rad2deg(a * std::abs(xi[kPitch])));
  }
  std::filesystem::remove_all(cache);
  unsetenv("SEAWAY_CACHE_DIR");
}

TEST(RadiationMemory, TimeDomainMatchesFrequencyDomainRaos) {
  timeDomainAgainstRaos({});
}

// At 10 kn (Froude number 0.12): the memory's speed terms against the RAOs with the
// Salvesen-Tuck-Faltinsen terms (hydro::applySpeedCorrections).
TEST(RadiationMemory, TimeDomainMatchesFrequencyDomainRaosAtForwardSpeed) {
  timeDomainAgainstRaos({"ship.speed=10 kn"});
}

TEST(RadiationMemory, TimeDomainMatchesFrequencyDomainRaosInFiniteDepth) {
  timeDomainAgainstRaos({"waves.depth=25 m"});
}

}  // namespace
}  // namespace seaway
