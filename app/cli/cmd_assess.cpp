// seaway assess: operability of a ship over a wave scatter diagram, speeds and headings, in
// the frequency domain (limiting significant wave heights per criterion and the share of the
// year operable).

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <utility>
#include <vector>

#include "command.h"
#include "seaway/analysis/operability.h"
#include "seaway/atomic_file.h"
#include "seaway/error.h"
#include "seaway/frames.h"
#include "seaway/json.h"
#ifdef SEAWAY_HAVE_RENDER
#include "seaway/render/plot.h"
#include "seaway/render/renderer.h"
#endif

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway assess ASSESSMENT.yaml [--out DIR] [--polar [--backend B]]\n"
    "       seaway assess ASSESSMENT.yaml --time [--jobs N] [--out DIR] [--quiet]\n"
    "\n"
    "Operability in the frequency domain. An assessment file:\n"
    "  case: s175.yaml                  # the ship and its sea's spectrum shape (relative)\n"
    "  # or variants to compare:  cases: {bare: s175.yaml, tank: s175_tank.yaml}\n"
    "  scatter: scatter.csv             # Hs x Tz probabilities (rows hs_m, columns tz_s)\n"
    "  speeds: [0 kn, 10 kn]\n"
    "  headings: {from: 0 deg, to: 180 deg, count: 7}   # or a list; relative to the ship\n"
    "  points: {bridge: [-60 m, 0 m, 20 m]}             # optional, body frame\n"
    "  criteria:                        # RMS limits in the channel's unit (seaway spectral)\n"
    "    roll_deg: 4\n"
    "    bridge_vertical_acceleration_m_s2: 1.0\n"
    "    bridge_msi_pct: 10              # motion sickness incidence in 2 h (O'Hanlon-McCauley)\n"
    "    bridge_msdv: {limit: 30, hours: 2}   # ISO 2631-1 dose value, m/s^1.5\n"
    "    bridge_mii_per_min: {limit: 1, tipping: 0.25}  # interruptions (Graham) a minute;\n"
    "                                   # tipping: half the stance over the height of the\n"
    "                                   # person's centre of gravity, l / h\n"
    "For every speed, heading and Tz of the diagram, the responses in a 1 m sea (the spectrum's\n"
    "peak period from Tz through its own moments) give each criterion's limiting Hs (motions\n"
    "linear in the wave height: limit / RMS for an RMS limit). Writes DIR/limiting_hs.csv\n"
    "(speed, heading, Tz, limiting Hs per criterion and overall) and DIR/operability.csv\n"
    "(speed, heading, percent of the diagram's probability operable per criterion and by all\n"
    "of them), each with a first column variant when there are several, and DIR/report.md and\n"
    "report.json: the criteria, the overall operable share per speed and heading of each\n"
    "variant and its gain over the first, each criterion's mean share. --polar also draws\n"
    "DIR/polar_tz<T>s.png per Tz: the overall limiting Hs, speed radial and heading angular,\n"
    "the variants side by side (seaway plot --polar draws others).\n"
    "--time checks the conditions that matter in the time domain (the nonlinear simulation,\n"
    "what the linear method cannot see: fins, control laws, large motions):\n"
    "  conditions: [{speed: 10 kn, heading: 90 deg, hs: 4 m, tz: 9 s}]\n"
    "  seeds: 4           duration: 1800 s (after)  transient: 100 s\n"
    "each variant's case runs seeds times per condition (on --jobs threads, progress on\n"
    "stderr), the criteria over the records pooled, the frequency domain's value beside where\n"
    "it can take the variant -> DIR/conditions.csv and conditions.md; each run's records are\n"
    "kept in DIR/runs, so a killed assessment run again goes on where it stopped.\n";

// One variant's cases.
struct VariantResult {
  std::string name;
  std::vector<analysis::OperabilityCase> cases;
};

const double kKnot = 1852.0 / 3600.0;

std::string criterionModel(const analysis::Criterion& c) {
  switch (c.kind) {
    case analysis::CriterionKind::kRms:
      return "RMS of " + c.channel;
    case analysis::CriterionKind::kMsi:
      return "motion sickness incidence in 2 h, O'Hanlon-McCauley (" + c.channel + "), %";
    case analysis::CriterionKind::kMsdv: {
      std::ostringstream o;
      o << "motion sickness dose value, ISO 2631-1 (" << c.channel << ") over " << c.hours
        << " h, m/s^1.5";
      return o.str();
    }
    case analysis::CriterionKind::kMii: {
      std::ostringstream o;
      o << "tipping interruptions a minute, Graham (" << c.channel << "), l/h " << c.tipping;
      return o.str();
    }
  }
  return c.channel;
}

