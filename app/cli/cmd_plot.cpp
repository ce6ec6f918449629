// seaway plot: time-history plots of run CSVs (time_s first) to a PNG, drawn off-screen.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "command.h"
#include "seaway/analysis/time_series_csv.h"
#include "seaway/atomic_file.h"
#include "seaway/error.h"
#include "seaway/render/plot.h"
#include "seaway/render/renderer.h"
#include "seaway/units.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway plot RUN.csv [RUN2.csv ...] --columns C1,C2,... --png FILE [options]\n"
    "       seaway plot SWEEP.csv --x KEY --y METRIC[,METRIC2] [--group KEY] --png FILE\n"
    "       seaway plot LIMITING_HS.csv [MORE.csv ...] --polar COLUMN[,COLUMN2] [--tz T]\n"
    "                   --png FILE\n"
    "\n"
    "Draws one panel per column, stacked, with time on the horizontal axis and each run a\n"
    "line of its own colour (dashed past eight runs), the legend right of the data. The CSVs\n"
    "are Seaway time series: a first line of column names, the first column time_s. Axis\n"
    "titles take their units from the names (roll_deg -> roll (deg)). A run without one of\n"
    "the columns is left out of that panel (a tank's channel in a run without the tank).\n"
    "With --x, the CSV is a sweep's table (seaway sweep): a panel per METRIC against the grid\n"
    "key KEY (its values' numbers; the unit goes to the axis title), one line per value of\n"
    "the --group key, points marked (the paper's Figure 3: --x waves.frequency\n"
    "--y max_abs_roll_deg --group devices.0.mass_fraction).\n"
    "With --polar, the CSVs are seaway assess's limiting_hs.csv (one per ship variant: with\n"
    "and without a stabiliser, or one with a variant column): a polar diagram per file (or\n"
    "variant) and COLUMN (overall_hs_m, or a\n"
    "criterion's NAME_hs_m) at the zero-crossing period --tz (needed when the table has\n"
    "several), speed radial, heading angular (180 deg at the top), side by side with one\n"
    "colour scale (--max its top; the top colour also stands for never limiting).\n"
    "\n"
    "options:\n"
    "  --columns LIST  the columns to plot, comma separated (roll_deg,pitch_deg,heave_m)\n"
    "  --png FILE      the picture to write\n"
    "  --labels LIST   legend labels of the runs, comma separated (default: the case name\n"
    "                  from the summary.json beside each timeseries.csv, else the file name)\n"
    "  --from T, --to T  only the rows in this time range\n"
    "  --x KEY, --y LIST, --group KEY  a sweep plot (see above)\n"
    "  --polar LIST, --tz T, --max H  a polar diagram of limiting heights (see above)\n"
    "  --title T       a title above the plot\n"
    "  --width W       picture width in pixels (default 1280)\n"
    "  --height H      picture height in pixels (default 300 per panel, at least 480)\n"
    "  --backend B     auto (default: glx with a DISPLAY, else egl, else osmesa), egl,\n"
    "                  osmesa, glx\n";

// Splits a comma-separated list, dropping empty items.
std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty())
      out.push_back(item);
  }
  return out;
}

// The case name in the summary.json beside a run's CSV (seaway run writes both), or "".
std::string caseNameBeside(const std::string& csv) {
  namespace fs = std::filesystem;
  std::ifstream in(fs::path(csv).parent_path() / "summary.json");
  std::string line;
  for (int i = 0; i < 8 && std::getline(in, line); ++i) {
    const auto key = line.find("\"case\": \"");
    if (key == std::string::npos)
      continue;
    const auto start = key + 9;
    const auto end = line.find('"', start);
    if (end != std::string::npos && line.find('\\', start) == std::string::npos)
      return line.substr(start, end - start);
  }
  return {};
}

// Legend labels: the runs' case names (from summary.json), else the file names; the folder
// name where two files share a name.
std::vector<std::string> defaultLabels(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  std::vector<std::string> stems;
  std::set<std::string> seen;
  bool clash = false;
  for (const std::string& p : paths) {
    const std::string name = caseNameBeside(p);
    stems.push_back(name.empty() ? fs::path(p).stem().string() : name);
    clash = clash || !seen.insert(stems.back()).second;
  }
  if (clash) {
    for (std::size_t i = 0; i < paths.size(); ++i) {
      const std::string folder = fs::path(paths[i]).parent_path().filename().string();
      if (!folder.empty())
        stems[i] = folder;
    }
  }
  return stems;
}

int runSweepPlot(Args& args, const std::string& xKey);
int runPolarPlot(Args& args, const std::string& columns);

