// The case's `damping` section (build/roll_damping_section.h): its keys, its parser and its
// builder, in one place.

#include "seaway/build/roll_damping_section.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../case/case_sections.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway/geometry/hydrostatics.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway/hydro/rao.h"
#include "seaway/hydro/wamit.h"
#include "seaway/system/model.h"

namespace seaway::build {
namespace {

class RollDampingSection : public SectionEntry {
 public:
  RollDampingSpec spec;
};

std::vector<CaseMap> rollDampingMaps() {
  const std::optional<Quantity> none;
  const Quantity len = Quantity::kLength;
  return {
      {"damping", {{"roll", none, "viscous roll damping (a map)", "none"}}},
      {"damping.roll",
       {{"linear", none, "B1 in N m s, or a fraction of critical (0.05 critical)", "0"},
        {"quadratic", none, "B2 in N m s2", "0"},
        {"cubic", none, "B3 in N m s3", "0"},
        {"ikeda", none, "true, or the map of Ikeda's estimate", "false"}}},
      {"damping.roll.ikeda",
       {{"method", none, "simplified or original", "simplified"},
        {"amplitude", Quantity::kAngle, "the roll amplitude it is linearised at", "10 deg"},
        {"frequency", Quantity::kAngularRate, "the roll frequency it is linearised at",
         "the natural roll frequency"},
        {"bilge_keel_length", len, "of each bilge keel", "0"},
        {"bilge_keel_breadth", len, "of each bilge keel", "0"},
        {"bilge_radius", len, "of the sections (method: original)", "Ikeda's estimate"}}},
  };
}

std::shared_ptr<const SectionEntry> parseRollDamping(const casefile::YamlReader& r) {
  r.requireMap();
  r.allowKeys(caseMapKeyNames("damping"));
  auto section = std::make_shared<RollDampingSection>();
  section->key = r.path();
  section->line = r.line();
  if (!r.has("roll"))
    return section;
  const casefile::YamlReader roll = r["roll"];
  roll.allowKeys(caseMapKeyNames("damping.roll"));
  RollDampingSpec& d = section->spec;
  if (roll.has("linear")) {
    const casefile::YamlReader lin = roll["linear"];
    const std::string t = lin.text();
    const auto pos = t.find("critical");
    if (pos != std::string::npos) {
      d.linearCriticalFraction =
          casefile::YamlReader(YAML::Node(t.substr(0, pos)), lin.path(),
                               std::make_shared<const std::string>(lin.file()))
              .nonNegative(Quantity::kDimensionless);
    } else {
      d.linear = lin.nonNegative(Quantity::kDimensionless);
    }
  }
  if (roll.has("quadratic"))
    d.quadratic = roll["quadratic"].nonNegative(Quantity::kDimensionless);
  if (roll.has("cubic"))
    d.cubic = roll["cubic"].nonNegative(Quantity::kDimensionless);
  if (auto ik = roll.optional("ikeda")) {
    d.ikeda = true;
    if (ik->isScalar()) {
      d.ikeda = ik->boolean();
    } else {
      ik->allowKeys(caseMapKeyNames("damping.roll.ikeda"));
      if (ik->has("method"))
        d.ikedaOriginal = (*ik)["method"].choice({"simplified", "original"}) == 1;
      if (ik->has("bilge_radius"))
        d.bilgeRadius = (*ik)["bilge_radius"].nonNegative(Quantity::kLength);
      d.ikedaRollAmplitude = ik->quantityOr("amplitude", Quantity::kAngle, d.ikedaRollAmplitude);
      if (ik->has("frequency"))
        d.ikedaFrequency = (*ik)["frequency"].positive(Quantity::kAngularRate);
      if (ik->has("bilge_keel_length")) {
        d.bilgeKeelLength = (*ik)["bilge_keel_length"].nonNegative(Quantity::kLength);
      }
      if (ik->has("bilge_keel_breadth")) {
        d.bilgeKeelBreadth = (*ik)["bilge_keel_breadth"].nonNegative(Quantity::kLength);
      }
    }
  }
  return section;
}

// Ikeda's estimate of a setup at (phi_a, omega), its wave component from the coefficients when
// the original method has them.
forces::IkedaResult estimate(const IkedaSetup& setup, const hydro::CoefficientDatabase* db,
                             double amplitude, double omega) {
  forces::IkedaOriginalInput in = setup.input;
  in.ship.rollAmplitude = amplitude;
  in.ship.omega = omega;
  if (!setup.original)
    return forces::ikedaRollDamping(in.ship);
  if (db)
    in.waveDamping = hydro::interpolateDamping(*db, omega)(kRoll, kRoll);
  return forces::ikedaOriginal(in);
}

double counted(const IkedaSetup& setup, const forces::IkedaResult& r) {
  return (r.total - (setup.waveFromRadiation ? r.wave : 0.0)) * r.scale;
}

// The particulars and sections Ikeda's estimate takes, of the hull at the case's draft with the
// equilibrium's heel and trim.
IkedaSetup ikedaSetup(const Case& c, const RollDampingSpec& rd, const BuiltModel& built) {
  const system::Model& m = *built.model;
  const double zBase = m.hull.bounds().min.z();
  const double draft = caseMass(c, m.hull).draft;
  const Vec6& x = built.equilibrium;
  geometry::HydrostaticsOptions hopt;
  hopt.rho = m.rho;
  hopt.g = m.g;
  const auto h = geometry::hydrostatics(m.hull, {draft, x[kRoll], x[kPitch]}, hopt);
  IkedaSetup setup;
  forces::IkedaInput& in = setup.input.ship;
  in.lpp = h.wettedLength;
  in.beam = h.wettedBeam;
  in.draft = h.wettedDepth;
  in.cb = h.cb;
  in.cm = h.cm;
  in.og = in.draft - (m.body.cog.z() - zBase);
  in.omega = rd.ikedaFrequency > 0.0 ? rd.ikedaFrequency
                                     : 2.0 * kPi / std::max(built.naturalPeriods[1], 1e-6);
  in.speed = m.speed;
  in.bilgeKeelLength = rd.bilgeKeelLength;
  in.bilgeKeelBreadth = rd.bilgeKeelBreadth;
  in.rho = m.rho;
  in.g = m.g;
  in.volume = h.volume;
  in.rollAmplitude = rd.ikedaRollAmplitude;
  setup.original = rd.ikedaOriginal;
  setup.waveFromRadiation = built.coefficients != nullptr;
  setup.input.wettedArea = h.wettedArea;
  setup.input.bilgeRadius = rd.bilgeRadius;
  setup.input.bilgeKeelX = h.lcb;
  if (setup.original) {
    // Sections of the wetted hull at the equilibrium, in earth-aligned axes (z = 0 the
    // waterline), at 41 stations between the ends.
    const Mat3 R = rotationEB(x[kRoll], x[kPitch], 0.0);
    geometry::Mesh wet = hydro::clipBelowWaterplane(m.hull, Vec3(0, 0, x[kHeave]), R);
    wet.transform(R, Vec3(0, 0, x[kHeave]));
    const geometry::BoundingBox wb = wet.bounds();
    constexpr int kStations = 41;
    for (int i = 0; i < kStations; ++i) {
      const double xs = wb.min.x() + (wb.max.x() - wb.min.x()) * (i + 0.5) / kStations;
      const geometry::SectionShape sh = geometry::sectionShape(wet, xs);
      setup.input.sections.push_back({sh.x, sh.beam, sh.draft, sh.area});
    }
  }
  return setup;
}

// The case's linear (or fraction of critical, with the mass matrix), quadratic and cubic terms,
// plus Ikeda's estimate from the form at the equilibrium, split by component into B1 and B2 at
// the case's amplitude and frequency (forces::componentSplit).
void buildRollDamping(const RollDampingSpec& rd, const Case& c, BuiltModel& built) {
  double b1 = rd.linear;
  if (rd.linearCriticalFraction) {
    const double i44 = built.massMatrix(kRoll, kRoll);
    b1 += 2.0 * *rd.linearCriticalFraction * std::sqrt(i44 * built.restoring(kRoll, kRoll));
  }
  double b2 = rd.quadratic;
  const double caseB1 = b1, caseB2 = b2;
  std::optional<IkedaSetup> setup;
  forces::IkedaResult est;
  double ikedaB44 = 0.0;
  if (rd.ikeda) {
    setup = ikedaSetup(c, rd, built);
    const forces::IkedaInput& in = setup->input.ship;
    est = estimate(*setup, built.coefficients.get(), in.rollAmplitude, in.omega);
    built.warnings.insert(built.warnings.end(), est.warnings.begin(), est.warnings.end());
    const auto lq =
        forces::componentSplit(est, in.omega, in.rollAmplitude, !setup->waveFromRadiation);
    b1 += lq.b1;
    b2 += lq.b2;
    ikedaB44 = counted(*setup, est);
  }
  if (b1 == 0.0 && b2 == 0.0 && rd.cubic == 0.0)
    return;
  auto model = std::make_unique<CaseRollDamping>(b1, b2, rd.cubic);
  model->caseB1 = caseB1;
  model->caseB2 = caseB2;
  model->ikeda = setup;
  model->ikedaB44 = ikedaB44;
  model->ikedaEstimate = est;
  built.model->add(std::move(model));
}

}  // namespace

const SectionBuilder& rollDampingSection() {
  static const SectionType type{"damping", "viscous roll damping (a map)", rollDampingMaps(),
                                parseRollDamping};
  static const SectionBuilder builder{
      &type, [](const SectionEntry& entry, const Case& c, BuiltModel& built) {
        buildRollDamping(static_cast<const RollDampingSection&>(entry).spec, c, built);
      }};
  return builder;
}

RollDampingSpec rollDampingSpec(const Case& c) {
  const auto* s = findSection<RollDampingSection>(c);
  return s ? s->spec : RollDampingSpec{};
}

void setRollDampingSpec(Case& c, const RollDampingSpec& spec) {
  auto section = std::make_shared<RollDampingSection>();
  section->key = rollDampingSection().type->key;
  section->spec = spec;
  if (const auto* old = findSection<RollDampingSection>(c))
    section->line = old->line;
  placeSection(c, section);
}

const CaseRollDamping* rollDamping(const system::Model& m) {
  for (const system::ModelSlot& slot : m.forces)
    if (const auto* d = dynamic_cast<const CaseRollDamping*>(slot.model.get()))
      return d;
  return nullptr;
}

forces::IkedaResult ikedaEstimate(const BuiltModel& built, double amplitude, double omega) {
  const CaseRollDamping* rd = rollDamping(*built.model);
  if (!rd || !rd->ikeda)
    throw InputError("the case has no Ikeda estimate (damping.roll.ikeda)", "", 0,
                     "damping.roll.ikeda");
  return estimate(*rd->ikeda, built.coefficients.get(), amplitude, omega);
}

double equivalentRollDamping(const BuiltModel& built, double omega, double amplitude) {
  const CaseRollDamping* rd = rollDamping(*built.model);
  if (!rd)
    return 0.0;
  double b =
      forces::equivalentLinearRollDamping(rd->caseB1, rd->caseB2, rd->b3(), amplitude, omega);
  if (rd->ikeda) {
    b += counted(*rd->ikeda,
                 estimate(*rd->ikeda, built.coefficients.get(), std::max(amplitude, 1e-6), omega));
  }
  return b;
}

}  // namespace seaway::build
