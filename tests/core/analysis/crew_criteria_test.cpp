// Crew criteria (crew_criteria.h) against sources outside their code:
// - ISO 2631-1's Wf, built here from the ISO 8041 filter parameters, against an independent
//   fit of the standard's weighting curve: the fifth-order rational function of the TU Delft
//   thesis at http://resolver.tudelft.nl/uuid:3cfc846a-8f7d-4479-a88e-4615422071b6
//   (Wm(s) = (0.1457 s^4 + 0.2331 s^3 + 13.75 s^2 + 1.705 s + 0.3596) / (s^5 + 7.757 s^4 +
//   19.06 s^3 + 28.37 s^2 + 18.52 s + 7.230), as a public ride-comfort script codes it);
// - the digital weighting filter against the analytic magnitude: the dose of a sinusoid is
//   |Wf(f)| A / sqrt 2 sqrt T, of a sum of random-phase sinusoids sqrt(sum (|Wf| a_i)^2 / 2 T);
// - two published motion sickness models against each other: O'Hanlon and McCauley's (as
//   Lloyd 1989 gives it) and ISO 2631-1 Annex D's MSDV / 3, fitted to the same laboratory
//   data, for two hours of sinusoidal vertical motion at 0.125-0.25 Hz and 1-2 m/s^2 RMS;
// - the tipping rate against Rice's formula by counting the tips in Gaussian records.

#include "seaway/analysis/crew_criteria.h"

#include <cmath>
#include <complex>
#include <random>

#include "seaway/analysis/operability.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

double thesisFit(double f) {
  const std::complex<double> s(0.0, 2.0 * kPi * f);
  const std::complex<double> num =
      0.1457 * std::pow(s, 4) + 0.2331 * std::pow(s, 3) + 13.75 * s * s + 1.705 * s + 0.3596;
  const std::complex<double> den = std::pow(s, 5) + 7.757 * std::pow(s, 4) +
                                   19.06 * std::pow(s, 3) + 28.37 * s * s + 18.52 * s + 7.230;
  return std::abs(num / den);
}

TEST(CrewCriteria, WfAgreesWithAnIndependentFitOfTheStandardsCurve) {
  // The one-third octave bands of ship motion (0.08-0.5 Hz) within 2.5 %, 0.05-0.63 Hz within
  // 5 % (the fit's own error grows outside).
  for (const double f : {0.08, 0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5})
    EXPECT_REL_NEAR(motionSicknessWeighting(f), thesisFit(f), 0.025) << f << " Hz";
  for (const double f : {0.05, 0.063, 0.63})
    EXPECT_REL_NEAR(motionSicknessWeighting(f), thesisFit(f), 0.05) << f << " Hz";
  // The weighting peaks near 0.16 Hz at about 1.
  EXPECT_NEAR(motionSicknessWeighting(0.16), 1.0, 0.01);
  EXPECT_LT(motionSicknessWeighting(2.0), 0.01);
  EXPECT_LT(motionSicknessWeighting(0.01), 0.01);
}

