#include "seaway/render/scene_painter.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "blending_renderer.h"
#include "colour_bar.h"
#include "vtk_scene.h"

namespace seaway::render {

namespace {

// One mesh of the scene and its VTK pipeline, kept between frames.
struct MeshSlot {
  vtkSmartPointer<vtkPolyData> data;
  vtkSmartPointer<vtkPolyDataMapper> mapper;
  vtkSmartPointer<vtkActor> actor;
};

// Surface appearance by role: ambient, diffuse, specular, specular power. One headlight
// (VTK's default) lights the scene; the ambient part keeps grazing surfaces readable (each
// further light costs about a third of a software-GL frame).
void applyMaterial(vtkProperty* property, scene::MeshRole role) {
  property->SetInterpolationToFlat();
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(role == scene::MeshRole::kWaveSurface ? 0.35 : 0.12);
  property->SetSpecularPower(role == scene::MeshRole::kWaveSurface ? 40.0 : 20.0);
}

// Joins overlay lines with newlines.
std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines)
    out += (out.empty() ? "" : "\n") + l;
  return out;
}

}  // namespace

vtkSmartPointer<vtkRenderer> makeSceneRenderer() {
  // Gradient sky, plain blending of translucent geometry; FXAA is the owner's choice.
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<detail::BlendingRenderer>::New();
  renderer->GradientBackgroundOn();
  renderer->SetBackground(0.60, 0.66, 0.74);
  // The sea reaches the horizon (25 times the wave patch): a near plane a ten-thousandth of the
  // far one keeps a camera close to the hull from cutting it (VTK's default is a thousandth).
  renderer->SetNearClippingPlaneTolerance(1e-4);
  renderer->SetBackground2(0.93, 0.95, 0.98);
  renderer->SetUseFXAA(false);
  renderer->SetUseDepthPeeling(false);
  return renderer;
}

struct ScenePainter::Impl {
  vtkRenderer* renderer = nullptr;
  vtkSmartPointer<vtkLookupTable> lut;
  scene::ColourMap lutMap = scene::ColourMap::kAuto;
  std::unique_ptr<detail::ColourBar> bar;
  vtkSmartPointer<vtkTextActor> text;
  std::vector<MeshSlot> meshes;
  std::vector<vtkSmartPointer<vtkActor>> extras;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> labels;
  // The compass: two arrows in display coordinates and their letters, and the observer that
  // redraws them before each render (the studio's camera moves between scenes).
  vtkSmartPointer<vtkActor2D> compass;
  vtkSmartPointer<vtkTextActor> compassX, compassY;
  vtkSmartPointer<vtkCallbackCommand> compassObserver;
  unsigned long compassTag = 0;
  bool compassOn = false;
  void updateCompass();
  vtkActor* hull = nullptr;
  int width = 1;
  int height = 1;

  // Font size in pixels for text at this picture height.
  int fontSize() const { return std::max(12, height / 40); }

  void syncMeshes(const scene::Scene& scene, const std::string& coloured,
                  const std::optional<scene::ScalarRange>& range);
  void syncExtras(const scene::Scene& scene);
  void syncAnnotations(const scene::Scene& scene, const std::string& coloured,
                       const std::optional<scene::ScalarRange>& range, const detail::Ticks& ticks,
                       bool placeCamera);
};

