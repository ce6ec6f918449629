#include <cmath>
#include <string>

#include "case_sections.h"

namespace seaway::casefile {
namespace {

FreeingPortSpec parsePort(const YamlReader& r) {
  r.requireMap();
  r.allowKeys({"side", "x", "area", "discharge_coefficient", "non_return"});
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

void parseGreenWater(const YamlReader& root, Case& c) {
  if (!root.has("green_water"))
    return;
  const YamlReader r = root["green_water"];
  r.requireMap();
  r.allowKeys({"deck", "grid", "bulwark", "breakwater", "freeing_ports", "inflow_coefficient",
               "outflow_coefficient", "initial_depth", "courant"});
  GreenWaterSpec& s = c.greenWater;
  s.enabled = true;
  s.key = r.path();
  s.line = r.line();
  if (r.has("deck")) {
    const YamlReader d = r["deck"];
    d.requireMap();
    d.allowKeys({"height", "aft", "fore", "breadth", "camber"});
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