int runPlot(Args& args) {
  if (const auto x = args.value("x"))
    return runSweepPlot(args, *x);
  if (const auto polar = args.value("polar"))
    return runPolarPlot(args, *polar);
  const std::vector<std::string> paths = args.positionals();
  const std::vector<std::string> columns = splitList(args.required("columns"));
  const double from = args.number("from", static_cast<int>(Quantity::kTime))
                          .value_or(-std::numeric_limits<double>::infinity());
  const double to = args.number("to", static_cast<int>(Quantity::kTime))
                        .value_or(std::numeric_limits<double>::infinity());
  const std::string png = args.required("png");
  const std::optional<std::string> labelsOpt = args.value("labels");
  render::PlotOptions options;
  options.title = args.valueOr("title", "");
  options.width = args.integer("width", 1280, 16, 16384);
  const int defaultHeight = std::max(480, 300 * static_cast<int>(columns.size()));
  options.height = args.integer("height", std::min(defaultHeight, 16384), 16, 16384);
  options.backend = render::parseBackend(args.valueOr("backend", "auto"));
  args.finish();
  if (paths.empty())
    throw InputError("no time series given (RUN.csv ...)");
  refuseOverwritingInput(png, {paths.begin(), paths.end()}, "--png");
  if (columns.empty())
    throw InputError("no columns given", "", 0, "--columns");
  const std::vector<std::string> labels = labelsOpt ? splitList(*labelsOpt) : defaultLabels(paths);
  if (labels.size() != paths.size()) {
    throw InputError("one label per time series: " + std::to_string(paths.size()) + " expected", "",
                     0, "--labels");
  }

  if (!(from < to))
    throw InputError("the time range is empty", "", 0, "--from");
  // The panels: one per column, one series per run that has the column.
  std::vector<render::PlotPanel> panels(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c)
    panels[c].yTitle = render::axisTitleFromColumn(columns[c]);
  std::string known;
  for (std::size_t r = 0; r < paths.size(); ++r) {
    const analysis::TimeSeriesTable table = analysis::readTimeSeriesCsv(paths[r]);
    for (const std::string& n : table.names)
      known += (known.empty() ? "" : ", ") + n;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      std::size_t k = 0;
      while (k < table.names.size() && table.names[k] != columns[c])
        ++k;
      if (k == table.names.size())
        continue;
      render::PlotSeries series{labels[r], {}, {}};
      for (std::size_t i = 0; i < table.columns.front().size(); ++i) {
        const double t = table.columns.front()[i];
        if (t >= from && t <= to) {
          series.t.push_back(t);
          series.y.push_back(table.columns[k][i]);
        }
      }
      if (series.t.empty())
        throw InputError("no rows between --from and --to", paths[r], 0, "--from");
      panels[c].series.push_back(std::move(series));
    }
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (panels[c].series.empty())
      throw InputError("no run has the column '" + columns[c] + "' (columns: " + known + ")", "", 0,
                       "--columns");
  }
  render::plotToPng(panels, png, options);
  std::cout << "wrote " << png << " (" << options.width << "x" << options.height << ", "
            << columns.size() << " panels, " << paths.size() << " runs)\n";
  return 0;
}

// A sweep's table: the header's names and each row's cells (grid values are quoted).
struct SweepTable {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
};

std::vector<std::string> csvCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (const char ch : line) {
    if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else if (ch != '\r') {
      cell += ch;
    }
  }
  cells.push_back(cell);
  return cells;
}

SweepTable readSweepTable(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot open the sweep table", path);
  SweepTable t;
  std::string line;
  if (!std::getline(in, line))
    throw InputError("the file is empty", path);
  t.names = csvCells(line);
  int lineNumber = 1;
  while (std::getline(in, line)) {
    ++lineNumber;
    if (line.empty() || line == "\r")
      continue;
    t.rows.push_back(csvCells(line));
    if (t.rows.back().size() != t.names.size())
      throw InputError("the row has " + std::to_string(t.rows.back().size()) + " cells for " +
                           std::to_string(t.names.size()) + " names",
                       path, lineNumber);
  }
  if (t.rows.empty())
    throw InputError("the sweep table has no rows", path);
  return t;
}

// The index of a table's column, or bad input naming the file, the option and the columns.
std::size_t tableColumn(const SweepTable& t, const std::string& name, const std::string& path,
                        const char* option) {
  const auto it = std::find(t.names.begin(), t.names.end(), name);
  if (it == t.names.end()) {
    std::string known;
    for (const std::string& n : t.names)
      known += (known.empty() ? "" : ", ") + n;
    throw InputError("no column '" + name + "' (columns: " + known + ")", path, 1, option);
  }
  return static_cast<std::size_t>(it - t.names.begin());
}

