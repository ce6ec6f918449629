#include <string>

#include "case_sections.h"

namespace seaway::casefile {

void parseLoads(const YamlReader& root, Case& c) {
  if (!root.has("loads"))
    return;
  const YamlReader r = root["loads"];
  r.requireMap();
  r.allowKeys({"stations", "neutral_axis", "mass_items"});
  LoadsSpec& s = c.loads;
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
  const YamlReader items = r["mass_items"];
  if (!items.isSequence() || items.size() == 0)
    throw items.error("a list of mass items: {name, mass, x: [aft, fore], y, z}");
  s.itemsLine = items.line();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const YamlReader it = items.at(i);
    it.requireMap();
    it.allowKeys({"name", "mass", "x", "y", "z"});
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
    s.items.push_back(m);
  }
}

}  // namespace seaway::casefile
