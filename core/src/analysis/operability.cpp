#include "seaway/analysis/operability.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "../case/yaml_reader.h"
#include "../common/text_fields.h"
#include "seaway/analysis/crew_criteria.h"
#include "seaway/build/build.h"
#include "seaway/error.h"
#include "seaway/waves/spectrum.h"

namespace seaway::analysis {

namespace {

// Positive and increasing class centres.
void checkCentres(const std::vector<double>& v, const std::string& what, const std::string& path,
                  int line) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(v[i] > 0.0))
      throw InputError("the " + what + " class centres must be positive", path, line);
    if (i > 0 && !(v[i] > v[i - 1]))
      throw InputError("the " + what + " class centres must increase", path, line);
  }
}

}  // namespace

ScatterDiagram readScatterDiagram(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError("cannot open the scatter diagram", path);
  ScatterDiagram s;
  s.path = path;
  std::string line;
  int n = 0;
  bool header = false;
  double total = 0.0;
  while (std::getline(in, line)) {
    ++n;
    const std::string t = text::trim(line);
    if (t.empty())
      continue;
    if (t[0] == '#') {
      if (!header)
        s.notes.push_back(text::trim(t.substr(1)));
      continue;
    }
    const std::vector<std::string> cells = text::splitFields(t);
    if (!header) {
      if (cells.size() < 2 || cells[0] != "hs_m\\tz_s")
        throw InputError("the header is hs_m\\tz_s then the Tz class centres (s)", path, n);
      for (std::size_t k = 1; k < cells.size(); ++k) {
        double v = 0.0;
        if (!text::parseNumber(cells[k], v))
          throw InputError("not a number: '" + cells[k] + "'", path, n);
        s.tz.push_back(v);
      }
      checkCentres(s.tz, "Tz", path, n);
      header = true;
      continue;
    }
    if (cells.size() != s.tz.size() + 1) {
      throw InputError("a row has the Hs class centre and " + std::to_string(s.tz.size()) +
                           " probabilities (" + std::to_string(cells.size()) + " values here)",
                       path, n);
    }
    double h = 0.0;
    if (!text::parseNumber(cells[0], h))
      throw InputError("not a number: '" + cells[0] + "'", path, n);
    s.hs.push_back(h);
    checkCentres(s.hs, "Hs", path, n);
    std::vector<double> row;
    for (std::size_t k = 1; k < cells.size(); ++k) {
      double v = 0.0;
      if (!text::parseNumber(cells[k], v) || v < 0.0)
        throw InputError("'" + cells[k] + "' is not a probability (a number >= 0)", path, n);
      row.push_back(v);
      total += v;
    }
    s.p.push_back(row);
  }
  if (!header)
    throw InputError("no header (hs_m\\tz_s, then the Tz class centres)", path);
  if (s.hs.empty() || !(total > 0.0))
    throw InputError("the scatter diagram holds no probability", path);
  for (auto& row : s.p) {
    for (double& v : row)
      v /= total;
  }
  return s;
}

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The point's channel of a crew criterion NAME<suffix> (the reference point's without a name).
std::string pointChannel(const std::string& name, const std::string& suffix,
                         const std::string& channel) {
  const std::string point = name.substr(0, name.size() - suffix.size());
  if (point.empty())
    return channel;
  if (point.back() != '_')
    return "";
  return point + channel;
}

}  // namespace

Criterion makeCriterion(const std::string& name, double limit, double hours, double tipping) {
  Criterion c;
  c.name = name;
  c.channel = name;
  c.limit = limit;
  c.hours = hours;
  c.tipping = tipping;
  const struct {
    const char* suffix;
    CriterionKind kind;
    const char* channel;
  } crew[] = {
      {"msi_pct", CriterionKind::kMsi, "vertical_acceleration_m_s2"},
      {"msdv", CriterionKind::kMsdv, "vertical_acceleration_m_s2"},
      {"mii_per_min", CriterionKind::kMii, "lateral_acceleration_m_s2"},
  };
  for (const auto& k : crew) {
    if (endsWith(name, k.suffix)) {
      const std::string ch = pointChannel(name, k.suffix, k.channel);
      if (ch.empty())
        continue;
      c.kind = k.kind;
      c.channel = ch;
      if (ch == "lateral_acceleration_m_s2")
        throw InputError("'" + name +
                         "' needs a point (NAME_mii_per_min): the lateral force is a "
                         "point's");
    }
  }
  if (!(limit > 0.0) || !std::isfinite(limit))
    throw InputError("the limit of '" + name + "' must be positive");
  if (c.kind == CriterionKind::kMsi && !(limit < 100.0))
    throw InputError("the limit of '" + name + "' is a percentage below 100");
  if (c.kind == CriterionKind::kMsdv && !(hours > 0.0 && std::isfinite(hours)))
    throw InputError("the exposure of '" + name + "' must be a positive number of hours");
  if (c.kind == CriterionKind::kMii && !(tipping > 0.0 && tipping < 10.0))
    throw InputError("'" + name +
                     "' needs its tipping coefficient (tipping: l / h, half the "
                     "stance over the height of the person's centre of gravity)");
  return c;
}