int runSweepPlot(Args& args, const std::string& xKey) {
  const std::vector<std::string> paths = args.positionals();
  const std::vector<std::string> metrics = splitList(args.required("y"));
  const std::optional<std::string> group = args.value("group");
  const std::string png = args.required("png");
  render::PlotOptions options;
  options.title = args.valueOr("title", "");
  options.width = args.integer("width", 1280, 16, 16384);
  options.height =
      args.integer("height", std::max(480, 360 * static_cast<int>(metrics.size())), 16, 16384);
  options.backend = render::parseBackend(args.valueOr("backend", "auto"));
  options.markers = true;
  args.finish();
  if (paths.size() != 1)
    throw InputError("a sweep plot takes one sweep table (sweep.csv)");
  refuseOverwritingInput(png, {paths[0]}, "--png");
  if (metrics.empty())
    throw InputError("no metric given", "", 0, "--y");
  const SweepTable t = readSweepTable(paths.front());
  auto columnOf = [&](const std::string& name, const char* option) {
    return tableColumn(t, name, paths.front(), option);
  };
  const std::size_t xc = columnOf(xKey, "--x");
  // The group's column (a plain index and a flag: GCC 12 warns of an optional<size_t> here).
  const bool grouped = group.has_value();
  const std::size_t gc = grouped ? columnOf(*group, "--group") : 0;
  // x: the number each value starts with; its unit becomes the axis title's.
  std::string unit;
  auto number = [&](const std::string& cell, int line, const char* option) {
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    if (end == cell.c_str() || !std::isfinite(v))
      throw InputError("'" + cell + "' is not a number", paths.front(), line, option);
    std::string rest(end);
    rest.erase(0, rest.find_first_not_of(' '));
    if (unit.empty())
      unit = rest;
    return v;
  };
  std::vector<std::string> groups;
  std::vector<std::vector<std::pair<double, std::vector<double>>>> points;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    const std::string key = grouped ? row[gc] : std::string();
    auto g = std::find(groups.begin(), groups.end(), key);
    if (g == groups.end()) {
      groups.push_back(key);
      points.emplace_back();
      g = groups.end() - 1;
    }
    const double x = number(row[xc], static_cast<int>(r) + 2, "--x");
    std::vector<double> ys;
    for (const std::string& m : metrics) {
      const std::string& cell = row[columnOf(m, "--y")];
      char* end = nullptr;
      const double y = std::strtod(cell.c_str(), &end);
      // An empty cell (a point that failed, a channel it lacks) is a gap: NaN, left out below.
      ys.push_back(end == cell.c_str() ? std::numeric_limits<double>::quiet_NaN() : y);
    }
    points[static_cast<std::size_t>(g - groups.begin())].emplace_back(x, ys);
  }
  std::vector<render::PlotPanel> panels(metrics.size());
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    panels[m].yTitle = render::axisTitleFromColumn(metrics[m]);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      auto sorted = points[g];
      std::stable_sort(sorted.begin(), sorted.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      render::PlotSeries series{grouped ? *group + " = " + groups[g] : metrics[m], {}, {}};
      for (const auto& [x, ys] : sorted) {
        if (std::isfinite(ys[m])) {
          series.t.push_back(x);
          series.y.push_back(ys[m]);
        }
      }
      if (!series.t.empty())
        panels[m].series.push_back(std::move(series));
    }
    if (panels[m].series.empty())
      throw InputError("the column '" + metrics[m] + "' has no values", paths.front(), 0, "--y");
  }
  options.xTitle = unit.empty() ? xKey : xKey + " (" + unit + ")";
  render::plotToPng(panels, png, options);
  std::cout << "wrote " << png << " (" << options.width << "x" << options.height << ", "
            << metrics.size() << " panels, " << groups.size() << " groups)\n";
  return 0;
}

// A number of a table's cell ("inf" for a criterion that never limits).
double cellNumber(const std::string& cell, const std::string& path, int line) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != cell.size() || std::isnan(v))
    throw InputError("not a number: '" + cell + "'", path, line);
  return v;
}

