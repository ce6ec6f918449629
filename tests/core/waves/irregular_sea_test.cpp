#include "seaway/waves/irregular_sea.h"

#include <algorithm>
#include <cmath>

#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway::waves {
namespace {

const JonswapSpectrum kSea(11.49, 2.0 * kPi / 14.0, 3.3);

TEST(IrregularSea, SameSeedSameSeaDifferentSeedDifferentSea) {
  IrregularSeaParams p;
  p.spreading = Spreading(SpreadingType::kCos2s, 2.0);
  p.seed = 42;
  const WaveField a = makeIrregularSea(kSea, p);
  const WaveField b = makeIrregularSea(kSea, p);
  p.seed = 43;
  const WaveField c = makeIrregularSea(kSea, p);
  ASSERT_EQ(a.componentCount(), b.componentCount());
  double maxDiff = 0.0;
  for (double t = 0.0; t < 600.0; t += 7.0) {
    EXPECT_EQ(a.elevation(t, 10.0, -3.0), b.elevation(t, 10.0, -3.0));
    maxDiff = std::max(maxDiff, std::abs(a.elevation(t, 10.0, -3.0) - c.elevation(t, 10.0, -3.0)));
  }
  EXPECT_GT(maxDiff, 1.0);
  for (std::size_t j = 0; j < a.componentCount(); ++j) {
    EXPECT_EQ(a.components()[j].phase, b.components()[j].phase);
    EXPECT_EQ(a.components()[j].omega, b.components()[j].omega);
    EXPECT_EQ(a.components()[j].direction, b.components()[j].direction);
  }
}

TEST(IrregularSea, VarianceIsTheSpectrumEnergyBetweenTheCutOffs) {
  for (FrequencyDiscretisation d :
       {FrequencyDiscretisation::kEqualWidthRandom, FrequencyDiscretisation::kEqualEnergyRandom,
        FrequencyDiscretisation::kEqualWidthCentred}) {
    IrregularSeaParams p;
    p.discretisation = d;
    p.componentCount = 150;
    const std::vector<WaveComponent> c = discretiseSpectrum(kSea, p);
    ASSERT_EQ(c.size(), 150U);
    double v = 0.0;
    for (const auto& x : c) {
      v += 0.5 * x.amplitude * x.amplitude;
    }
    EXPECT_REL_NEAR(v, (1.0 - 2.0 * p.tailFraction) * spectralMoment(kSea, 0), 1e-8);
    // Frequencies increase through the bands and stay inside the cut-offs.
    const auto [lo, hi] = spectrumRange(kSea, p.tailFraction);
    for (std::size_t j = 0; j < c.size(); ++j) {
      EXPECT_GE(c[j].omega, lo);
      EXPECT_LE(c[j].omega, hi);
      if (j > 0) {
        EXPECT_GT(c[j].omega, c[j - 1].omega);
      }
      EXPECT_EQ(c[j].direction, kPi);
    }
  }
}

TEST(IrregularSea, EqualEnergyBandsGiveEqualAmplitudes) {
  IrregularSeaParams p;
  p.discretisation = FrequencyDiscretisation::kEqualEnergyRandom;
  p.componentCount = 64;
  const std::vector<WaveComponent> c = discretiseSpectrum(kSea, p);
  for (const auto& x : c) {
    EXPECT_REL_NEAR(x.amplitude, c.front().amplitude, 1e-8);
  }
}

TEST(IrregularSea, RandomFrequenciesDoNotRepeatWithinTheRun) {
  IrregularSeaParams p;
  p.componentCount = 100;
  const double run = 3.0 * 3600.0;
  // Band centres on a grid of spacing d omega repeat after 2 pi / d omega.
  p.discretisation = FrequencyDiscretisation::kEqualWidthCentred;
  const std::vector<WaveComponent> grid = discretiseSpectrum(kSea, p);
  const double dOmega = grid[1].omega - grid[0].omega;
  // The envelope regains 0.9 slightly before the exact return.
  EXPECT_REL_NEAR(repetitionTime(grid, run), 2.0 * kPi / dOmega, 0.05);
  EXPECT_LE(repetitionTime(grid, run), 2.0 * kPi / dOmega);
  EXPECT_TRUE(repeatsWithin(grid, run));
  // Random frequencies inside the bands: no repetition within 3 hours.
  for (FrequencyDiscretisation d :
       {FrequencyDiscretisation::kEqualWidthRandom, FrequencyDiscretisation::kEqualEnergyRandom}) {
    p.discretisation = d;
    const std::vector<WaveComponent> random = discretiseSpectrum(kSea, p);
    EXPECT_TRUE(std::isinf(repetitionTime(random, run)));
    EXPECT_FALSE(repeatsWithin(random, run));
  }
  // A single frequency never decorrelates: it repeats every period.
  EXPECT_EQ(repetitionTime({grid[10]}, run), 0.0);
  // A run shorter than the correlation time does not see a repetition (the envelope has not
  // even fallen yet).
  EXPECT_TRUE(std::isinf(repetitionTime(grid, 0.5)));
  EXPECT_FALSE(repeatsWithin(grid, 0.5));
}

TEST(IrregularSea, SingleSummationDirectionsFollowTheSpreading) {
  // Stratified draws: the mean of cos(mu - mu0) is s / (s + 1) for cos-2s.
  IrregularSeaParams p;
  p.componentCount = 400;
  p.meanDirection = 0.5;
  const double s = 2.0;
  p.spreading = Spreading(SpreadingType::kCos2s, s);
  const std::vector<WaveComponent> c = discretiseSpectrum(kSea, p);
  ASSERT_EQ(c.size(), 400U);
  double meanCos = 0.0;
  double meanSin = 0.0;
  for (const auto& x : c) {
    meanCos += std::cos(x.direction - p.meanDirection) / 400.0;
    meanSin += std::sin(x.direction - p.meanDirection) / 400.0;
  }
  EXPECT_NEAR(meanCos, s / (s + 1.0), 0.005);
  EXPECT_NEAR(meanSin, 0.0, 0.01);
}

TEST(IrregularSea, DoubleSummationSpansFrequenciesAndDirections) {
  IrregularSeaParams p;
  p.componentCount = 30;
  p.directionCount = 12;
  p.directionalMethod = DirectionalMethod::kDoubleSummation;
  p.spreading = Spreading(SpreadingType::kCosN, 2.0);
  p.meanDirection = 0.0;
  const std::vector<WaveComponent> c = discretiseSpectrum(kSea, p);
  EXPECT_EQ(c.size(), 30U * 12U);
  double v = 0.0;
  for (const auto& x : c) {
    v += 0.5 * x.amplitude * x.amplitude;
    EXPECT_LE(std::abs(x.direction), 0.5 * kPi);
  }
  EXPECT_REL_NEAR(v, (1.0 - 2.0 * p.tailFraction) * spectralMoment(kSea, 0), 1e-8);
  // Twelve components share each frequency; their directions differ.
  EXPECT_EQ(c[0].omega, c[11].omega);
  EXPECT_NE(c[0].direction, c[11].direction);
}

TEST(IrregularSea, RejectsBadParameters) {
  IrregularSeaParams p;
  p.componentCount = 0;
  EXPECT_THROW(discretiseSpectrum(kSea, p), InputError);
  p.componentCount = 10;
  p.tailFraction = 0.7;
  EXPECT_THROW(discretiseSpectrum(kSea, p), InputError);
  p.tailFraction = 1e-4;
  p.directionCount = 0;
  EXPECT_THROW(discretiseSpectrum(kSea, p), InputError);
}

}  // namespace
}  // namespace seaway::waves
