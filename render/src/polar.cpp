// Polar diagrams of a value over speed and heading, drawn in pixels with 2D actors on the
// off-screen window: sectors coloured through the viridis table, ring and ray lines, labels
// and the colour bar of the scene renderer.

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "colour_bar.h"
#include "offscreen_window.h"
#include "seaway/error.h"
#include "seaway/render/plot.h"
#include "vtk_scene.h"

namespace seaway::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string number(double v) {
  std::ostringstream o;
  o << std::setprecision(4) << v;
  return o.str();
}

vtkSmartPointer<vtkTextActor> text(vtkRenderer* renderer, const std::string& s, double x, double y,
                                   int size, int hJustify, bool bold = false) {
  auto t = vtkSmartPointer<vtkTextActor>::New();
  t->SetInput(s.c_str());
  t->GetTextProperty()->SetFontSize(size);
  t->GetTextProperty()->SetColor(0.08, 0.08, 0.1);
  t->GetTextProperty()->SetBold(bold);
  if (hJustify < 0)
    t->GetTextProperty()->SetJustificationToLeft();
  else if (hJustify > 0)
    t->GetTextProperty()->SetJustificationToRight();
  else
    t->GetTextProperty()->SetJustificationToCentered();
  t->GetTextProperty()->SetVerticalJustificationToCentered();
  t->SetPosition(x, y);
  renderer->AddViewProp(t);
  return t;
}

void validate(const std::vector<PolarPanel>& panels, const PolarOptions& options) {
  detail::checkPictureSize(options.width, options.height);
  if (panels.empty())
    throw InputError("nothing to draw: no polar panels");
  for (const PolarPanel& p : panels) {
    if (p.speeds.empty() || p.headingsDeg.empty())
      throw InputError("polar panel '" + p.title + "' has no speeds or no headings");
    for (std::size_t k = 1; k < p.headingsDeg.size(); ++k) {
      if (!(p.headingsDeg[k] > p.headingsDeg[k - 1]))
        throw InputError("the headings of polar panel '" + p.title + "' must increase");
    }
    if (!(p.headingsDeg.front() >= -360.0 && p.headingsDeg.back() <= 360.0))
      throw InputError("the headings of polar panel '" + p.title + "' lie outside -360..360 deg");
    if (p.values.size() != p.speeds.size())
      throw InputError("polar panel '" + p.title + "' needs a row of values per speed");
    for (const auto& row : p.values) {
      if (row.size() != p.headingsDeg.size())
        throw InputError("polar panel '" + p.title + "' needs a value per heading in each row");
    }
  }
  if (!(options.max >= 0.0) || !std::isfinite(options.max))
    throw InputError("the top of the polar colour scale must be positive (0: automatic)");
}

}  // namespace

std::vector<std::pair<double, double>> polarSectorBounds(const std::vector<double>& h) {
  std::vector<std::pair<double, double>> out;
  const bool half = polarMirrored(h);
  const std::size_t n = h.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double step = n > 1 ? (k + 1 < n ? h[k + 1] - h[k] : h[k] - h[k - 1]) : 30.0;
    const double back = n > 1 ? (k > 0 ? h[k] - h[k - 1] : h[k + 1] - h[k]) : 30.0;
    double lo = h[k] - 0.5 * back, hi = h[k] + 0.5 * step;
    if (half) {
      lo = std::max(lo, 0.0);
      hi = std::min(hi, 180.0);
    }
    out.emplace_back(lo, hi);
  }
  return out;
}

bool polarMirrored(const std::vector<double>& h) {
  return !h.empty() && h.front() >= 0.0 && h.back() <= 180.0;
}

std::array<double, 3> viridisColour(double t) {
  return detail::colourMapColour(scene::ColourMap::kViridis, t);
}