// The weighted RMS of a sinusoid, by the digital filter, after its transient.
double filteredRms(double f, double dt) {
  MotionSicknessFilter wf(dt);
  const double period = 1.0 / f;
  const long settle = static_cast<long>(std::ceil(400.0 / dt));
  const long n = static_cast<long>(std::llround(40.0 * period / dt));  // whole periods
  double sum = 0.0;
  for (long i = 0; i < settle + n; ++i) {
    const double y = wf.step(std::sin(2.0 * kPi * f * static_cast<double>(i) * dt));
    if (i >= settle)
      sum += y * y;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

TEST(MotionSicknessDose, OfASinusoidIsItsWeightedAmplitude) {
  for (const double dt : {0.05, 0.1}) {
    for (const double f : {0.05, 0.1, 0.16, 0.25, 0.4}) {
      EXPECT_REL_NEAR(filteredRms(f, dt), motionSicknessWeighting(f) / std::sqrt(2.0), 0.005)
          << f << " Hz, dt " << dt;
    }
    EXPECT_REL_NEAR(filteredRms(0.63, dt), motionSicknessWeighting(0.63) / std::sqrt(2.0),
                    dt < 0.07 ? 0.007 : 0.025);
  }
  // Two hours of 1 m/s^2 RMS at 0.2 Hz: MSDV = |Wf| sqrt(7200) from the start (the filter's
  // start is a few seconds of 7200).
  Record r;
  r.dt = 0.1;
  for (int i = 0; i < 72000; ++i)
    r.values.push_back(std::sqrt(2.0) * std::sin(2.0 * kPi * 0.2 * i * r.dt));
  EXPECT_REL_NEAR(motionSicknessDoseValue({r}), motionSicknessWeighting(0.2) * std::sqrt(7200.0),
                  0.005);
  // Two records of one hour each give the dose of the two hours.
  Record half = r;
  half.values.resize(36000);
  EXPECT_REL_NEAR(motionSicknessDoseValue({half, half}), motionSicknessDoseValue({r}), 0.005);
  EXPECT_THROW(MotionSicknessFilter(0.0), InputError);
  EXPECT_THROW(MotionSicknessFilter(0.6), InputError);
  Record bad = half;
  bad.values[10] = std::nan("");
  EXPECT_THROW(motionSicknessDoseValue({bad}), InputError);
}

// A Gaussian record: 300 random-phase sinusoids over 0.04-0.6 Hz with amplitudes of a
// spectrum peaked at 0.15 Hz.
struct Synthetic {
  std::vector<double> freq, amp, phase;
  double m0 = 0.0, m2 = 0.0, weighted = 0.0;
};
Synthetic synthetic(unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 2.0 * kPi);
  Synthetic s;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    const double f = 0.04 + (0.6 - 0.04) * (i + std::uniform_real_distribution<double>()(rng)) / n;
    const double shape = std::exp(-std::pow((f - 0.15) / 0.06, 2));
    s.freq.push_back(f);
    s.amp.push_back(scale * std::sqrt(shape));
    s.phase.push_back(u(rng));
  }
  for (int i = 0; i < n; ++i) {
    const double v = 0.5 * s.amp[i] * s.amp[i];
    const double w = 2.0 * kPi * s.freq[i];
    s.m0 += v;
    s.m2 += v * w * w;
    s.weighted += v * std::pow(motionSicknessWeighting(s.freq[i]), 2);
  }
  return s;
}
Record sample(const Synthetic& s, double duration, double dt) {
  Record r;
  r.dt = dt;
  const long n = static_cast<long>(duration / dt);
  r.values.assign(static_cast<std::size_t>(n), 0.0);
  for (std::size_t k = 0; k < s.freq.size(); ++k) {
    // cos by rotation (a recurrence), renormalised: 300 components x n samples.
    const std::complex<double> step = std::polar(1.0, 2.0 * kPi * s.freq[k] * dt);
    std::complex<double> z = std::polar(s.amp[k], s.phase[k]);
    for (long i = 0; i < n; ++i) {
      r.values[static_cast<std::size_t>(i)] += z.real();
      z *= step;
      if ((i & 1023) == 0)
        z *= s.amp[k] / std::abs(z);
    }
  }
  return r;
}

TEST(MotionSicknessDose, OfABroadbandRecordIsItsWeightedVariance) {
  const Synthetic s = synthetic(7, 0.1);
  const double duration = 20000.0;
  const Record r = sample(s, duration, 0.1);
  EXPECT_REL_NEAR(motionSicknessDoseValue({r}), std::sqrt(s.weighted * duration), 0.01);
}

TEST(MotionSicknessIncidence, OHanlonMcCauleyAndIsoAnnexDAgreeForTwoHoursOfSinusoidalMotion) {
  for (const double f : {0.125, 1.0 / 6.0, 0.2, 0.25}) {
    for (const double rms : {1.0, 1.5, 2.0}) {
      // A sinusoid's mean absolute value is 2 sqrt 2 / pi of its RMS.
      const double om = motionSicknessIncidence(rms * 2.0 * std::sqrt(2.0) / kPi, 2.0 * kPi * f);
      const double iso = motionSicknessWeighting(f) * rms * std::sqrt(7200.0) / 3.0;
      EXPECT_NEAR(om, iso, 6.0) << f << " Hz, " << rms << " m/s^2";
      EXPECT_GT(om, 15.0);
      EXPECT_LT(om, 75.0);
    }
  }
  // The inverse gives back its incidence; more acceleration, more sickness.
  for (const double pct : {5.0, 20.0, 60.0}) {
    const double a = accelerationForIncidence(pct, 1.2);
    EXPECT_NEAR(motionSicknessIncidence(a, 1.2), pct, 1e-9);
    EXPECT_GT(motionSicknessIncidence(1.1 * a, 1.2), pct);
  }
  EXPECT_EQ(motionSicknessIncidence(0.0, 1.0), 0.0);
  EXPECT_THROW(accelerationForIncidence(100.0, 1.0), InputError);
  EXPECT_THROW(motionSicknessIncidence(1.0, 0.0), InputError);
}

TEST(TippingRate, IsRicesFormulaForTheTipsCountedInGaussianRecords) {
  // Lateral force of 1 m/s^2 RMS: tips at 1.5, 2 and 2.5 sigma. 8 records of 20,000 s.
  const Synthetic shape = synthetic(11, 1.0);
  const double scale = 1.0 / std::sqrt(shape.m0);
  const Synthetic one = synthetic(11, scale);
  std::vector<Record> records;
  std::mt19937 rng(5);
  for (int k = 0; k < 8; ++k) {
    Synthetic s = one;  // the same spectrum, other phases
    for (double& p : s.phase)
      p = std::uniform_real_distribution<double>(0.0, 2.0 * kPi)(rng);
    records.push_back(sample(s, 20000.0, 0.1));
  }
  const double duration = 8 * 20000.0;
  for (const double sigmas : {1.5, 2.0, 2.5}) {
    const double kappa = sigmas / kStandardGravity;
    const double rate = tippingRate(one.m0, one.m2, kappa);
    const long tips = countTips(records, kappa);
    const double expected = rate * duration;
    // Poisson scatter (the tips of a narrow-band record cluster a little: 4 sigma of it).
    EXPECT_NEAR(static_cast<double>(tips), expected, 4.0 * std::sqrt(expected) + 0.02 * expected)
        << sigmas << " sigma: " << tips << " tips, Rice " << expected;
    EXPECT_GT(tips, 100);
  }
  EXPECT_EQ(tippingRate(0.0, 1.0, 0.25), 0.0);
  EXPECT_THROW(tippingRate(1.0, 1.0, 0.0), InputError);
  EXPECT_THROW(countTips(records, -1.0), InputError);
}

