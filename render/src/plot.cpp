#include "seaway/render/plot.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRect.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "offscreen_window.h"

namespace seaway::render {

namespace {

// Line colours of the runs, in order (a colour-blind-safe qualitative palette).
constexpr std::array<std::array<unsigned char, 3>, 8> kPalette = {{{0, 114, 178},
                                                                   {213, 94, 0},
                                                                   {0, 158, 115},
                                                                   {204, 121, 167},
                                                                   {230, 159, 0},
                                                                   {86, 180, 233},
                                                                   {120, 120, 120},
                                                                   {0, 0, 0}}};

// Unit suffixes of column names and how an axis title writes them, longest first.
constexpr std::array<std::pair<const char*, const char*>, 13> kUnits = {{{"_rad_s", "rad/s"},
                                                                         {"_deg_s", "deg/s"},
                                                                         {"_m_s", "m/s"},
                                                                         {"_kN_m", "kN m"},
                                                                         {"_N_m", "N m"},
                                                                         {"_deg", "deg"},
                                                                         {"_rad", "rad"},
                                                                         {"_kN", "kN"},
                                                                         {"_kPa", "kPa"},
                                                                         {"_m", "m"},
                                                                         {"_s", "s"},
                                                                         {"_N", "N"},
                                                                         {"_Pa", "Pa"}}};

// Underscores as spaces.
std::string spaced(std::string text) {
  std::replace(text.begin(), text.end(), '_', ' ');
  return text;
}

// Checks the panels and the picture size.
void validate(const std::vector<PlotPanel>& panels, const PlotOptions& options) {
  detail::checkPictureSize(options.width, options.height);
  if (panels.empty())
    throw InputError("nothing to plot: no panels");
  for (const PlotPanel& panel : panels) {
    if (panel.series.empty())
      throw InputError("nothing to plot in panel '" + panel.yTitle + "'");
    for (const PlotSeries& s : panel.series) {
      if (s.t.empty() || s.t.size() != s.y.size()) {
        throw InputError("series '" + s.label + "' of '" + panel.yTitle +
                         "' is empty or its times and values differ in length");
      }
    }
  }
}

// The time range over all series.
std::pair<double, double> timeRange(const std::vector<PlotPanel>& panels) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const PlotPanel& panel : panels) {
    for (const PlotSeries& s : panel.series) {
      for (double t : s.t) {
        if (std::isfinite(t)) {
          lo = std::min(lo, t);
          hi = std::max(hi, t);
        }
      }
    }
  }
  if (!(hi > lo)) {
    lo = std::isfinite(lo) ? lo - 0.5 : 0.0;
    hi = lo + 1.0;
  }
  return {lo, hi};
}

// A table of two columns, t and the series' values named with its label.
vtkSmartPointer<vtkTable> seriesTable(const PlotSeries& s) {
  vtkNew<vtkDoubleArray> t;
  t->SetName("t");
  vtkNew<vtkDoubleArray> y;
  y->SetName(s.label.c_str());
  t->SetNumberOfValues(static_cast<vtkIdType>(s.t.size()));
  y->SetNumberOfValues(static_cast<vtkIdType>(s.y.size()));
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    t->SetValue(static_cast<vtkIdType>(i), s.t[i]);
    y->SetValue(static_cast<vtkIdType>(i), s.y[i]);
  }
  auto table = vtkSmartPointer<vtkTable>::New();
  table->AddColumn(t);
  table->AddColumn(y);
  return table;
}

// Font sizes of an axis: title and tick labels.
void styleAxis(vtkAxis* axis, const std::string& title, int fontSize) {
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontSize(fontSize);
  axis->GetTitleProperties()->SetBold(false);
  axis->GetLabelProperties()->SetFontSize(fontSize - 2);
  axis->GetGridPen()->SetColor(215, 215, 215);
}

}  // namespace

std::string axisTitleFromColumn(const std::string& column) {
  for (const auto& [suffix, unit] : kUnits) {
    const std::string s = suffix;
    if (column.size() > s.size() && column.compare(column.size() - s.size(), s.size(), s) == 0)
      return spaced(column.substr(0, column.size() - s.size())) + " (" + unit + ")";
  }
  return spaced(column);
}