void ScenePainter::Impl::syncMeshes(const scene::Scene& scene, const std::string& coloured,
                                    const std::optional<scene::ScalarRange>& range) {
  // One slot per mesh; slots are made or dropped as the scene's mesh count changes.
  while (meshes.size() < scene.meshes.size()) {
    MeshSlot slot;
    slot.data = vtkSmartPointer<vtkPolyData>::New();
    slot.mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    slot.mapper->SetInputData(slot.data);
    slot.mapper->SetLookupTable(lut);
    slot.mapper->SetColorModeToMapScalars();
    slot.mapper->InterpolateScalarsBeforeMappingOn();
    slot.actor = vtkSmartPointer<vtkActor>::New();
    slot.actor->SetMapper(slot.mapper);
    renderer->AddActor(slot.actor);
    meshes.push_back(slot);
  }
  while (meshes.size() > scene.meshes.size()) {
    renderer->RemoveActor(meshes.back().actor);
    meshes.pop_back();
  }
  // Data, colouring and material of each mesh.
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const scene::SceneMesh& mesh = scene.meshes[i];
    MeshSlot& slot = meshes[i];
    detail::fillPolyData(mesh, coloured, slot.data);
    const bool mapped = range && !mesh.scalar.empty() && mesh.scalar.name == coloured;
    slot.mapper->SetScalarVisibility(mapped);
    if (mapped) {
      slot.mapper->SetScalarRange(range->min, range->max);
      if (mesh.scalar.location == scene::ScalarLocation::kVertex) {
        slot.mapper->SetScalarModeToUsePointData();
      } else {
        slot.mapper->SetScalarModeToUseCellData();
      }
    }
    vtkProperty* property = slot.actor->GetProperty();
    applyMaterial(property, mesh.role);
    property->SetColor(mesh.colour.r, mesh.colour.g, mesh.colour.b);
    property->SetOpacity(mesh.opacity);
    property->SetEdgeVisibility(mesh.showEdges);
    property->SetEdgeColor(0.15, 0.15, 0.15);
    slot.data->Modified();
  }
  // The first hull mesh, for picking.
  hull = nullptr;
  for (std::size_t i = 0; i < scene.meshes.size() && hull == nullptr; ++i) {
    if (scene.meshes[i].role == scene::MeshRole::kHull)
      hull = meshes[i].actor;
  }
}

void ScenePainter::Impl::syncExtras(const scene::Scene& scene) {
  // Lines and markers are small: rebuilt each frame.
  for (const auto& actor : extras)
    renderer->RemoveActor(actor);
  extras.clear();
  auto add = [&](vtkSmartPointer<vtkPolyData> data, const scene::Colour& colour) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(colour.r, colour.g, colour.b);
    actor->GetProperty()->LightingOff();
    renderer->AddActor(actor);
    extras.push_back(actor);
    return actor;
  };
  for (const scene::LineSet& lines : scene.lines) {
    auto actor = add(detail::linesPolyData(lines), lines.colour);
    actor->GetProperty()->SetLineWidth(static_cast<float>(lines.width));
    // Lines lie on surfaces (a waterline on the hull and the water): drawn in front of them.
    actor->GetMapper()->SetRelativeCoincidentTopologyLineOffsetParameters(0.0, -4.0);
  }
  for (const scene::MarkerSet& markers : scene.markers) {
    auto actor = add(detail::markersPolyData(markers), markers.colour);
    actor->GetProperty()->SetPointSize(static_cast<float>(markers.size));
    actor->GetProperty()->RenderPointsAsSpheresOn();
    actor->GetProperty()->LightingOn();
  }
  // Labels face the camera at their point, at the overlay's font size.
  for (const auto& label : labels)
    renderer->RemoveActor(label);
  labels.clear();
  for (const scene::Label& l : scene.labels) {
    auto actor = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    actor->SetInput(l.text.c_str());
    actor->SetPosition(l.at.x(), l.at.y(), l.at.z());
    vtkTextProperty* p = actor->GetTextProperty();
    p->SetFontSize(fontSize());
    p->SetColor(l.colour.r, l.colour.g, l.colour.b);
    p->SetJustificationToCentered();
    p->SetVerticalJustificationToCentered();
    p->BoldOn();
    renderer->AddActor(actor);
    labels.push_back(actor);
  }
}