// The report: the criteria, then one table of the overall operable share per speed and
// heading for each variant and its gain over the first, then each criterion's share per
// variant (the mean over the speed-heading cases, each counted once).
void writeReport(const std::filesystem::path& dir, const analysis::Assessment& a,
                 const std::vector<VariantResult>& results) {
  std::ostringstream md, js;
  md << std::setprecision(4);
  js << std::setprecision(10);
  md << "# Operability: " << std::filesystem::path(a.path).filename().string() << "\n\n"
     << "Frequency domain (seaway assess): for each speed, heading and zero-crossing period the "
        "limiting significant wave height of each criterion (motions linear in the wave "
        "height), and the share of the scatter diagram's probability at or below it.\n\n"
     << "Scatter diagram: `" << a.scatter.path << "` (" << a.scatter.hs.size() << " Hs x "
     << a.scatter.tz.size() << " Tz classes)";
  for (const std::string& note : a.scatter.notes)
    md << (note.empty() ? "" : "\n> " + note);
  md << "\n\n| criterion | model | limit |\n|---|---|---|\n";
  for (const auto& c : a.criteria)
    md << "| " << c.name << " | " << criterionModel(c) << " | " << c.limit << " |\n";
  md << "\n## Operable, all criteria together (% of the diagram's probability)\n\n"
     << "| speed (kn) | heading (deg) |";
  for (const auto& v : results)
    md << " " << v.name << " |";
  for (std::size_t k = 1; k < results.size(); ++k)
    md << " " << results[k].name << " - " << results[0].name << " |";
  md << "\n|---|---|";
  for (std::size_t k = 0; k < 2 * results.size() - 1; ++k)
    md << "---|";
  md << "\n";
  const std::size_t n = results.front().cases.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& c0 = results[0].cases[i];
    md << "| " << c0.speed / kKnot << " | " << rad2deg(c0.heading) << " |";
    for (const auto& v : results)
      md << " " << 100.0 * v.cases[i].overall << " |";
    for (std::size_t k = 1; k < results.size(); ++k)
      md << " " << std::showpos << 100.0 * (results[k].cases[i].overall - c0.overall)
         << std::noshowpos << " |";
    md << "\n";
  }
  auto mean = [&](const VariantResult& v, long criterion) {
    double sum = 0.0;
    for (const auto& c : v.cases)
      sum += criterion < 0 ? c.overall : c.operable[static_cast<std::size_t>(criterion)];
    return 100.0 * sum / static_cast<double>(v.cases.size());
  };
  md << "\n## Mean over the speeds and headings (each case once)\n\n| variant |";
  for (const auto& c : a.criteria)
    md << " " << c.name << " |";
  md << " all |\n|---|";
  for (std::size_t k = 0; k <= a.criteria.size(); ++k)
    md << "---|";
  md << "\n";
  for (const auto& v : results) {
    md << "| " << v.name << " |";
    for (std::size_t k = 0; k < a.criteria.size(); ++k)
      md << " " << mean(v, static_cast<long>(k)) << " |";
    md << " " << mean(v, -1) << " |\n";
  }
  // JSON: the same numbers.
  js << "{\"assessment\": " << jsonString(a.path) << ", \"scatter\": " << jsonString(a.scatter.path)
     << ", \"criteria\": [";
  for (std::size_t k = 0; k < a.criteria.size(); ++k) {
    const auto& c = a.criteria[k];
    js << (k ? ", " : "") << "{\"name\": " << jsonString(c.name)
       << ", \"model\": " << jsonString(criterionModel(c)) << ", \"limit\": " << jsonNumber(c.limit)
       << "}";
  }
  js << "], \"variants\": [";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& v = results[k];
    js << (k ? ", " : "") << "{\"name\": " << jsonString(v.name)
       << ", \"mean_overall_pct\": " << jsonNumber(mean(v, -1)) << ", \"cases\": [";
    for (std::size_t i = 0; i < v.cases.size(); ++i) {
      const auto& c = v.cases[i];
      js << (i ? ", " : "") << "{\"speed_kn\": " << jsonNumber(c.speed / kKnot)
         << ", \"heading_deg\": " << jsonNumber(rad2deg(c.heading))
         << ", \"overall_pct\": " << jsonNumber(100.0 * c.overall) << ", \"operable_pct\": {";
      for (std::size_t q = 0; q < a.criteria.size(); ++q)
        js << (q ? ", " : "") << jsonString(a.criteria[q].name) << ": "
           << jsonNumber(100.0 * c.operable[q]);
      js << "}}";
    }
    js << "]}";
  }
  js << "]}\n";
  for (const auto& [name, text] :
       {std::pair<const char*, std::string>{"report.md", md.str()}, {"report.json", js.str()}}) {
    AtomicFile out(dir / name);
    out.stream() << text;
    out.commit();
  }
}

