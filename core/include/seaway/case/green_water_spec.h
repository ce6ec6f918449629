#pragma once
// The `green_water` section of a case (see doc/case-file.md and doc/green-water.md), parsed by
// core/src/case/case_green_water.cpp and turned into the green-water force model by the model
// builder. Absent: no water on deck is modelled.

#include <optional>
#include <string>
#include <vector>

namespace seaway {

// A freeing port in the bulwark at deck level: orifice flow Q = C_d A sqrt(2 g dH) through it.
struct FreeingPortSpec {
  enum class Side { kPort, kStarboard, kBoth };
  Side side = Side::kBoth;
  double xAft = 0.0, xFore = 0.0;  // its span along the ship, m in B
  double area = 0.0;               // open area on each side, m2
  double dischargeCoefficient = 0.6;
  bool nonReturn = false;  // a flap: water leaves, none comes in
};

struct GreenWaterSpec {
  bool enabled = false;
  std::string key;  // dotted key and line of the section, for messages
  int line = 0;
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
  std::vector<FreeingPortSpec> ports;
  // Weir coefficients: inflow q = c_in sqrt(g) H^1.5 (Ritter's dam break, 8/27), exit over the
  // edge q = c_out sqrt(g) H^1.5 (critical flow over a broad crest, (2/3)^1.5).
  double inflowCoefficient = 8.0 / 27.0;
  double outflowCoefficient = 0.5443310539518174;
  double initialDepth = 0.0;  // m of water on deck at time 0 (a lake at rest on the deck)
  double cfl = 0.45;
};

}  // namespace seaway
