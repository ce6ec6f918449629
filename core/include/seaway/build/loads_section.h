#pragma once
// The case's `loads` section (doc/case-file.md, doc/loads.md): the stations where the
// hull-girder loads are wanted, the height of the neutral axis, the ship's mass distribution as
// mass items (each spread evenly over a span along the ship) and a weight curve (mass per metre
// at points along the ship, linear between them), and the elastic hull girder. Its keys, parser
// and builder (the time-domain loads of build/hull_girder_loads.h, with `time_series: true`) are
// in core/src/build/loads_section.cpp, registered in core/src/build/sections.cpp
// (case/sections.h). `seaway loads`, `seaway modes`, the load RAOs and the pressure field read
// the settings through loadsSpec.

#include <optional>
#include <string>
#include <vector>

#include "seaway/build/section_builders.h"

namespace seaway {

struct MassItemSpec {
  std::string name;
  double mass = 0.0;               // kg
  double xAft = 0.0, xFore = 0.0;  // m in B (equal: a point mass)
  double y = 0.0;                  // m in B
  std::optional<double> z;         // m in B; default the ship's centre of gravity
  double slope = 0.0;              // linear density along the span (geometry::MassItem)
  double rollRadius = 0.0;         // m, each section's radius of gyration about the item's axis
};

// `loads: elastic:` the hull girder as a free-free Timoshenko beam (geometry/hull_beam.h,
// build/hull_modes.h): stiffness rows [x, EI_vertical, kGA_vertical, EI_horizontal,
// kGA_horizontal] (m, N m2, N), linear between them; the elastic modes wanted per plane, the
// structure's damping ratio, the element count, each section's radius of gyration about the
// neutral axis (the rotary inertia), whether the modes are wet (the panel method's added mass
// at omega -> infinity and the waterplane's restoring).
struct ElasticSpec {
  bool enabled = false;
  std::string key;
  int line = 0;
  struct Row {
    double x = 0.0, eiVertical = 0.0, gaVertical = 0.0, eiHorizontal = 0.0, gaHorizontal = 0.0;
  };
  std::vector<Row> stiffness;
  int modes = 1;
  double damping = 0.01;
  int elements = 120;
  double rotaryRadius = 0.0;
  bool wet = true;
};

struct LoadsSpec {
  bool enabled = false;
  std::string key;  // dotted key and line of the section, for messages
  int line = 0;
  std::vector<double> stations;       // x in B, m
  std::optional<double> neutralAxis;  // z in B, m; default midway from baseline to the top
  std::vector<MassItemSpec> items;
  int itemsLine = 0;
  bool timeSeries = false;  // the loads at the stations in a run's time series
  ElasticSpec elastic;
};

}  // namespace seaway

namespace seaway::build {

const SectionBuilder& loadsSection();

// The case's loads settings (enabled false when it has no `loads` section), and the case with
// them set (its section replaced, or added).
const LoadsSpec& loadsSpec(const Case& c);
void setLoadsSpec(Case& c, const LoadsSpec& spec);

}  // namespace seaway::build