// The time domain's check of the conditions: conditions.csv (each criterion's time-domain and
// frequency-domain value, operable or not) and conditions.md.
int runTimeDomain(const analysis::Assessment& a, const std::filesystem::path& dir, int jobs,
                  bool quiet, const std::vector<std::filesystem::path>& inputs) {
  for (const char* name : {"conditions.csv", "conditions.md"})
    refuseOverwritingInput(dir / name, inputs, "--out");
  std::filesystem::create_directories(dir);
  auto progress = [&](int done, int total, double seconds) {
    if (quiet)
      return;
    std::cerr << "\r  runs " << done << " of " << total << ", " << std::lround(seconds) << " s";
    if (done < total)
      std::cerr << ", about " << std::lround(seconds / done * (total - done)) << " s left   ";
    else
      std::cerr << "                    \n";
    std::cerr.flush();
  };
  const auto results = analysis::timeDomainConditions(a, dir.string(), jobs, progress);
  {
    AtomicFile out(dir / "conditions.csv");
    auto& o = out.stream();
    o << "variant,speed_kn,heading_deg,hs_m,tz_s";
    for (const auto& c : a.criteria)
      o << "," << c.name << "_td," << c.name << "_fd";
    o << ",operable,stop\n" << std::setprecision(6);
    for (const auto& r : results) {
      o << r.variant << "," << r.condition.speed / kKnot << "," << rad2deg(r.condition.heading)
        << "," << r.condition.hs << "," << r.condition.tz;
      for (std::size_t k = 0; k < a.criteria.size(); ++k)
        o << "," << r.timeDomain[k] << "," << r.frequencyDomain[k];
      o << "," << (r.operable ? "yes" : "no") << "," << r.stop << "\n";
    }
    out.commit();
  }
  std::ostringstream md;
  md << std::setprecision(4)
     << "# Time-domain check: " << std::filesystem::path(a.path).filename().string() << "\n\n"
     << a.seeds << " seeds of " << a.duration << " s after " << a.transient
     << " s per condition (the nonlinear simulation of each variant's case); each criterion's "
        "value over the seeds pooled, the frequency domain's at the same sea state beside it "
        "(- where it cannot take the variant).\n\n| variant | speed (kn) | heading (deg) | Hs (m) "
        "| Tz (s) |";
  for (const auto& c : a.criteria)
    md << " " << c.name << " (limit " << c.limit << ") |";
  md << " operable |\n|---|---|---|---|---|";
  for (std::size_t k = 0; k <= a.criteria.size(); ++k)
    md << "---|";
  md << "\n";
  for (const auto& r : results) {
    md << "| " << r.variant << " | " << r.condition.speed / kKnot << " | "
       << rad2deg(r.condition.heading) << " | " << r.condition.hs << " | " << r.condition.tz
       << " |";
    for (std::size_t k = 0; k < a.criteria.size(); ++k) {
      md << " " << r.timeDomain[k] << " (FD ";
      if (std::isnan(r.frequencyDomain[k]))
        md << "-";
      else
        md << r.frequencyDomain[k];
      md << ") |";
    }
    md << " " << (r.operable ? "yes" : "no") << (r.stop == "completed" ? "" : ", " + r.stop)
       << " |\n";
  }
  for (const auto& r : results) {
    if (!r.frequencyDomainWhy.empty()) {
      md << "\nNo frequency domain for " << r.variant << ": " << r.frequencyDomainWhy << "\n";
      break;
    }
  }
  {
    AtomicFile out(dir / "conditions.md");
    out.stream() << md.str();
    out.commit();
  }
  int ran = 0;
  for (const auto& r : results)
    ran += r.runsDone;
  std::cout << "seaway assess --time: " << results.size() << " conditions, " << ran
            << " runs made (the others read back from " << (dir / "runs").string() << ") -> "
            << (dir / "conditions.md").string() << "\n";
  return 0;
}

