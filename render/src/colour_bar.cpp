#include "colour_bar.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace seaway::render::detail {

namespace {

// Rows of the strip: enough for the colour map's gradations to look continuous.
constexpr int kRows = 64;

// Text drawn like the rest of the annotations: dark, sans serif, no shadow.
void styleText(vtkTextActor* actor, int fontSize, bool bold) {
  vtkTextProperty* p = actor->GetTextProperty();
  p->SetFontFamilyToArial();
  p->SetFontSize(fontSize);
  p->SetColor(0.08, 0.08, 0.1);
  p->SetBold(bold);
  p->ShadowOff();
  actor->SetTextScaleModeToNone();
}

// Width of a text actor in pixels (an estimate from its length before its first render).
double textWidth(vtkTextActor* actor, vtkRenderer* renderer, int fontSize) {
  std::array<double, 4> box{};
  actor->GetBoundingBox(renderer, box.data());
  const double measured = box[1] - box[0];
  if (measured > 0.0)
    return measured;
  const char* text = actor->GetInput();
  return 0.6 * fontSize * static_cast<double>(text != nullptr ? std::strlen(text) : 0);
}

}  // namespace

ColourBar::ColourBar(vtkRenderer* renderer, vtkLookupTable* table)
    : m_renderer(renderer), m_table(table) {
  m_strip = vtkSmartPointer<vtkActor2D>::New();
  vtkNew<vtkPolyDataMapper2D> stripMapper;
  stripMapper->SetLookupTable(table);
  stripMapper->SetColorModeToMapScalars();
  stripMapper->ScalarVisibilityOn();
  m_strip->SetMapper(stripMapper);
  m_frame = vtkSmartPointer<vtkActor2D>::New();
  vtkNew<vtkPolyDataMapper2D> frameMapper;
  m_frame->SetMapper(frameMapper);
  m_frame->GetProperty()->SetColor(0.08, 0.08, 0.1);
  m_frame->GetProperty()->SetLineWidth(1.0f);
  m_title = vtkSmartPointer<vtkTextActor>::New();
  for (vtkProp* p : {static_cast<vtkProp*>(m_strip), static_cast<vtkProp*>(m_frame),
                     static_cast<vtkProp*>(m_title)}) {
    p->VisibilityOff();
    renderer->AddViewProp(p);
  }
}

vtkTextActor* ColourBar::label(std::size_t i) {
  while (m_labels.size() <= i) {
    auto actor = vtkSmartPointer<vtkTextActor>::New();
    actor->GetTextProperty()->SetJustificationToRight();
    actor->GetTextProperty()->SetVerticalJustificationToCentered();
    m_renderer->AddViewProp(actor);
    m_labels.push_back(actor);
  }
  return m_labels[i];
}

