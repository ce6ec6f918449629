// The case's `propulsion` section (build/propulsion_section.h): its keys, its parser and its
// builder, in one place.

#include "seaway/build/propulsion_section.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../case/case_sections.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway/forces/propulsion.h"
#include "seaway/geometry/hydrostatics.h"
#include "seaway/system/model.h"

namespace seaway::build {
namespace {

class PropulsionSection : public SectionEntry {
 public:
  ResistanceSpec resistance;
  ThrustSpec thrust;
  void build(system::Model& m, const Vec6& equilibrium) const;
};

std::vector<CaseMap> propulsionMaps() {
  const std::optional<Quantity> none;
  const Quantity fraction = Quantity::kDimensionless;
  return {
      {"propulsion",
       {{"resistance", none, "the calm-water resistance (a map)", "none"},
        {"thrust", none, "the propeller's thrust (a map)", "none"}}},
      {"propulsion.resistance",
       {{"model", none, "ittc57 or table", "required"},
        {"form_factor", fraction, "k of (1 + k) C_F (ittc57)", "0"},
        {"residual", fraction, "C_R, the residual resistance coefficient (ittc57)", "0"},
        {"wetted_area", Quantity::kArea, "S (ittc57)", "the hull's at equilibrium"},
        {"length", Quantity::kLength, "of the Reynolds number (ittc57)",
         "the waterline's at equilibrium"},
        {"viscosity", none, "kinematic, m2/s (ittc57)", "1.188e-6"},
        {"speeds", Quantity::kSpeed, "ascending (table)", "required with table"},
        {"forces", Quantity::kForce, "the resistance at each speed (table)",
         "required with table"}}},
      {"propulsion.thrust",
       {{"model", none, "constant or open-water", "required"},
        {"value", Quantity::kForce, "the thrust (constant)", "balances the resistance"},
        {"thrust_deduction", fraction, "t: the hull sees (1 - t) T", "0"},
        {"wake", fraction, "w: the propeller sees u (1 - w)", "0"},
        {"diameter", Quantity::kLength, "of the propeller (open-water)", "required"},
        {"kt", fraction, "K_T(J) polynomial coefficients [k0, k1, ...] (open-water)",
         "0.45, -0.35, -0.1"},
        {"rate", Quantity::kAngularRate, "the propeller's revolutions (open-water)",
         "holds ship.speed"}}},
  };
}

std::shared_ptr<const SectionEntry> parsePropulsion(const casefile::YamlReader& r) {
  r.requireMap();
  r.allowKeys(caseMapKeyNames("propulsion"));
  auto section = std::make_shared<PropulsionSection>();
  PropulsionSection& a = *section;
  a.key = r.path();
  a.line = r.line();
  if (auto res = r.optional("resistance")) {
    res->allowKeys(caseMapKeyNames("propulsion.resistance"));
    ResistanceSpec& s = a.resistance;
    s.kind = (*res)["model"].choice({"ittc57", "table"}) == 0 ? ResistanceKind::kIttc57
                                                              : ResistanceKind::kTable;
    if (res->has("form_factor"))
      s.formFactor = (*res)["form_factor"].nonNegative(Quantity::kDimensionless);
    if (res->has("residual"))
      s.residualCoefficient = (*res)["residual"].nonNegative(Quantity::kDimensionless);
    if (res->has("wetted_area"))
      s.wettedArea = (*res)["wetted_area"].positive(Quantity::kArea);
    if (res->has("length"))
      s.length = (*res)["length"].positive(Quantity::kLength);
    if (res->has("viscosity"))
      s.viscosity = (*res)["viscosity"].positive(Quantity::kDimensionless);
    if (s.kind == ResistanceKind::kTable) {
      const casefile::YamlReader sp = (*res)["speeds"];
      const casefile::YamlReader fo = (*res)["forces"];
      if (!sp.isSequence() || sp.size() < 2 || !fo.isSequence() || fo.size() != sp.size())
        throw res->error("a resistance table needs speeds and forces lists of equal length >= 2");
      for (std::size_t i = 0; i < sp.size(); ++i) {
        s.speeds.push_back(sp.at(i).nonNegative(Quantity::kSpeed));
        s.forces.push_back(fo.at(i).nonNegative(Quantity::kForce));
        if (i > 0 && !(s.speeds[i] > s.speeds[i - 1]))
          throw sp.at(i).error("speeds must be ascending");
      }
    }
  }
  if (auto th = r.optional("thrust")) {
    th->allowKeys(caseMapKeyNames("propulsion.thrust"));
    ThrustSpec& t = a.thrust;
    t.kind = (*th)["model"].choice({"constant", "open-water"}) == 0 ? ThrustKind::kConstant
                                                                    : ThrustKind::kOpenWater;
    if (th->has("value"))
      t.thrust = (*th)["value"].nonNegative(Quantity::kForce);
    for (const char* key : {"thrust_deduction", "wake"}) {
      if (!th->has(key))
        continue;
      const double v = (*th)[key].nonNegative(Quantity::kDimensionless);
      if (v >= 1.0)
        throw(*th)[key].error("a fraction below 1 is needed");
      (std::string(key) == "wake" ? t.wake : t.thrustDeduction) = v;
    }
    if (t.kind == ThrustKind::kOpenWater) {
      t.diameter = (*th)["diameter"].positive(Quantity::kLength);
      if (th->has("kt")) {
        const casefile::YamlReader k = (*th)["kt"];
        if (!k.isSequence() || k.size() < 1)
          throw k.error("expected a list of K_T polynomial coefficients [k0, k1, ...]");
        t.ktCoefficients.clear();
        for (std::size_t i = 0; i < k.size(); ++i)
          t.ktCoefficients.push_back(k.at(i).quantity(Quantity::kDimensionless));
      }
      if (th->has("rate"))
        t.rate = (*th)["rate"].positive(Quantity::kAngularRate);
    } else {
      for (const char* key : {"diameter", "kt", "rate"}) {
        if (th->has(key))
          throw(*th)[key].error("read only with model: open-water");
      }
    }
  }
  return section;
}

void PropulsionSection::build(system::Model& m, const Vec6& equilibrium) const {
  if (resistance.kind == ResistanceKind::kNone && thrust.kind == ThrustKind::kNone)
    return;
  // The wetted area and length of the hull at equilibrium by default.
  double area = 0.0, length = 0.0;
  if (!resistance.wettedArea || !resistance.length) {
    geometry::HydrostaticsOptions opt;
    opt.rho = m.rho;
    opt.g = m.g;
    const double draft = geometry::designDraft(m.hull) - equilibrium[kHeave];
    const auto h =
        geometry::hydrostatics(m.hull, {draft, equilibrium[kRoll], equilibrium[kPitch]}, opt);
    area = h.wettedArea;
    length = h.wettedLength;
  }
  m.add(
      std::make_unique<forces::PropulsionForce>(resistance, thrust, m.rho, area, length, m.speed));
}

}  // namespace

const SectionBuilder& propulsionSection() {
  static const SectionType type{"propulsion", "resistance and thrust (a map)", propulsionMaps(),
                                parsePropulsion};
  static const SectionBuilder builder{
      &type, [](const SectionEntry& entry, const Case& /*c*/, BuiltModel& built) {
        static_cast<const PropulsionSection&>(entry).build(*built.model, built.equilibrium);
      }};
  return builder;
}

}  // namespace seaway::build