TEST(CrewCriteria, AnAssessmentsCriteriaHoldAtTheirLimitingHeight) {
  SpectralChannel acc;
  acc.m0 = 0.04;
  acc.m2 = 0.04 * 0.8 * 0.8;
  acc.m0Wf = 0.03;
  acc.rms = 0.2;
  const Criterion rms = makeCriterion("bridge_vertical_acceleration_m_s2", 0.5);
  EXPECT_EQ(rms.kind, CriterionKind::kRms);
  const Criterion msi = makeCriterion("bridge_msi_pct", 10.0);
  EXPECT_EQ(msi.kind, CriterionKind::kMsi);
  EXPECT_EQ(msi.channel, "bridge_vertical_acceleration_m_s2");
  const Criterion msdv = makeCriterion("msdv", 30.0, 4.0);
  EXPECT_EQ(msdv.kind, CriterionKind::kMsdv);
  EXPECT_EQ(msdv.channel, "vertical_acceleration_m_s2");
  const Criterion mii = makeCriterion("deck_mii_per_min", 1.0, 2.0, 0.25);
  EXPECT_EQ(mii.kind, CriterionKind::kMii);
  EXPECT_EQ(mii.channel, "deck_lateral_acceleration_m_s2");
  for (const Criterion& c : {rms, msi, msdv, mii}) {
    const double hs = limitingHs(c, acc);
    ASSERT_TRUE(std::isfinite(hs)) << c.name;
    EXPECT_REL_NEAR(criterionValue(c, acc, hs), c.limit, 1e-9) << c.name;
    EXPECT_GT(criterionValue(c, acc, 1.01 * hs), c.limit) << c.name;
  }
  // MII: a limit above the up-crossing rate (every cycle a tip both ways) never limits.
  const Criterion many = makeCriterion("deck_mii_per_min", 20.0, 2.0, 0.25);
  EXPECT_TRUE(std::isinf(limitingHs(many, acc)));
  // Bad limits.
  EXPECT_THROW(makeCriterion("bridge_msi_pct", 100.0), InputError);
  EXPECT_THROW(makeCriterion("bridge_mii_per_min", 1.0), InputError);      // no tipping coefficient
  EXPECT_THROW(makeCriterion("mii_per_min", 1.0, 2.0, 0.25), InputError);  // no point
  EXPECT_THROW(makeCriterion("bridge_msdv", 30.0, 0.0), InputError);
  EXPECT_THROW(makeCriterion("roll_deg", -1.0), InputError);
  // A name that only looks like one stays an RMS limit on that (missing) channel.
  EXPECT_EQ(makeCriterion("xmsi_pct", 10.0).kind, CriterionKind::kRms);
}

// The time domain's criterion values over records: a sinusoid's RMS, its dose scaled to the
// criterion's hours, O'Hanlon-McCauley from its mean absolute value and frequency, the tips of
// a sinusoid crossing the level twice a period counted per minute.
TEST(CrewCriteria, ValuesOfRecords) {
  Record r;
  r.dt = 0.1;
  const double f = 0.2, amplitude = 1.5;
  for (int i = 0; i < 36000; ++i)
    r.values.push_back(amplitude * std::sin(2.0 * kPi * f * i * r.dt));
  const double duration = 36000 * r.dt;
  EXPECT_REL_NEAR(criterionValueOfRecords(makeCriterion("roll_deg", 1.0), {r}),
                  amplitude / std::sqrt(2.0), 1e-3);
  EXPECT_REL_NEAR(criterionValueOfRecords(makeCriterion("bridge_msdv", 30.0, 4.0), {r}),
                  motionSicknessDoseValue({r}) * std::sqrt(4.0 * 3600.0 / duration), 1e-9);
  EXPECT_REL_NEAR(criterionValueOfRecords(makeCriterion("bridge_msi_pct", 10.0), {r}),
                  motionSicknessIncidence(2.0 / kPi * amplitude, 2.0 * kPi * f), 0.01);
  // Level 1.0 below the amplitude: a tip each way each period, 2 f a second.
  const Criterion tips = makeCriterion("deck_mii_per_min", 1.0, 2.0, 1.0 / kStandardGravity);
  EXPECT_NEAR(criterionValueOfRecords(tips, {r}), 60.0 * 2.0 * f, 0.05);
}

}  // namespace
}  // namespace seaway::analysis
