#include <algorithm>
#include <cmath>
#include <memory>

#include "model_sections.h"
#include "seaway/error.h"
#include "seaway/forces/green_water.h"

namespace seaway::build {

void addGreenWaterModel(const Case& c, BuiltModel& built) {
  const GreenWaterSpec& s = c.greenWater;
  if (!s.enabled)
    return;
  Model& m = *built.model;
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
    for (const FreeingPortSpec& p : s.ports) {
      forces::GreenWaterDeck::Port q;
      q.side = p.side == FreeingPortSpec::Side::kPort
                   ? 1
                   : (p.side == FreeingPortSpec::Side::kStarboard ? -1 : 0);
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

}  // namespace seaway::build