Image plotPolar(const std::vector<PolarPanel>& panels, const PolarOptions& options) {
  validate(panels, options);
  const int width = options.width, height = options.height;
  detail::OffscreenWindow offscreen(options.backend, width, height, "draw a polar diagram");
  vtkNew<vtkRenderer> base;
  base->SetBackground(1.0, 1.0, 1.0);
  // Lines and text in a layer of their own over the sectors (2D actors of one renderer do
  // not keep the order they were added in).
  vtkNew<vtkRenderer> renderer;
  renderer->SetLayer(1);
  renderer->InteractiveOff();
  offscreen.window()->SetNumberOfLayers(2);
  offscreen.window()->AddRenderer(base);
  offscreen.window()->AddRenderer(renderer);

  // The colour scale: 0 to the largest finite value (rounded up), or the one asked.
  double top = options.max;
  if (!(top > 0.0)) {
    for (const PolarPanel& p : panels) {
      for (const auto& row : p.values) {
        for (const double v : row) {
          if (std::isfinite(v))
            top = std::max(top, v);
        }
      }
    }
  }
  const detail::Ticks ticks = detail::niceTicks({0.0, top > 0.0 ? top : 1.0}, options.max <= 0.0);
  vtkNew<vtkLookupTable> table;
  detail::fillLookupTable(scene::ColourMap::kViridis, table);
  table->SetRange(ticks.range.min, ticks.range.max);
  const int fontSize = std::max(11, std::min(width, height) / 50);
  detail::ColourBar bar(base, table);
  bar.show(ticks, options.scalarTitle, width, height, fontSize);

  const double f = fontSize;
  const double titleRoom = options.title.empty() ? 0.0 : 2.2 * f;
  const double usable = width * (1.0 - bar.reservedWidth());
  const double cell = usable / static_cast<double>(panels.size());
  const double radius = std::max(
      10.0, 0.5 * std::min(cell - 9.0 * f, static_cast<double>(height) - titleRoom - 8.0 * f));

  vtkNew<vtkPoints> sectorPoints;
  vtkNew<vtkCellArray> sectorCells;
  vtkNew<vtkFloatArray> sectorValues;
  vtkNew<vtkPoints> linePoints;
  vtkNew<vtkCellArray> lineCells;
  std::vector<vtkSmartPointer<vtkTextActor>> labels;
  auto polyline = [&](const std::vector<std::pair<double, double>>& pts) {
    std::vector<vtkIdType> ids;
    for (const auto& [x, y] : pts)
      ids.push_back(linePoints->InsertNextPoint(x, y, 0.0));
    lineCells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  };
  if (!options.title.empty())
    labels.push_back(
        text(renderer, options.title, 0.5 * usable, height - 1.2 * f, fontSize + 3, 0, true));

  for (std::size_t p = 0; p < panels.size(); ++p) {
    const PolarPanel& panel = panels[p];
    const double cx = (static_cast<double>(p) + 0.5) * cell;
    const double cy = 0.5 * (height - titleRoom) - 0.5 * f;
    const auto bounds = polarSectorBounds(panel.headingsDeg);
    const bool mirror = polarMirrored(panel.headingsDeg);
    const std::size_t rings = panel.speeds.size();
    // Heading h at radius r: 0 deg at the bottom, 90 to the right, 180 at the top.
    auto at = [&](double hDeg, double r) {
      const double a = hDeg * kPi / 180.0;
      return std::make_pair(cx + r * std::sin(a), cy - r * std::cos(a));
    };
    for (std::size_t i = 0; i < rings; ++i) {
      const double r0 = radius * static_cast<double>(i) / static_cast<double>(rings);
      const double r1 = radius * static_cast<double>(i + 1) / static_cast<double>(rings);
      for (std::size_t k = 0; k < bounds.size(); ++k) {
        const double v = panel.values[i][k];
        if (std::isnan(v))
          continue;
        const float shown = static_cast<float>(std::isinf(v) ? ticks.range.max : v);
        for (const double side : {1.0, -1.0}) {
          if (side < 0.0 && !mirror)
            continue;
          const double lo = side * bounds[k].first, hi = side * bounds[k].second;
          const int steps = std::max(2, static_cast<int>(std::ceil(std::abs(hi - lo) / 2.0)));
          for (int j = 0; j < steps; ++j) {
            const double a0 = lo + (hi - lo) * j / steps, a1 = lo + (hi - lo) * (j + 1) / steps;
            const auto p0 = at(a0, r0), p1 = at(a0, r1), p2 = at(a1, r1), p3 = at(a1, r0);
            const vtkIdType quad[4] = {sectorPoints->InsertNextPoint(p0.first, p0.second, 0.0),
                                       sectorPoints->InsertNextPoint(p1.first, p1.second, 0.0),
                                       sectorPoints->InsertNextPoint(p2.first, p2.second, 0.0),
                                       sectorPoints->InsertNextPoint(p3.first, p3.second, 0.0)};
            sectorCells->InsertNextCell(4, quad);
            sectorValues->InsertNextValue(shown);
          }
        }
      }
      // The ring's outer circle and its speed, left of the centre below the axis.
      std::vector<std::pair<double, double>> circle;
      for (int j = 0; j <= 180; ++j)
        circle.push_back(at(2.0 * j, r1));
      polyline(circle);
      auto label = text(renderer, number(panel.speeds[i]) + " " + panel.speedUnit,
                        cx - 0.5 * (r0 + r1), cy, fontSize - 2, 0);
      label->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
      label->GetTextProperty()->SetBackgroundOpacity(0.75);
      labels.push_back(label);
    }
    // Rays at the headings and their labels outside the rings.
    for (const double h : panel.headingsDeg) {
      for (const double side : {1.0, -1.0}) {
        if (side < 0.0 && (!mirror || h == 0.0 || h == 180.0))
          continue;
        polyline({at(side * h, 0.0), at(side * h, radius)});
        const auto l = at(side * h, radius + 2.4 * f);
        labels.push_back(text(renderer, number(h) + " deg", l.first, l.second, fontSize - 2, 0));
      }
    }
    const std::string caption = panel.title + (mirror ? " (mirrored to port)" : "");
    labels.push_back(text(renderer, caption, cx, cy + radius + 4.0 * f, fontSize, 0, true));
  }

  vtkNew<vtkPolyData> sectors;
  sectors->SetPoints(sectorPoints);
  sectors->SetPolys(sectorCells);
  sectors->GetCellData()->SetScalars(sectorValues);
  vtkNew<vtkPolyDataMapper2D> sectorMapper;
  sectorMapper->SetInputData(sectors);
  sectorMapper->SetLookupTable(table);
  sectorMapper->SetScalarRange(ticks.range.min, ticks.range.max);
  sectorMapper->SetScalarModeToUseCellData();
  sectorMapper->ScalarVisibilityOn();
  vtkNew<vtkActor2D> sectorActor;
  sectorActor->SetMapper(sectorMapper);
  base->AddViewProp(sectorActor);

  vtkNew<vtkPolyData> lines;
  lines->SetPoints(linePoints);
  lines->SetLines(lineCells);
  vtkNew<vtkPolyDataMapper2D> lineMapper;
  lineMapper->SetInputData(lines);
  lineMapper->ScalarVisibilityOff();
  vtkNew<vtkActor2D> lineActor;
  lineActor->SetMapper(lineMapper);
  lineActor->GetProperty()->SetColor(0.25, 0.25, 0.28);
  lineActor->GetProperty()->SetLineWidth(1.0f);
  renderer->AddViewProp(lineActor);

  return offscreen.render("polar diagram");
}

void polarToPng(const std::vector<PolarPanel>& panels, const std::string& path,
                const PolarOptions& options) {
  writePng(plotPolar(panels, options), path);
}

}  // namespace seaway::render
