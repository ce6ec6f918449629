#include <cmath>
#include <string>

#include "case_sections.h"

namespace seaway::casefile {
namespace {

FreeingPortSpec parsePort(const YamlReader& r) {
  r.requireMap();
  r.allowKeys(caseMapKeyNames("green_water.freeing_ports.N"));
  FreeingPortSpec p;
  if (r.has("side")) {
    const int k = r["side"].choice({"port", "starboard", "both"});
    p.side = k == 0 ? FreeingPortSpec::Side::kPort
                    : (k == 1 ? FreeingPortSpec::Side::kStarboard : FreeingPortSpec::Side::kBoth);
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

}  // namespace

const std::vector<CaseMap>& greenWaterCaseMaps() {
  const std::optional<Quantity> none;
  const Quantity len = Quantity::kLength, number = Quantity::kDimensionless;
  static const std::vector<CaseMap> maps = {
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
  return maps;
}

void parseGreenWater(const YamlReader& root, Case& c) {
  if (!root.has("green_water"))
    return;
  const YamlReader r = root["green_water"];
  r.requireMap();
  r.allowKeys(caseMapKeyNames("green_water"));
  GreenWaterSpec& s = c.greenWater;
  s.enabled = true;
  s.key = r.path();
  s.line = r.line();
  if (r.has("deck")) {
    const YamlReader d = r["deck"];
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
    const YamlReader gr = r["grid"];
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
    const YamlReader ports = r["freeing_ports"];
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
}

}  // namespace seaway::casefile