double limitingHs(const Criterion& c, const SpectralChannel& unitSea) {
  const double inf = std::numeric_limits<double>::infinity();
  switch (c.kind) {
    case CriterionKind::kRms:
      return unitSea.rms > 0.0 ? c.limit / unitSea.rms : inf;
    case CriterionKind::kMsi: {
      if (!(unitSea.m0 > 0.0) || !(unitSea.m2 > 0.0))
        return inf;
      const double omega = std::sqrt(unitSea.m2 / unitSea.m0);
      const double meanAbs = std::sqrt(2.0 * unitSea.m0 / std::acos(-1.0));
      return accelerationForIncidence(c.limit, omega) / meanAbs;
    }
    case CriterionKind::kMsdv:
      return unitSea.m0Wf > 0.0 ? c.limit / std::sqrt(unitSea.m0Wf * c.hours * 3600.0) : inf;
    case CriterionKind::kMii: {
      // rate(Hs) = 2 nu0 exp(-(kappa g)^2 / (2 Hs^2 m0)) rises to 2 nu0 as Hs grows.
      if (!(unitSea.m0 > 0.0) || !(unitSea.m2 > 0.0))
        return inf;
      const double perMinute =
          60.0 * 2.0 * std::sqrt(unitSea.m2 / unitSea.m0) / (2.0 * std::acos(-1.0));
      if (!(perMinute > c.limit))
        return inf;
      const double level = c.tipping * kStandardGravity;
      return level / std::sqrt(2.0 * unitSea.m0 * std::log(perMinute / c.limit));
    }
  }
  return inf;
}

double criterionValue(const Criterion& c, const SpectralChannel& unitSea, double hs) {
  switch (c.kind) {
    case CriterionKind::kRms:
      return hs * unitSea.rms;
    case CriterionKind::kMsi:
      return gaussianIncidence(hs * hs * unitSea.m0, hs * hs * unitSea.m2);
    case CriterionKind::kMsdv:
      return hs * std::sqrt(unitSea.m0Wf * c.hours * 3600.0);
    case CriterionKind::kMii:
      return 60.0 * tippingRate(hs * hs * unitSea.m0, hs * hs * unitSea.m2, c.tipping);
  }
  return 0.0;
}

double peakPeriodForTz(waves::SpectrumType shape, double gamma, double tz) {
  if (!(tz > 0.0) || !std::isfinite(tz))
    throw InputError("a zero-up-crossing period must be positive");
  // Tz / Tp is the shape's own (the spectra scale with Tp): from the moments of one at Tp = 1.
  const auto unit = waves::makeSpectrum(shape, 1.0, 1.0, gamma);
  const double ratio = 2.0 * std::acos(-1.0) *
                       std::sqrt(waves::spectralMoment(*unit, 0) / waves::spectralMoment(*unit, 2));
  return tz / ratio;
}

