// The case's `green_water` section (build/green_water_section.h): its keys, its parser and its
// builder, in one place.

#include "seaway/build/green_water_section.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../case/case_sections.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway/forces/green_water.h"
#include "seaway/system/model.h"

namespace seaway::build {
namespace {

// A freeing port in the bulwark at deck level: orifice flow Q = C_d A sqrt(2 g dH) through it.
struct FreeingPort {
  enum class Side { kPort, kStarboard, kBoth };
  Side side = Side::kBoth;
  double xAft = 0.0, xFore = 0.0;  // its span along the ship, m in B
  double area = 0.0;               // open area on each side, m2
  double dischargeCoefficient = 0.6;
  bool nonReturn = false;  // a flap: water leaves, none comes in
};

class GreenWaterSection : public SectionEntry {
 public:
  // The deck: a plane at `height` above the body origin; its extent and half-breadths from the
  // hull (the deck edge at each station) unless given.
  std::optional<double> height;   // m
  std::optional<double> xAft;     // m
  std::optional<double> xFore;    // m
  std::optional<double> breadth;  // m (a rectangular deck of this breadth)
  double camber = 0.0;            // m, rise of the deck at the centre line above its edge
  int cellsX = 100, cellsY = 20;
  double bulwark = 0.0;               // m, height of the bulwark above the deck edge
  std::optional<double> breakwaterX;  // m, a transverse wall across the deck
  std::vector<FreeingPort> ports;
  // Weir coefficients: inflow q = c_in sqrt(g) H^1.5 (Ritter's dam break, 8/27), exit over the
  // edge q = c_out sqrt(g) H^1.5 (critical flow over a broad crest, (2/3)^1.5).
  double inflowCoefficient = 8.0 / 27.0;
  double outflowCoefficient = 0.5443310539518174;
  double initialDepth = 0.0;  // m of water on deck at time 0 (a lake at rest on the deck)
  double cfl = 0.45;
};

FreeingPort parsePort(const casefile::YamlReader& r) {
  r.requireMap();
  r.allowKeys(caseMapKeyNames("green_water.freeing_ports.N"));
  FreeingPort p;
  if (r.has("side")) {
    const int k = r["side"].choice({"port", "starboard", "both"});
    p.side = k == 0 ? FreeingPort::Side::kPort
                    : (k == 1 ? FreeingPort::Side::kStarboard : FreeingPort::Side::kBoth);
  }
  const std::vector<double> x = r["x"].quantities(Quantity::kLength, 2);
  if (!(x[1] > x[0]))
    throw r["x"].error("give the port's span as [aft, fore] with fore beyond aft");
  p.xAft = x[0];
  p.xFore = x[1];
  p.area = r["area"].positive(Quantity::kArea);
  if (r.has("discharge_coefficient")) {
    p.dischargeCoefficient = r["discharge_coefficient"].positive(Quantity::kDimensionless);
    if (p.dischargeCoefficient > 1.0)
      throw r["discharge_coefficient"].error("a discharge coefficient is at most 1");
  }
  if (r.has("non_return"))
    p.nonReturn = r["non_return"].boolean();
  return p;
}

std::vector<CaseMap> greenWaterMaps() {
  const std::optional<Quantity> none;
  const Quantity len = Quantity::kLength, number = Quantity::kDimensionless;
  return {
      {"green_water",
       {{"deck", none, "the deck plane and grid's extent (a map)", "the hull's"},
        {"grid", none, "[cells along, cells across]", "[100, 20]"},
        {"bulwark", len, "height above the deck edge", "0"},
        {"breakwater", len, "x of a transverse wall on deck", "none"},
        {"freeing_ports", none,
         "a list of ports {side, x, area, discharge_coefficient, non_return}", "none"},
        {"inflow_coefficient", number, "c_in of q = c_in sqrt(g) H^1.5", "8/27"},
        {"outflow_coefficient", number, "c_out of the exit over the edge", "(2/3)^1.5"},
        {"initial_depth", len, "water on deck at time 0", "0"},
        {"courant", number, "of the deck flow's substeps (0.05-0.5)", "0.45"}}},
      {"green_water.deck",
       {{"height", len, "the deck plane above the body origin", "the hull's top"},
        {"aft", len, "the grid's aft end along x", "the hull's"},
        {"fore", len, "the grid's fore end along x", "the hull's"},
        {"breadth", len, "a rectangular deck of this breadth", "the hull's deck edge"},
        {"camber", len, "rise of the deck at the centre line", "0"}}},
      {"green_water.freeing_ports.N",
       {{"side", none, "port, starboard or both", "both"},
        {"x", len, "[aft, fore]", "required"},
        {"area", Quantity::kArea, "on each side", "required"},
        {"discharge_coefficient", number, "at most 1", "0.6"},
        {"non_return", none, "true: a flap, water leaves and none comes in", "false"}}},
  };
}

std::shared_ptr<const SectionEntry> parseGreenWater(const casefile::YamlReader& r) {
  r.requireMap();
  r.allowKeys(caseMapKeyNames("green_water"));
  auto section = std::make_shared<GreenWaterSection>();
  GreenWaterSection& s = *section;
  s.key = r.path();
  s.line = r.line();
  if (r.has("deck")) {
    const casefile::YamlReader d = r["deck"];
    d.requireMap();
    d.allowKeys(caseMapKeyNames("green_water.deck"));
    if (d.has("height"))
      s.height = d["height"].quantity(Quantity::kLength);
    if (d.has("aft"))
      s.xAft = d["aft"].quantity(Quantity::kLength);
    if (d.has("fore"))
      s.xFore = d["fore"].quantity(Quantity::kLength);
    if (s.xAft && s.xFore && !(*s.xFore > *s.xAft))
      throw d["fore"].error("the deck's fore end must lie ahead of its aft end");
    if (d.has("breadth"))
      s.breadth = d["breadth"].positive(Quantity::kLength);
    s.camber = d.quantityOr("camber", Quantity::kLength, 0.0);
    if (s.camber < 0.0)
      throw d["camber"].error("must not be negative");
  }
  if (r.has("grid")) {
    const casefile::YamlReader gr = r["grid"];
    if (!gr.isSequence() || gr.size() != 2)
      throw gr.error("give the deck grid as [cells along, cells across]");
    s.cellsX = gr.at(0).integer(2, 2000);
    s.cellsY = gr.at(1).integer(2, 400);
  }
  s.bulwark = r.quantityOr("bulwark", Quantity::kLength, 0.0);
  if (s.bulwark < 0.0)
    throw r["bulwark"].error("must not be negative");
  if (r.has("breakwater"))
    s.breakwaterX = r["breakwater"].quantity(Quantity::kLength);
  if (r.has("freeing_ports")) {
    const casefile::YamlReader ports = r["freeing_ports"];
    if (!ports.isSequence())
      throw ports.error("a list of freeing ports");
    for (std::size_t i = 0; i < ports.size(); ++i)
      s.ports.push_back(parsePort(ports.at(i)));
  }
  if (r.has("inflow_coefficient"))
    s.inflowCoefficient = r["inflow_coefficient"].positive(Quantity::kDimensionless);
  if (r.has("outflow_coefficient"))
    s.outflowCoefficient = r["outflow_coefficient"].positive(Quantity::kDimensionless);
  s.initialDepth = r.quantityOr("initial_depth", Quantity::kLength, 0.0);
  if (s.initialDepth < 0.0)
    throw r["initial_depth"].error("must not be negative");
  if (r.has("courant")) {
    s.cfl = r["courant"].positive(Quantity::kDimensionless);
    if (s.cfl > 0.5 || s.cfl < 0.05)
      throw r["courant"].error("the deck's Courant number must be between 0.05 and 0.5");
  }
  return section;
}

void buildGreenWater(const GreenWaterSection& s, const Case& c, system::Model& m) {
  try {
    double height = 0.0;
    if (s.height) {
      height = *s.height;
    } else {
      if (m.hull.empty())
        throw InputError("give 'deck.height': there is no hull mesh to take the deck from");
      height = m.hull.vertices()[0].z();
      for (const Vec3& p : m.hull.vertices())
        height = std::max(height, p.z());
    }
    forces::GreenWaterDeck deck;
    const double* aft = s.xAft ? &*s.xAft : nullptr;
    const double* fore = s.xFore ? &*s.xFore : nullptr;
    const double* breadth = s.breadth ? &*s.breadth : nullptr;
    if (m.hull.empty() && (!aft || !fore || !breadth))
      throw InputError("give the deck's 'aft', 'fore' and 'breadth': there is no hull mesh");
    if (m.hull.empty())
      deck = forces::rectangularDeck(s.cellsX, s.cellsY, *aft, *fore, *breadth, height, s.camber);
    else
      deck = forces::deckFromHull(m.hull, s.cellsX, s.cellsY, height, s.camber, aft, fore, breadth);
    deck.bulwark = s.bulwark;
    if (s.breakwaterX) {
      const double i = (*s.breakwaterX - deck.grid.x0) / deck.grid.dx;
      if (!(i > 0.5 && i < deck.grid.nx - 0.5))
        throw InputError("the breakwater lies off the deck");
      deck.breakwaterFace = static_cast<int>(std::lround(i));
    }
    for (const FreeingPort& p : s.ports) {
      forces::GreenWaterDeck::Port q;
      q.side = p.side == FreeingPort::Side::kPort
                   ? 1
                   : (p.side == FreeingPort::Side::kStarboard ? -1 : 0);
      q.xAft = p.xAft;
      q.xFore = p.xFore;
      q.area = p.area;
      q.cd = p.dischargeCoefficient;
      q.nonReturn = p.nonReturn;
      deck.ports.push_back(q);
    }
    deck.inflowCoefficient = s.inflowCoefficient;
    deck.outflowCoefficient = s.outflowCoefficient;
    deck.initialDepth = s.initialDepth;
    deck.cfl = s.cfl;
    m.add(std::make_unique<forces::GreenWaterForce>(std::move(deck), m.rho, m.g));
  } catch (const InputError& e) {
    if (!e.file().empty())
      throw;
    throw InputError(e.what(), c.path, s.line, s.key);
  }
}

}  // namespace

const SectionBuilder& greenWaterSection() {
  static const SectionType type{"green_water", "water on deck (a map)", greenWaterMaps(),
                                parseGreenWater};
  static const SectionBuilder builder{
      &type, [](const SectionEntry& entry, const Case& c, BuiltModel& built) {
        buildGreenWater(static_cast<const GreenWaterSection&>(entry), c, *built.model);
      }};
  return builder;
}

}  // namespace seaway::build