int runPolarPlot(Args& args, const std::string& columnList) {
  const std::vector<std::string> paths = args.positionals();
  const std::vector<std::string> columns = splitList(columnList);
  const std::string png = args.required("png");
  const auto tzOpt = args.number("tz", static_cast<int>(Quantity::kTime));
  const std::optional<std::string> labelsOpt = args.value("labels");
  render::PolarOptions options;
  options.title = args.valueOr("title", "");
  options.max = args.number("max", static_cast<int>(Quantity::kLength)).value_or(0.0);
  options.width = args.integer("width", 1600, 16, 16384);
  options.height = args.integer("height", 800, 16, 16384);
  options.backend = render::parseBackend(args.valueOr("backend", "auto"));
  args.finish();
  if (paths.empty())
    throw InputError("no limiting_hs.csv given (seaway assess writes it)");
  if (columns.empty())
    throw InputError("no column given", "", 0, "--polar");
  if (!(options.max >= 0.0 && std::isfinite(options.max)))
    throw InputError("must be a positive height", "", 0, "--max");
  refuseOverwritingInput(png, {paths.begin(), paths.end()}, "--png");
  const std::vector<std::string> labels = labelsOpt ? splitList(*labelsOpt) : defaultLabels(paths);
  if (labels.size() != paths.size())
    throw InputError("needs one label per file", "", 0, "--labels");
  std::vector<render::PolarPanel> panels;
  for (std::size_t f = 0; f < paths.size(); ++f) {
    const std::string& path = paths[f];
    const SweepTable t = readSweepTable(path);
    auto columnOf = [&](const std::string& name, const char* option) {
      return tableColumn(t, name, path, option);
    };
    const std::size_t sc = columnOf("speed_kn", "--polar"), hc = columnOf("heading_deg", "--polar"),
                      tc = columnOf("tz_s", "--polar");
    // The speeds, headings and Tz of the table, in their order of appearance, sorted.
    std::set<double> speeds, headings, tzs;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const int line = static_cast<int>(r) + 2;
      speeds.insert(cellNumber(t.rows[r][sc], path, line));
      headings.insert(cellNumber(t.rows[r][hc], path, line));
      tzs.insert(cellNumber(t.rows[r][tc], path, line));
    }
    double tz = *tzs.begin();
    if (tzOpt) {
      tz = *tzOpt;
      if (!tzs.count(tz)) {
        std::string known;
        for (const double v : tzs)
          known += (known.empty() ? "" : ", ") + std::to_string(v);
        throw InputError("the table has no Tz " + std::to_string(tz) + " s (its: " + known + ")",
                         path, 0, "--tz");
      }
    } else if (tzs.size() > 1) {
      throw InputError("the table has several zero-crossing periods: choose one", path, 0, "--tz");
    }
    const std::vector<double> s(speeds.begin(), speeds.end()), h(headings.begin(), headings.end());
    // The variants of one assessment (its first column) each get their panels.
    const auto vit = std::find(t.names.begin(), t.names.end(), "variant");
    const bool variants = vit != t.names.end();
    const std::size_t varc = variants ? static_cast<std::size_t>(vit - t.names.begin()) : 0;
    std::vector<std::string> names;
    for (const auto& row : t.rows) {
      const std::string name = variants ? row[varc] : labels[f];
      if (std::find(names.begin(), names.end(), name) == names.end())
        names.push_back(name);
    }
    for (const std::string& name : names) {
      for (const std::string& column : columns) {
        const std::size_t vc = columnOf(column, "--polar");
        render::PolarPanel panel;
        panel.title = columns.size() > 1 ? name + ": " + column : name;
        panel.speeds = s;
        panel.headingsDeg = h;
        panel.values.assign(s.size(), std::vector<double>(h.size(), std::nan("")));
        for (std::size_t r = 0; r < t.rows.size(); ++r) {
          const int line = static_cast<int>(r) + 2;
          if (cellNumber(t.rows[r][tc], path, line) != tz || (variants && t.rows[r][varc] != name))
            continue;
          const auto i = static_cast<std::size_t>(
              std::find(s.begin(), s.end(), cellNumber(t.rows[r][sc], path, line)) - s.begin());
          const auto k = static_cast<std::size_t>(
              std::find(h.begin(), h.end(), cellNumber(t.rows[r][hc], path, line)) - h.begin());
          panel.values[i][k] = cellNumber(t.rows[r][vc], path, line);
        }
        panels.push_back(std::move(panel));
      }
    }
    if (options.title.empty()) {
      std::ostringstream title;
      title << "limiting significant wave height at Tz " << tz << " s";
      options.title = title.str();
    }
  }
  render::polarToPng(panels, png, options);
  std::cout << "wrote " << png << " (" << options.width << "x" << options.height << ", "
            << panels.size() << " polar diagram" << (panels.size() == 1 ? "" : "s") << ")\n";
  return 0;
}

SEAWAY_COMMAND(Command{"plot", "time-history plots of run CSVs to a PNG, no display needed", kHelp,
                       runPlot});

}  // namespace
}  // namespace seaway::cli