std::vector<OperabilityCase> operability(const Case& base, const ScatterDiagram& scatter,
                                         const std::vector<double>& speeds,
                                         const std::vector<double>& headings,
                                         const std::vector<ShipPoint>& points,
                                         const std::vector<Criterion>& criteria, int frequencies) {
  if (criteria.empty())
    throw InputError("an operability assessment needs at least one criterion");
  for (const Criterion& c : criteria)
    makeCriterion(c.name, c.limit, c.hours, c.tipping);  // its checks
  std::vector<OperabilityCase> out;
  for (const double speed : speeds) {
    // The model depends on the speed, not on the sea state: built once per speed.
    Case atSpeed = base;
    atSpeed.ship.speed = speed;
    atSpeed.waves.type = waves::WaveType::kIrregular;
    atSpeed.waves.hs = 1.0;
    if (!(atSpeed.waves.tp > 0.0))
      atSpeed.waves.tp =
          peakPeriodForTz(atSpeed.waves.spectrum, atSpeed.waves.gamma, scatter.tz.front());
    const build::BuiltModel built = build::buildModel(atSpeed);
    for (const double heading : headings) {
      OperabilityCase oc;
      oc.speed = speed;
      oc.heading = heading;
      oc.limitingHs.assign(scatter.tz.size(), std::vector<double>(criteria.size()));
      for (std::size_t j = 0; j < scatter.tz.size(); ++j) {
        Case c = atSpeed;
        c.waves.heading = heading;
        c.waves.tp = peakPeriodForTz(c.waves.spectrum, c.waves.gamma, scatter.tz[j]);
        const SpectralResponse r = spectralResponse(c, built, frequencies, points);
        for (std::size_t k = 0; k < criteria.size(); ++k) {
          const SpectralChannel* ch = nullptr;
          for (const SpectralChannel& x : r.channels) {
            if (x.name == criteria[k].channel)
              ch = &x;
          }
          if (!ch) {
            std::string names;
            for (const SpectralChannel& x : r.channels)
              names += (names.empty() ? "" : ", ") + x.name;
            throw InputError("no response '" + criteria[k].channel + "' (the responses: " + names +
                             ")");
          }
          oc.limitingHs[j][k] = limitingHs(criteria[k], *ch);
        }
      }
      oc.operable.assign(criteria.size(), 0.0);
      for (std::size_t i = 0; i < scatter.hs.size(); ++i) {
        for (std::size_t j = 0; j < scatter.tz.size(); ++j) {
          bool all = true;
          for (std::size_t k = 0; k < criteria.size(); ++k) {
            const bool ok = scatter.hs[i] <= oc.limitingHs[j][k];
            if (ok)
              oc.operable[k] += scatter.p[i][j];
            all = all && ok;
          }
          if (all)
            oc.overall += scatter.p[i][j];
        }
      }
      out.push_back(std::move(oc));
    }
  }
  return out;
}

