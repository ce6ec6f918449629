#include "case_waves.h"

#include <cmath>

#include "case_sections.h"
#include "seaway/waves/dispersion.h"

namespace seaway::casefile {

using waves::WaveSpec;
using waves::WaveType;

namespace {

// depth: a length, or "infinite" / "deep".
double parseDepth(const YamlReader& r) {
  const std::string t = r.text();
  if (t == "infinite" || t == "deep" || t == "inf")
    return waves::kInfiniteDepth;
  return r.positive(Quantity::kLength);
}

void parseRegular(const YamlReader& r, WaveSpec& w) {
  if (r.has("height") == r.has("amplitude"))
    throw r.error("give one of 'height' or 'amplitude'");
  w.amplitude = r.has("height") ? 0.5 * r["height"].nonNegative(Quantity::kLength)
                                : r["amplitude"].nonNegative(Quantity::kLength);
  const int given = int(r.has("period")) + int(r.has("frequency")) + int(r.has("length"));
  if (given != 1)
    throw r.error("give one of 'period', 'frequency' or 'length'");
  if (r.has("period")) {
    w.period = r["period"].positive(Quantity::kTime);
  } else if (r.has("frequency")) {
    w.period = 2.0 * kPi / r["frequency"].positive(Quantity::kAngularRate);
  } else {
    const double lambda = r["length"].positive(Quantity::kLength);
    w.period = 2.0 * kPi / waves::waveFrequency(2.0 * kPi / lambda, w.depth, w.gravity);
  }
  w.phase = r.quantityOr("phase", Quantity::kAngle, 0.0);
}

void parseSpreading(const YamlReader& r, WaveSpec& w) {
  if (r.isScalar()) {
    if (r.text() != "none")
      throw r.error("expected 'none' or {type: cos2s, s: 2}");
    w.spreading = waves::SpreadingType::kNone;
    return;
  }
  r.allowKeys(caseMapKeyNames("waves.spreading"));
  const int type = r["type"].choice({"none", "cos2s", "cosn"});
  w.spreading = type == 0
                    ? waves::SpreadingType::kNone
                    : (type == 1 ? waves::SpreadingType::kCos2s : waves::SpreadingType::kCosN);
  if (type == 1 && r.has("s"))
    w.spreadingExponent = r["s"].positive(Quantity::kDimensionless);
  if (type == 2 && r.has("n"))
    w.spreadingExponent = r["n"].positive(Quantity::kDimensionless);
  if (r.has("method")) {
    w.directionalMethod = r["method"].choice({"single", "double"}) == 0
                              ? waves::DirectionalMethod::kSingleSummation
                              : waves::DirectionalMethod::kDoubleSummation;
  }
  if (r.has("directions"))
    w.directionCount = r["directions"].integer(1, 1000);
}

void parseIrregular(const YamlReader& r, WaveSpec& w) {
  const int s = r["spectrum"].choice({"jonswap", "bretschneider", "ittc", "pierson-moskowitz"});
  w.spectrum = s == 0   ? waves::SpectrumType::kJonswap
               : s == 3 ? waves::SpectrumType::kPiersonMoskowitz
                        : waves::SpectrumType::kBretschneider;
  w.hs = r["hs"].positive(Quantity::kLength);
  if (r.has("tp") == r.has("t0"))
    throw r.error("give one of 'tp' (peak) or 't0' (modal) period");
  w.tp = r.has("tp") ? r["tp"].positive(Quantity::kTime) : r["t0"].positive(Quantity::kTime);
  if (r.has("gamma")) {
    w.gamma = r["gamma"].positive(Quantity::kDimensionless);
    if (w.spectrum != waves::SpectrumType::kJonswap)
      throw r["gamma"].error("only for jonswap");
  }
  if (r.has("components"))
    w.componentCount = r["components"].integer(1, 100000);
  if (r.has("seed"))
    w.seed = static_cast<std::uint64_t>(r["seed"].integer(0, 2147483647));
  if (r.has("spreading"))
    parseSpreading(r["spreading"], w);
  if (r.has("discretisation")) {
    const int d = r["discretisation"].choice(
        {"equal-width-random", "equal-energy-random", "equal-width-centred"});
    w.discretisation = d == 0   ? waves::FrequencyDiscretisation::kEqualWidthRandom
                       : d == 1 ? waves::FrequencyDiscretisation::kEqualEnergyRandom
                                : waves::FrequencyDiscretisation::kEqualWidthCentred;
  }
  if (r.has("tail"))
    w.tailFraction = r["tail"].positive(Quantity::kDimensionless);
}

void parseMeasured(const YamlReader& r, WaveSpec& w, const Case& c) {
  w.file = resolvePath(c.folder, r["file"].text());
  if (r.has("reference")) {
    const auto ref = r["reference"].quantities(Quantity::kLength, 2);
    w.referenceX = ref[0];
    w.referenceY = ref[1];
  }
  if (r.has("detrend")) {
    const int d = r["detrend"].choice({"none", "mean", "linear"});
    w.detrend =
        d == 0 ? waves::Detrend::kNone : (d == 1 ? waves::Detrend::kMean : waves::Detrend::kLinear);
  }
  if (r.has("taper"))
    w.taperFraction = r["taper"].nonNegative(Quantity::kDimensionless);
  if (r.has("omega_max"))
    w.omegaMax = r["omega_max"].positive(Quantity::kAngularRate);
  if (r.has("min_relative_amplitude")) {
    w.minRelativeAmplitude = r["min_relative_amplitude"].nonNegative(Quantity::kDimensionless);
  }
}

}  // namespace

const std::vector<CaseMap>& waveCaseMaps() {
  const std::optional<Quantity> none;
  static const std::vector<CaseMap> maps = {
      {"waves",
       {{"type", none, "calm, regular, irregular or measured", "required"},
        {"heading", Quantity::kAngle, "wave direction from the ship's initial course (180 head)",
         "180 deg"},
        {"depth", Quantity::kLength, "water depth, or infinite", "infinite"},
        {"stretching", none, "wheeler or none", "wheeler"},
        {"height", Quantity::kLength, "regular: crest to trough", "height or amplitude"},
        {"amplitude", Quantity::kLength, "regular: half the height", "height or amplitude"},
        {"period", Quantity::kTime, "regular", "one of period, frequency, length"},
        {"frequency", Quantity::kAngularRate, "regular", "one of period, frequency, length"},
        {"length", Quantity::kLength, "regular: the wave length",
         "one of period, frequency, length"},
        {"phase", Quantity::kAngle, "regular", "0"},
        {"spectrum", none, "irregular: jonswap, bretschneider, ittc or pierson-moskowitz",
         "required"},
        {"hs", Quantity::kLength, "irregular: significant wave height", "required"},
        {"tp", Quantity::kTime, "irregular: peak period", "tp or t0"},
        {"t0", Quantity::kTime, "irregular: modal period", "tp or t0"},
        {"gamma", Quantity::kDimensionless, "irregular: JONSWAP peak enhancement", "3.3"},
        {"components", none, "irregular: number of components (1-100000)", "100"},
        {"seed", none, "irregular: of the random phases", "1"},
        {"spreading", none, "irregular: none or a map {type, s | n, method, directions}", "none"},
        {"discretisation", none,
         "irregular: equal-width-random, equal-energy-random or equal-width-centred",
         "equal-width-random"},
        {"tail", Quantity::kDimensionless, "irregular: energy cut from each tail", "1e-4"},
        {"file", none, "measured: CSV of time_s, elevation_m", "required"},
        {"reference", Quantity::kLength, "measured: [x, y] where it was measured", "0, 0"},
        {"detrend", none, "measured: none, mean or linear", "none"},
        {"taper", Quantity::kDimensionless, "measured: fraction tapered at each end", "0"},
        {"omega_max", Quantity::kAngularRate, "measured: highest frequency kept", "all"},
        {"min_relative_amplitude", Quantity::kDimensionless,
         "measured: components below this part of the largest dropped", "0"}}},
      {"waves.spreading",
       {{"type", none, "none, cos2s or cosn", "required"},
        {"s", Quantity::kDimensionless, "the cos2s exponent", "2"},
        {"n", Quantity::kDimensionless, "the cosn exponent", "2"},
        {"method", none, "single or double summation", "single"},
        {"directions", none, "directions of double summation (1-1000)", "1"}}},
  };
  return maps;
}

WaveSpec parseWaves(const YamlReader& r, const Case& c) {
  WaveSpec w;
  w.gravity = c.hydro.g;
  w.density = c.hydro.rho;
  w.duration = c.simulation.duration;
  if (r.isScalar()) {
    if (r.text() != "calm")
      throw r.error("expected 'calm' or a mapping with a 'type'");
    return w;
  }
  r.allowKeys(caseMapKeyNames("waves"));
  const int type = r["type"].choice({"calm", "regular", "irregular", "measured"});
  w.type = type == 0   ? WaveType::kCalm
           : type == 1 ? WaveType::kRegular
           : type == 2 ? WaveType::kIrregular
                       : WaveType::kMeasured;
  // The case gives the wave direction relative to the ship's initial course (180 deg = head
  // seas); the wave field wants it from the earth x axis.
  if (r.has("heading"))
    w.heading = r["heading"].quantity(Quantity::kAngle);
  w.heading += c.ship.heading;
  if (r.has("depth"))
    w.depth = parseDepth(r["depth"]);
  if (r.has("stretching")) {
    w.stretching = r["stretching"].choice({"wheeler", "none"}) == 0 ? waves::Stretching::kWheeler
                                                                    : waves::Stretching::kNone;
  }
  if (w.type == WaveType::kRegular)
    parseRegular(r, w);
  if (w.type == WaveType::kIrregular)
    parseIrregular(r, w);
  if (w.type == WaveType::kMeasured)
    parseMeasured(r, w, c);
  return w;
}

}  // namespace seaway::casefile