int runAssess(Args& args) {
  const std::string path = args.positional(0, "assessment file");
  const auto outOpt = args.value("out");
  const bool time = args.flag("time");
  const int jobs = args.integer("jobs", 1, 1, 1024);
  const bool quiet = args.flag("quiet");
#ifdef SEAWAY_HAVE_RENDER
  const bool polar = args.flag("polar");
  const render::Backend backend = render::parseBackend(args.valueOr("backend", "auto"));
#endif
  args.finish();
  const analysis::Assessment a = analysis::loadAssessment(path);
  const std::filesystem::path dir =
      outOpt ? std::filesystem::path(*outOpt)
             : std::filesystem::path("out") / std::filesystem::path(path).stem();
  std::vector<std::filesystem::path> inputs{path, a.scatter.path};
  for (const auto& v : a.variants)
    inputs.push_back(v.ship.path);
  if (time)
    return runTimeDomain(a, dir, jobs, quiet, inputs);
  if (a.scatter.hs.empty())
    throw InputError(
        "the frequency domain's assessment needs scatter:, speeds: and headings: "
        "(this file has conditions only: seaway assess --time)",
        path, 0, "scatter");
  for (const char* name : {"operability.csv", "limiting_hs.csv", "report.md", "report.json"})
    refuseOverwritingInput(dir / name, inputs, "--out");
  std::vector<VariantResult> results;
  for (const auto& v : a.variants) {
    results.push_back({v.name, analysis::operability(v.ship, a.scatter, a.speeds, a.headings,
                                                     a.points, a.criteria, a.frequencies)});
  }
  std::filesystem::create_directories(dir);
  // A variant column only when there are several (one ship's tables as before).
  const bool named = results.size() > 1;
  {
    AtomicFile out(dir / "limiting_hs.csv");
    auto& o = out.stream();
    o << (named ? "variant," : "") << "speed_kn,heading_deg,tz_s";
    for (const auto& c : a.criteria)
      o << "," << c.name << "_hs_m";
    o << ",overall_hs_m\n" << std::setprecision(6);
    for (const auto& v : results) {
      for (const auto& oc : v.cases) {
        for (std::size_t j = 0; j < a.scatter.tz.size(); ++j) {
          o << (named ? v.name + "," : "") << oc.speed / kKnot << "," << rad2deg(oc.heading) << ","
            << a.scatter.tz[j];
          double overall = HUGE_VAL;
          for (const double h : oc.limitingHs[j]) {
            o << "," << h;
            overall = std::min(overall, h);
          }
          o << "," << overall << "\n";
        }
      }
    }
    out.commit();
  }
  {
    AtomicFile out(dir / "operability.csv");
    auto& o = out.stream();
    o << (named ? "variant," : "") << "speed_kn,heading_deg";
    for (const auto& c : a.criteria)
      o << "," << c.name << "_pct";
    o << ",overall_pct\n" << std::setprecision(6);
    for (const auto& v : results) {
      for (const auto& oc : v.cases) {
        o << (named ? v.name + "," : "") << oc.speed / kKnot << "," << rad2deg(oc.heading);
        for (const double f : oc.operable)
          o << "," << 100.0 * f;
        o << "," << 100.0 * oc.overall << "\n";
      }
    }
    out.commit();
  }
  writeReport(dir, a, results);
#ifdef SEAWAY_HAVE_RENDER
  // Polar diagrams of the overall limiting height, one picture per Tz, the variants side by
  // side on one scale.
  if (polar) {
    // The scale's top: the top of the diagram's highest Hs class (above it the ship is
    // operable in every sea state of the diagram).
    const double top = a.scatter.top();
    for (std::size_t j = 0; j < a.scatter.tz.size(); ++j) {
      std::vector<render::PolarPanel> panels;
      for (const auto& v : results) {
        render::PolarPanel p;
        p.title = v.name;
        for (const double s : a.speeds)
          p.speeds.push_back(s / kKnot);
        for (const double h : a.headings)
          p.headingsDeg.push_back(rad2deg(h));
        p.values.assign(a.speeds.size(), std::vector<double>(a.headings.size()));
        for (std::size_t i = 0; i < v.cases.size(); ++i) {
          double overall = HUGE_VAL;
          for (const double h : v.cases[i].limitingHs[j])
            overall = std::min(overall, h);
          p.values[i / a.headings.size()][i % a.headings.size()] = overall;
        }
        panels.push_back(std::move(p));
      }
      render::PolarOptions options;
      options.backend = backend;
      options.max = top;
      options.scalarTitle = "limiting Hs (m)";
      std::ostringstream title, file;
      title << "limiting Hs, all criteria, Tz " << a.scatter.tz[j] << " s";
      options.title = title.str();
      options.width = std::min(16384, 800 * static_cast<int>(panels.size()) + 200);
      file << "polar_tz" << a.scatter.tz[j] << "s.png";
      refuseOverwritingInput(dir / file.str(), inputs, "--out");
      render::polarToPng(panels, (dir / file.str()).string(), options);
    }
  }
#endif
  for (const auto& v : results) {
    double worst = 1.0;
    for (const auto& oc : v.cases)
      worst = std::min(worst, oc.overall);
    std::cout << "seaway assess: " << v.name << ": " << v.cases.size() << " speed-heading cases x "
              << a.scatter.tz.size() << " periods; operable " << std::setprecision(4)
              << 100.0 * worst << " % in the worst\n";
  }
  std::cout << "  -> " << (dir / "report.md").string() << ", operability.csv, limiting_hs.csv\n";
  return 0;
}

}  // namespace

SEAWAY_COMMAND(Command{"assess", "operability over a scatter diagram (frequency domain)", kHelp,
                       runAssess});

}  // namespace seaway::cli