void ScenePainter::Impl::syncAnnotations(const scene::Scene& scene, const std::string& coloured,
                                         const std::optional<scene::ScalarRange>& range,
                                         const detail::Ticks& ticks, bool placeCamera) {
  // Colour bar: the resolved map, titled with the scalar's name and unit, at round ticks.
  if (range) {
    const scene::ColourMap map = scene::effectiveColourMap(scene);
    if (map != lutMap) {
      detail::fillLookupTable(map, lut);
      lutMap = map;
    }
    lut->SetTableRange(range->min, range->max);
    const std::string unit = scene::colouredScalarUnit(scene);
    const std::string title = !scene.colourBarTitle.empty() ? scene.colourBarTitle
                              : unit.empty()                ? coloured
                                                            : coloured + " (" + unit + ")";
    bar->show(ticks, title, width, height, fontSize());
  } else {
    bar->hide();
  }
  // Text overlay in the top-left corner.
  text->GetTextProperty()->SetFontSize(fontSize());
  text->SetDisplayPosition(fontSize() / 2, height - fontSize() / 2);
  if (scene.overlay.empty()) {
    text->VisibilityOff();
  } else {
    text->SetInput(joinLines(scene.overlay).c_str());
    text->VisibilityOn();
  }
  // Camera on the fit box, clear of the colour bar and the overlay.
  if (!placeCamera) {
    renderer->ResetCameraClippingRange();
    return;
  }
  detail::Reserved reserved;
  reserved.right = bar->reservedWidth();
  if (!scene.overlay.empty()) {
    const double lineHeight = fontSize() * 1.4;
    reserved.top = std::min(
        0.4, (static_cast<double>(scene.overlay.size()) * lineHeight + fontSize()) / height);
  }
  detail::placeCamera(renderer->GetActiveCamera(), scene::fitBounds(scene),
                      detail::fitPoints(scene), scene.camera, static_cast<double>(width) / height,
                      reserved);
  renderer->ResetCameraClippingRange();
}