Image plotTimeHistories(const std::vector<PlotPanel>& panels, const PlotOptions& options) {
  validate(panels, options);
  const int width = options.width;
  const int height = options.height;
  detail::OffscreenWindow offscreen(options.backend, width, height, "plot");
  vtkGenericOpenGLRenderWindow* window = offscreen.window();

  // A white renderer carrying the 2D scene of the charts.
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  window->AddRenderer(renderer);
  vtkNew<vtkContextActor> actor;
  actor->GetScene()->SetRenderer(renderer);
  renderer->AddActor(actor);

  // One chart per panel, stacked top to bottom, sharing the time range.
  const int fontSize = std::max(11, std::min(width, height) / 45);
  const auto [t0, t1] = timeRange(panels);
  const int n = static_cast<int>(panels.size());
  const float f = static_cast<float>(fontSize);
  const float top = options.title.empty() ? 0.0f : 1.8f * f;
  const float panelHeight = (static_cast<float>(height) - top) / static_cast<float>(n);
  // Fixed margins around each panel's axes, so that the time axes line up.
  const float left = 5.5f * f;
  // Room right of the axes for the legend (outside the data), sized by the longest label.
  std::size_t longest = 0;
  bool legends = false;
  for (const PlotPanel& panel : panels) {
    legends = legends || panel.series.size() > 1 || !panel.series.front().label.empty();
    for (const PlotSeries& series : panel.series)
      longest = std::max(longest, series.label.size());
  }
  const float legendWidth = legends ? std::min(0.45f * static_cast<float>(width),
                                               (0.55f * static_cast<float>(longest) + 4.0f) * f)
                                    : 0.0f;
  const float right = 1.5f * f + legendWidth;
  const float below = 3.6f * f;
  const float above = 0.8f * f;
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (int i = 0; i < n; ++i) {
    const PlotPanel& panel = panels[static_cast<std::size_t>(i)];
    auto chart = vtkSmartPointer<vtkChartXY>::New();
    chart->SetAutoSize(false);
    chart->SetLayoutStrategy(vtkChart::AXES_TO_RECT);
    chart->SetSize(vtkRectf(left, static_cast<float>(n - 1 - i) * panelHeight + below,
                            static_cast<float>(width) - left - right,
                            std::max(1.0f, panelHeight - below - above)));
    chart->SetShowLegend(legends);
    chart->GetLegend()->GetLabelProperties()->SetFontSize(fontSize - 1);
    chart->GetLegend()->SetInline(false);
    // Placed by hand (VTK's alignments keep it over the data): right of the axes, its top at
    // the panel's top, in the room kept for it.
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::CUSTOM);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::CUSTOM);
    // (The point is the legend's lower left corner: its top goes one line per entry above.)
    const float legendHeight = (1.25f * static_cast<float>(panel.series.size()) + 0.6f) * f;
    chart->GetLegend()->SetPoint(static_cast<float>(width) - right + 0.8f * f,
                                 static_cast<float>(n - i) * panelHeight - above - legendHeight);
    styleAxis(chart->GetAxis(vtkAxis::LEFT), panel.yTitle, fontSize);
    styleAxis(chart->GetAxis(vtkAxis::BOTTOM), options.xTitle, fontSize);
    chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::BOTTOM)->SetRange(t0, t1);
    // A constant panel (a calm-water heave, a fixed fin): a range about its value rather
    // than VTK's degenerate one.
    double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
    for (const PlotSeries& series : panel.series) {
      for (double y : series.y) {
        if (std::isfinite(y)) {
          ylo = std::min(ylo, y);
          yhi = std::max(yhi, y);
        }
      }
    }
    if (std::isfinite(ylo) && !(yhi - ylo > 1e-12 * std::max(1.0, std::abs(yhi)))) {
      const double half = std::abs(ylo) > 10.0 ? 0.1 * std::abs(ylo) : 1.0;
      chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
      chart->GetAxis(vtkAxis::LEFT)->SetRange(ylo - half, ylo + half);
    }
    // The runs, one colour each; past the palette, dashed, then dotted.
    for (std::size_t k = 0; k < panel.series.size(); ++k) {
      tables.push_back(seriesTable(panel.series[k]));
      vtkPlot* line = chart->AddPlot(vtkChart::LINE);
      line->SetInputData(tables.back(), 0, 1);
      const auto& c = kPalette[k % kPalette.size()];
      line->SetColor(c[0], c[1], c[2], 255);
      line->SetWidth(std::max(1.5f, static_cast<float>(height) / 500.0f));
      static const int dashes[] = {vtkPen::SOLID_LINE, vtkPen::DASH_LINE, vtkPen::DOT_LINE,
                                   vtkPen::DASH_DOT_LINE};
      line->GetPen()->SetLineType(dashes[(k / kPalette.size()) % 4]);
      if (options.markers) {
        if (auto* points = vtkPlotPoints::SafeDownCast(line))
          points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      }
      line->SetLabel(panel.series[k].label);
    }
    // The title above the top panel.
    if (i == 0 && !options.title.empty()) {
      chart->SetTitle(options.title);
      chart->GetTitleProperties()->SetFontSize(fontSize + 3);
      chart->GetTitleProperties()->SetBold(true);
    }
    actor->GetScene()->AddItem(chart);
  }

  return offscreen.render("plot");
}

void plotToPng(const std::vector<PlotPanel>& panels, const std::string& path,
               const PlotOptions& options) {
  writePng(plotTimeHistories(panels, options), path);
}

}  // namespace seaway::render