Assessment loadAssessment(const std::string& path) {
  const YAML::Node root =
      casefile::parseYaml(text::readFile(path, "cannot open the assessment file"), path);
  if (!root.IsMap())
    throw InputError("an assessment file is a mapping (case, scatter, speeds, ...)", path, 1);
  const casefile::YamlReader r(root, "", std::make_shared<const std::string>(path));
  r.allowKeys({"case", "cases", "scatter", "speeds", "headings", "points", "criteria",
               "frequencies", "conditions", "seeds", "duration", "transient"});
  Assessment a;
  a.path = path;
  const std::string folder = std::filesystem::path(path).parent_path().string();
  const std::string dir = folder.empty() ? "." : folder;
  // A file the assessment names: missing is the assessment's error (its line and key); what
  // is wrong inside an existing one names that file.
  auto named = [&](const casefile::YamlReader& key) {
    const std::string file = casefile::resolvePath(dir, key.text());
    if (!std::filesystem::is_regular_file(file))
      throw key.error("no such file: " + file);
    return file;
  };
  if (r.has("case") == r.has("cases"))
    throw r.error("give the ship as case: FILE or its variants as cases: {NAME: FILE, ...}");
  if (r.has("case")) {
    Variant v;
    v.ship = loadCase(named(r["case"]));
    v.name = v.ship.name.empty() ? std::filesystem::path(v.ship.path).stem().string() : v.ship.name;
    a.variants.push_back(std::move(v));
  } else {
    const casefile::YamlReader cases = r["cases"];
    cases.requireMap();
    for (const auto& kv : YAML::Node(root["cases"])) {
      Variant v;
      v.name = kv.first.Scalar();
      for (const char ch : v.name) {
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'))
          throw cases[v.name].error("a variant's name is letters, digits, '_' and '-'");
      }
      v.ship = loadCase(named(cases[v.name]));
      a.variants.push_back(std::move(v));
    }
    if (a.variants.empty())
      throw cases.error("name at least one variant (NAME: case file)");
  }
  // The scatter diagram, speeds and headings of the frequency domain's assessment; a file of
  // time-domain conditions only may leave them out.
  const bool screening =
      r.has("scatter") || r.has("speeds") || r.has("headings") || !r.has("conditions");
  if (screening) {
    try {
      a.scatter = readScatterDiagram(named(r["scatter"]));
    } catch (const InputError& e) {
      if (!e.file().empty())
        throw;
      throw r["scatter"].error(e.detail());
    }
  }
  // A list of values with units, or {from, to, count}.
  auto series = [&](const char* key, Quantity q) {
    const casefile::YamlReader v = r[key];
    std::vector<double> out;
    if (v.isSequence()) {
      for (std::size_t i = 0; i < v.size(); ++i)
        out.push_back(v.at(i).quantity(q));
    } else if (v.isMap()) {
      v.allowKeys({"from", "to", "count"});
      const double from = v["from"].quantity(q), to = v["to"].quantity(q);
      const int n = v["count"].integer(1, 1000);
      for (int i = 0; i < n; ++i)
        out.push_back(n == 1 ? from : from + (to - from) * i / (n - 1));
    } else {
      throw v.error("expected a list of values or {from, to, count}");
    }
    if (out.empty())
      throw v.error("needs at least one value");
    return out;
  };
  if (screening) {
    a.speeds = series("speeds", Quantity::kSpeed);
    for (const double v : a.speeds) {
      if (!(v >= 0.0))
        throw r["speeds"].error("speeds must not be negative");
    }
    a.headings = series("headings", Quantity::kAngle);
  }
  if (auto pts = r.optional("points")) {
    pts->requireMap();
    for (const auto& kv : YAML::Node(root["points"])) {
      ShipPoint p;
      p.name = kv.first.Scalar();
      for (const char ch : p.name) {
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'))
          throw(*pts)[p.name].error("a point's name is letters, digits and '_'");
      }
      p.r = (*pts)[p.name].vec3(Quantity::kLength);
      a.points.push_back(p);
    }
  }
  const casefile::YamlReader crit = r["criteria"];
  crit.requireMap();
  for (const auto& kv : YAML::Node(root["criteria"])) {
    const std::string name = kv.first.Scalar();
    const casefile::YamlReader v = crit[name];
    double limit = 0.0, hours = 2.0, tipping = 0.0;
    if (v.isMap()) {
      v.allowKeys({"limit", "hours", "tipping"});
      limit = v["limit"].positive(Quantity::kDimensionless);
      if (v.has("hours"))
        hours = v["hours"].positive(Quantity::kDimensionless);
      if (v.has("tipping"))
        tipping = v["tipping"].positive(Quantity::kDimensionless);
    } else {
      limit = v.positive(Quantity::kDimensionless);
    }
    try {
      a.criteria.push_back(makeCriterion(name, limit, hours, tipping));
    } catch (const InputError& e) {
      throw v.error(e.detail());
    }
  }
  if (a.criteria.empty())
    throw crit.error("name at least one criterion (channel: RMS limit)");
  if (r.has("frequencies"))
    a.frequencies = r["frequencies"].integer(100, 100000);
  if (auto list = r.optional("conditions")) {
    if (!list->isSequence())
      throw list->error("a list of {speed, heading, hs, tz}");
    for (std::size_t i = 0; i < list->size(); ++i) {
      const casefile::YamlReader e = list->at(i);
      e.requireMap();
      e.allowKeys({"speed", "heading", "hs", "tz"});
      Condition c;
      c.speed = e["speed"].quantity(Quantity::kSpeed);
      if (!(c.speed >= 0.0))
        throw e["speed"].error("a speed must not be negative");
      c.heading = e["heading"].quantity(Quantity::kAngle);
      c.hs = e["hs"].positive(Quantity::kLength);
      c.tz = e["tz"].positive(Quantity::kTime);
      a.conditions.push_back(c);
    }
  }
  if (r.has("seeds"))
    a.seeds = r["seeds"].integer(1, 10000);
  if (r.has("duration"))
    a.duration = r["duration"].positive(Quantity::kTime);
  if (r.has("transient")) {
    a.transient = r["transient"].quantity(Quantity::kTime);
    if (!(a.transient >= 0.0) || !std::isfinite(a.transient))
      throw r["transient"].error("a transient must be a time of 0 s or more");
  }
  return a;
}

}  // namespace seaway::analysis