void ScenePainter::Impl::updateCompass() {
  compass->SetVisibility(compassOn);
  compassX->SetVisibility(compassOn);
  compassY->SetVisibility(compassOn);
  if (!compassOn)
    return;
  // The earth axes in camera coordinates: their screen directions (as seen at the focal point).
  vtkMatrix4x4* view = renderer->GetActiveCamera()->GetViewTransformMatrix();
  const double size = 3.0 * fontSize();
  const double ox = 1.2 * fontSize() + size, oy = 1.2 * fontSize() + size;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  points->InsertNextPoint(ox, oy, 0.0);
  vtkTextActor* letters[2] = {compassX, compassY};
  for (int axis = 0; axis < 2; ++axis) {
    double dx = view->GetElement(0, axis), dy = view->GetElement(1, axis);
    const double n = std::hypot(dx, dy);
    // Seen end on (looking along the axis): a short stub, so that the letter still shows.
    const double len = n > 1e-6 ? size * std::clamp(n, 0.35, 1.0) : 0.0;
    if (n > 1e-6) {
      dx /= n;
      dy /= n;
    }
    const double tx = ox + len * dx, ty = oy + len * dy;
    const vtkIdType tip = points->InsertNextPoint(tx, ty, 0.0);
    const vtkIdType shaft[2] = {0, tip};
    lines->InsertNextCell(2, shaft);
    if (len > 0.0) {
      // Barbs.
      const double b = 0.3 * size;
      for (const double side : {1.0, -1.0}) {
        const vtkIdType barb = points->InsertNextPoint(tx - b * dx + side * 0.5 * b * -dy,
                                                       ty - b * dy + side * 0.5 * b * dx, 0.0);
        const vtkIdType seg[2] = {tip, barb};
        lines->InsertNextCell(2, seg);
      }
    }
    letters[axis]->SetDisplayPosition(static_cast<int>(ox + (len + 0.7 * fontSize()) * dx),
                                      static_cast<int>(oy + (len + 0.7 * fontSize()) * dy));
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  static_cast<vtkPolyDataMapper2D*>(compass->GetMapper())->SetInputData(data);
}

ScenePainter::ScenePainter(vtkRenderer* renderer) : m_impl(std::make_unique<Impl>()) {
  m_impl->renderer = renderer;
  // The colour bar and the text overlay, hidden until a scene needs them.
  m_impl->lut = vtkSmartPointer<vtkLookupTable>::New();
  m_impl->bar = std::make_unique<detail::ColourBar>(renderer, m_impl->lut);
  vtkTextActor* text = vtkTextActor::New();
  m_impl->text.TakeReference(text);
  text->SetTextScaleModeToNone();
  text->GetTextProperty()->SetColor(0.05, 0.05, 0.08);
  text->GetTextProperty()->SetFontFamilyToArial();
  text->GetTextProperty()->SetFontSize(m_impl->fontSize());
  text->GetTextProperty()->SetJustificationToLeft();
  text->GetTextProperty()->SetVerticalJustificationToTop();
  text->GetTextProperty()->SetLineSpacing(1.15);
  text->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
  text->GetTextProperty()->SetBackgroundOpacity(0.55);
  text->VisibilityOff();
  renderer->AddViewProp(text);
  // The compass, hidden until a scene asks for it.
  vtkNew<vtkPolyDataMapper2D> compassMapper;
  m_impl->compass = vtkSmartPointer<vtkActor2D>::New();
  m_impl->compass->SetMapper(compassMapper);
  m_impl->compass->GetProperty()->SetColor(0.05, 0.05, 0.08);
  m_impl->compass->GetProperty()->SetLineWidth(2.0f);
  m_impl->compass->VisibilityOff();
  renderer->AddViewProp(m_impl->compass);
  for (auto* letter : {&m_impl->compassX, &m_impl->compassY}) {
    *letter = vtkSmartPointer<vtkTextActor>::New();
    (*letter)->SetTextScaleModeToNone();
    (*letter)->GetTextProperty()->SetColor(0.05, 0.05, 0.08);
    (*letter)->GetTextProperty()->SetFontSize(m_impl->fontSize());
    (*letter)->GetTextProperty()->BoldOn();
    (*letter)->GetTextProperty()->SetJustificationToCentered();
    (*letter)->GetTextProperty()->SetVerticalJustificationToCentered();
    (*letter)->VisibilityOff();
    renderer->AddViewProp(*letter);
  }
  m_impl->compassX->SetInput("x");
  m_impl->compassY->SetInput("y");
  m_impl->compassObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  m_impl->compassObserver->SetClientData(m_impl.get());
  m_impl->compassObserver->SetCallback([](vtkObject*, unsigned long, void* impl, void*) {
    static_cast<Impl*>(impl)->updateCompass();
  });
  m_impl->compassTag = renderer->AddObserver(vtkCommand::StartEvent, m_impl->compassObserver);
  // Lines on surfaces are drawn with a depth offset (a process-wide VTK setting).
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
}

ScenePainter::~ScenePainter() {
  for (const MeshSlot& slot : m_impl->meshes)
    m_impl->renderer->RemoveActor(slot.actor);
  for (const auto& actor : m_impl->extras)
    m_impl->renderer->RemoveActor(actor);
  for (const auto& label : m_impl->labels)
    m_impl->renderer->RemoveActor(label);
  m_impl->renderer->RemoveViewProp(m_impl->text);
  m_impl->renderer->RemoveViewProp(m_impl->compass);
  m_impl->renderer->RemoveViewProp(m_impl->compassX);
  m_impl->renderer->RemoveViewProp(m_impl->compassY);
  m_impl->renderer->RemoveObserver(m_impl->compassTag);
}

void ScenePainter::update(const scene::Scene& scene, int width, int height, bool placeCamera) {
  scene::validate(scene);
  m_impl->width = std::max(1, width);
  m_impl->height = std::max(1, height);
  // The colour range: an automatic one widened to round ticks.
  const std::string coloured = scene::colouredScalar(scene);
  auto range = scene::effectiveScalarRange(scene);
  detail::Ticks ticks;
  if (range) {
    ticks = detail::niceTicks(*range, !scene.scalarRange);
    range = ticks.range;
  }
  m_impl->syncMeshes(scene, coloured, range);
  m_impl->syncExtras(scene);
  m_impl->syncAnnotations(scene, coloured, range, ticks, placeCamera);
  m_impl->compassOn = scene.compass;
  m_impl->compassX->GetTextProperty()->SetFontSize(m_impl->fontSize());
  m_impl->compassY->GetTextProperty()->SetFontSize(m_impl->fontSize());
  m_impl->updateCompass();
}

vtkActor* ScenePainter::hullActor() const {
  return m_impl->hull;
}

}  // namespace seaway::render
