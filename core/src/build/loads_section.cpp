// The case's `loads` section (build/loads_section.h): its keys, its parser and its builder, in
// one place.

#include "seaway/build/loads_section.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../case/case_sections.h"
#include "seaway/build/hull_girder_loads.h"
#include "seaway/case/case.h"

namespace seaway::build {

using casefile::YamlReader;

namespace {

class LoadsSection : public SectionEntry {
 public:
  LoadsSpec spec;
};

// {stiffness: [[x, EI_v, kGA_v, EI_h, kGA_h], ...], modes, damping, elements, rotary_radius,
// wet}: EI in N m2 (a bare number), kGA a force.
void parseElastic(const YamlReader& r, ElasticSpec& e) {
  r.requireMap();
  r.allowKeys(caseMapKeyNames("loads.elastic"));
  e.enabled = true;
  e.key = r.path();
  e.line = r.line();
  const YamlReader st = r["stiffness"];
  if (!st.isSequence() || st.size() == 0)
    throw st.error(
        "rows [x, EI_vertical N m2, kGA_vertical N, EI_horizontal N m2, kGA_horizontal N], in "
        "order along the ship (one row: a uniform beam)");
  for (std::size_t i = 0; i < st.size(); ++i) {
    const YamlReader row = st.at(i);
    if (!row.isSequence() || row.size() != 5)
      throw row.error("a row is [x, EI_vertical, kGA_vertical, EI_horizontal, kGA_horizontal]");
    ElasticSpec::Row v;
    v.x = row.at(0).quantity(Quantity::kLength);
    v.eiVertical = row.at(1).positive(Quantity::kDimensionless);
    v.gaVertical = row.at(2).positive(Quantity::kForce);
    v.eiHorizontal = row.at(3).positive(Quantity::kDimensionless);
    v.gaHorizontal = row.at(4).positive(Quantity::kForce);
    if (!e.stiffness.empty() && !(v.x > e.stiffness.back().x))
      throw row.at(0).error("the rows must go forward along the ship");
    e.stiffness.push_back(v);
  }
  if (r.has("modes"))
    e.modes = r["modes"].integer(1, 6);
  if (r.has("damping")) {
    e.damping = r["damping"].nonNegative(Quantity::kDimensionless);
    if (!(e.damping < 1.0))
      throw r["damping"].error("a damping ratio below 1 (e.g. 0.01 or 1 %)");
  }
  if (r.has("elements"))
    e.elements = r["elements"].integer(10, 2000);
  if (r.has("rotary_radius"))
    e.rotaryRadius = r["rotary_radius"].nonNegative(Quantity::kLength);
  if (r.has("wet"))
    e.wet = r["wet"].boolean();
}

std::vector<CaseMap> loadsMaps() {
  const std::optional<Quantity> none;
  const Quantity len = Quantity::kLength;
  return {
      {"loads",
       {{"stations", len, "x (body frame) of the sections whose loads are wanted", "required"},
        {"neutral_axis", len, "z (body frame) the bending moments are taken about",
         "midway from the baseline to the top"},
        {"time_series", none, "true: seaway run records the loads", "false"},
        {"mass_items", none, "a list of {name, mass, x, y, z, roll_radius}", "-"},
        {"weight_curve", none, "mass per metre at points along the ship (a map)", "-"},
        {"elastic", none, "the hull girder as a Timoshenko beam (a map)", "-"}}},
      {"loads.weight_curve",
       {{"points", none, "[[x m, kg per metre], ...], forward along the ship", "required"},
        {"y", len, "of the curve's mass", "0"},
        {"z", len, "of the curve's mass", "the centre of gravity's"},
        {"roll_radius", len, "radius of gyration of its sections", "0"}}},
      {"loads.mass_items.N",
       {{"name", none, "for messages", "itemN"},
        {"mass", Quantity::kMass, "of the item", "required"},
        {"x", len, "[aft, fore] it is spread over, or a point", "required"},
        {"y", len, "of its centre", "0"},
        {"z", len, "of its centre", "the centre of gravity's"},
        {"roll_radius", len, "radius of gyration of its sections", "0"}}},
      {"loads.elastic",
       {{"stiffness", none, "rows [x, EI_v, kGA_v, EI_h, kGA_h] (m, N m2, N)", "required"},
        {"modes", none, "elastic modes per plane (1-6)", "1"},
        {"damping", Quantity::kDimensionless, "the structure's damping ratio (below 1)", "0.01"},
        {"elements", none, "beam elements (10-2000)", "120"},
        {"rotary_radius", len, "sections' radius of gyration (rotary inertia)", "0"},
        {"wet", none, "the modes' added mass from the panel method", "true"}}},
  };
}

std::shared_ptr<const SectionEntry> parseLoads(const YamlReader& r) {
  r.requireMap();
  r.allowKeys(caseMapKeyNames("loads"));
  auto section = std::make_shared<LoadsSection>();
  section->key = r.path();
  section->line = r.line();
  LoadsSpec& s = section->spec;
  s.enabled = true;
  s.key = r.path();
  s.line = r.line();
  const YamlReader st = r["stations"];
  if (!st.isSequence() || st.size() == 0)
    throw st.error("a list of stations along the ship (x in the body frame)");
  for (std::size_t i = 0; i < st.size(); ++i)
    s.stations.push_back(st.at(i).quantity(Quantity::kLength));
  if (r.has("neutral_axis"))
    s.neutralAxis = r["neutral_axis"].quantity(Quantity::kLength);
  if (r.has("time_series"))
    s.timeSeries = r["time_series"].boolean();
  if (r.has("elastic"))
    parseElastic(r["elastic"], s.elastic);
  if (!r.has("mass_items") && !r.has("weight_curve"))
    throw r.error("give the mass distribution: 'mass_items', 'weight_curve' or both");
  s.itemsLine = r.line();
  if (r.has("weight_curve")) {
    // {points: [[x, kg per metre], ...], y, z}: linear between the points, one item a segment.
    const YamlReader wc = r["weight_curve"];
    wc.requireMap();
    wc.allowKeys(caseMapKeyNames("loads.weight_curve"));
    const YamlReader pts = wc["points"];
    if (!pts.isSequence() || pts.size() < 2)
      throw pts.error("at least two points [x, kg per metre], in order along the ship");
    std::vector<std::pair<double, double>> p;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const YamlReader pt = pts.at(i);
      if (!pt.isSequence() || pt.size() != 2)
        throw pt.error("a point is [x, kg per metre]");
      const double x = pt.at(0).quantity(Quantity::kLength);
      const double w = pt.at(1).nonNegative(Quantity::kDimensionless);
      if (!p.empty() && !(x > p.back().first))
        throw pt.at(0).error("the points must go forward along the ship");
      p.emplace_back(x, w);
    }
    const double y = wc.quantityOr("y", Quantity::kLength, 0.0);
    const double rollRadius =
        wc.has("roll_radius") ? wc["roll_radius"].nonNegative(Quantity::kLength) : 0.0;
    std::optional<double> z;
    if (wc.has("z"))
      z = wc["z"].quantity(Quantity::kLength);
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const double len = p[i + 1].first - p[i].first, sum = p[i].second + p[i + 1].second;
      if (!(sum > 0.0))
        continue;
      MassItemSpec m;
      m.name = "weight curve " + std::to_string(i);
      m.mass = 0.5 * sum * len;
      m.xAft = p[i].first;
      m.xFore = p[i + 1].first;
      m.y = y;
      m.z = z;
      m.slope = (p[i + 1].second - p[i].second) / sum;
      m.rollRadius = rollRadius;
      s.items.push_back(m);
    }
  }
  if (!r.has("mass_items"))
    return section;
  const YamlReader items = r["mass_items"];
  if (!items.isSequence() || items.size() == 0)
    throw items.error("a list of mass items: {name, mass, x: [aft, fore], y, z}");
  s.itemsLine = items.line();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const YamlReader it = items.at(i);
    it.requireMap();
    it.allowKeys(caseMapKeyNames("loads.mass_items.N"));
    MassItemSpec m;
    m.name = it.textOr("name", "item" + std::to_string(i));
    m.mass = it["mass"].nonNegative(Quantity::kMass);
    const YamlReader x = it["x"];
    if (x.isSequence()) {
      const std::vector<double> span = x.quantities(Quantity::kLength, 2);
      if (!(span[1] >= span[0]))
        throw x.error("give the span as [aft, fore]");
      m.xAft = span[0];
      m.xFore = span[1];
    } else {
      m.xAft = m.xFore = x.quantity(Quantity::kLength);
    }
    m.y = it.quantityOr("y", Quantity::kLength, 0.0);
    if (it.has("z"))
      m.z = it["z"].quantity(Quantity::kLength);
    if (it.has("roll_radius"))
      m.rollRadius = it["roll_radius"].nonNegative(Quantity::kLength);
    s.items.push_back(m);
  }
  return section;
}

}  // namespace

const SectionBuilder& loadsSection() {
  static const SectionType type{"loads", "stations and the mass distribution for the loads (a map)",
                                loadsMaps(), [](const YamlReader& r) { return parseLoads(r); }};
  static const SectionBuilder builder{
      &type, [](const SectionEntry& /*entry*/, const Case& c, BuiltModel& built) {
        // The time-domain loads, with `time_series: true` (the static and frequency-domain
        // analyses read the settings themselves, through loadsSpec).
        addHullGirderLoads(c, built);
      }};
  return builder;
}

const LoadsSpec& loadsSpec(const Case& c) {
  static const LoadsSpec none;
  const auto* s = findSection<LoadsSection>(c);
  return s ? s->spec : none;
}

void setLoadsSpec(Case& c, const LoadsSpec& spec) {
  auto section = std::make_shared<LoadsSection>();
  section->key = loadsSection().type->key;
  section->line = spec.line;
  section->spec = spec;
  placeSection(c, section);
}

}  // namespace seaway::build