void ColourBar::show(const Ticks& ticks, const std::string& title, int width, int height,
                     int fontSize) {
  // Geometry in pixels: a strip half as wide again as the text is high, 60 % of the height.
  const double stripWidth = std::max(14.0, 1.5 * fontSize);
  const double right = width - 1.2 * fontSize;
  const double left = right - stripWidth;
  const double stripHeight = 0.6 * height;
  const double bottom = 0.5 * (height - stripHeight) - 0.5 * fontSize;
  const double top = bottom + stripHeight;

  // The strip: rows of two points at the values they stand for, coloured through the table.
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> values;
  vtkNew<vtkCellArray> quads;
  for (int r = 0; r <= kRows; ++r) {
    const double t = static_cast<double>(r) / kRows;
    const double y = bottom + t * stripHeight;
    const auto v = static_cast<float>(ticks.range.min + t * (ticks.range.max - ticks.range.min));
    points->InsertNextPoint(left, y, 0.0);
    points->InsertNextPoint(right, y, 0.0);
    values->InsertNextValue(v);
    values->InsertNextValue(v);
    if (r > 0) {
      const vtkIdType b = 2 * (r - 1);
      const std::array<vtkIdType, 4> quad{b, b + 1, b + 3, b + 2};
      quads->InsertNextCell(4, quad.data());
    }
  }
  vtkNew<vtkPolyData> strip;
  strip->SetPoints(points);
  strip->SetPolys(quads);
  strip->GetPointData()->SetScalars(values);
  auto* stripMapper = static_cast<vtkPolyDataMapper2D*>(m_strip->GetMapper());
  stripMapper->SetInputData(strip);
  stripMapper->SetScalarRange(ticks.range.min, ticks.range.max);

  // The frame round the strip.
  vtkNew<vtkPoints> corners;
  corners->InsertNextPoint(left, bottom, 0.0);
  corners->InsertNextPoint(right, bottom, 0.0);
  corners->InsertNextPoint(right, top, 0.0);
  corners->InsertNextPoint(left, top, 0.0);
  vtkNew<vtkCellArray> outline;
  const std::array<vtkIdType, 5> loop{0, 1, 2, 3, 0};
  outline->InsertNextCell(5, loop.data());
  vtkNew<vtkPolyData> frame;
  frame->SetPoints(corners);
  frame->SetLines(outline);
  static_cast<vtkPolyDataMapper2D*>(m_frame->GetMapper())->SetInputData(frame);

  // Tick labels left of the strip, centred on their values.
  double widest = 0.0;
  const int labelSize = std::max(10, fontSize * 9 / 10);
  for (int i = 0; i < ticks.labels; ++i) {
    double t = ticks.labels > 1 ? static_cast<double>(i) / (ticks.labels - 1) : 0.0;
    double v = ticks.range.min + t * (ticks.range.max - ticks.range.min);
    if (ticks.step > 0.0) {
      v = ticks.first + i * ticks.step;
      t = (v - ticks.range.min) / (ticks.range.max - ticks.range.min);
    }
    std::array<char, 32> text{};
    // A value that rounds to zero is written "0", never "-0".
    const double shown = std::abs(v) < 0.5 * std::pow(10.0, -ticks.decimals) ? 0.0 : v;
    std::snprintf(text.data(), text.size(), "%.*f", ticks.decimals, shown);
    vtkTextActor* l = label(static_cast<std::size_t>(i));
    l->SetInput(text.data());
    styleText(l, labelSize, false);
    l->GetTextProperty()->SetJustificationToRight();
    l->GetTextProperty()->SetVerticalJustificationToCentered();
    l->SetDisplayPosition(static_cast<int>(left - 0.4 * fontSize),
                          static_cast<int>(bottom + t * stripHeight));
    l->VisibilityOn();
    widest = std::max(widest, textWidth(l, m_renderer, labelSize));
  }
  for (std::size_t i = static_cast<std::size_t>(ticks.labels); i < m_labels.size(); ++i) {
    m_labels[i]->VisibilityOff();
  }

  // Title above, ending at the strip's right edge.
  m_title->SetInput(title.c_str());
  styleText(m_title, fontSize, true);
  m_title->GetTextProperty()->SetJustificationToRight();
  m_title->GetTextProperty()->SetVerticalJustificationToBottom();
  m_title->SetDisplayPosition(static_cast<int>(right), static_cast<int>(top + 0.5 * fontSize));
  const double titleWidth = textWidth(m_title, m_renderer, fontSize);

  m_strip->VisibilityOn();
  m_frame->VisibilityOn();
  m_title->VisibilityOn();
  const double used = std::max(width - left + 0.4 * fontSize + widest, width - right + titleWidth);
  m_reserved = std::min(0.5, (used + 0.8 * fontSize) / width);
}

void ColourBar::hide() {
  m_strip->VisibilityOff();
  m_frame->VisibilityOff();
  m_title->VisibilityOff();
  for (const auto& l : m_labels)
    l->VisibilityOff();
  m_reserved = 0.0;
}

}  // namespace seaway::render::detail
