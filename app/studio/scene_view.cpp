#include "scene_view.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <algorithm>
#include <exception>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include "seaway/render/scene_painter.h"

namespace seaway::studio {

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent) {
  setMinimumSize(320, 240);
  setFocusPolicy(Qt::StrongFocus);
}

SceneView::~SceneView() {
  // The GL resources go with the widget's context.
  if (m_window) {
    makeCurrent();
    m_painter.reset();
    m_window->Finalize();
    doneCurrent();
  }
}

void SceneView::setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

void SceneView::setScene(const scene::Scene& scene, bool resetCamera) {
  m_scene = scene;
  if (m_preset)
    m_scene.camera = *m_preset;
  localise(m_scene);
  m_hasScene = true;
  m_dirty = true;
  m_resetCamera = m_resetCamera || resetCamera;
  update();
}

void SceneView::setCameraPreset(scene::CameraPreset preset) {
  m_preset = preset;
  m_scene.camera = preset;
  resetView();
}

void SceneView::resetView() {
  m_resetCamera = true;
  m_dirty = m_hasScene;
  update();
}

std::optional<QPointF> SceneView::shipOnScreen() {
  if (!m_renderer || !m_hasScene)
    return std::nullopt;
  const Vec3 c = scene::fitBounds(m_scene).centre();
  m_renderer->SetWorldPoint(c.x(), c.y(), c.z(), 1.0);
  m_renderer->WorldToDisplay();
  double d[3];
  m_renderer->GetDisplayPoint(d);
  const double ratio = devicePixelRatioF();
  return QPointF(d[0] / ratio, height() - d[1] / ratio);
}

void SceneView::localise(scene::Scene& s) const {
  // The overlay and the colour-bar title in the interface language, from the state the core
  // gives with the scene (in English the same text as the command line's pictures).
  if (s.state.valid) {
    std::vector<std::string> lines;
    if (s.overlay.size() > 2)
      lines.push_back(s.overlay.front());  // the case name
    lines.push_back(tr("t = %1 s").arg(s.state.time, 0, 'f', 1).toStdString());
    lines.push_back(tr("roll %1 deg  pitch %2 deg  heave %3 m")
                        .arg(rad2deg(s.state.roll), 0, 'f', 1)
                        .arg(rad2deg(s.state.pitch), 0, 'f', 1)
                        .arg(s.state.heave, 0, 'f', 2)
                        .toStdString());
    s.overlay = std::move(lines);
  }
  // The colour bar's title when the scene leaves it to the scalar's name (the hull dialog's
  // preview does; a run's scene names "pressure" as its colouring).
  if (s.colourBarTitle.empty() && scene::colouredScalar(s) == "pressure")
    s.colourBarTitle = tr("pressure (kPa)").toStdString();
  for (scene::Label& l : s.labels) {
    if (l.text == "waves")
      l.text = tr("waves").toStdString();
  }
  if (m_seeThrough) {
    for (scene::SceneMesh& m : s.meshes) {
      if (m.role == scene::MeshRole::kHull)
        m.opacity = std::min(m.opacity, 0.35);
    }
  }
}

void SceneView::setSeeThrough(bool on) {
  if (on == m_seeThrough)
    return;
  m_seeThrough = on;
  if (!m_hasScene)
    return;
  if (!on) {
    for (scene::SceneMesh& m : m_scene.meshes) {
      if (m.role == scene::MeshRole::kHull)
        m.opacity = 1.0;
    }
  }
  localise(m_scene);
  m_dirty = true;
  update();
}

void SceneView::setPickMode(bool on) {
  m_pickMode = on;
  setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
}

void SceneView::initializeGL() {
  // VTK draws into the widget's framebuffer on the widget's context (the project's rendering
  // notes): no own context, blit to the bound framebuffer, 1 px lines in a core profile.
  m_window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  m_window->SetOwnContext(false);
  m_window->SetFrameBlitModeToBlitToCurrent();
  m_window->SetForceMaximumHardwareLineWidth(1.0f);
  m_window->SetMultiSamples(0);
  m_window->SetReadyForRendering(false);
  auto* makeCurrent = vtkCallbackCommand::New();
  makeCurrent->SetClientData(this);
  makeCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* view = static_cast<SceneView*>(client);
    if (QOpenGLContext::currentContext() != view->context())
      view->makeCurrent();
  });
  m_window->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrent);
  makeCurrent->Delete();
  auto* isCurrent = vtkCallbackCommand::New();
  isCurrent->SetClientData(this);
  isCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    auto* view = static_cast<SceneView*>(client);
    *static_cast<bool*>(call) = QOpenGLContext::currentContext() == view->context();
  });
  m_window->AddObserver(vtkCommand::WindowIsCurrentEvent, isCurrent);
  isCurrent->Delete();
  m_window->OpenGLInitContext();
  m_renderer = render::makeSceneRenderer();
  m_window->AddRenderer(m_renderer);
  m_painter = std::make_unique<render::ScenePainter>(m_renderer);
  m_dirty = m_hasScene;
}

void SceneView::resizeGL(int w, int h) {
  const double ratio = devicePixelRatioF();
  m_window->SetSize(static_cast<int>(w * ratio), static_cast<int>(h * ratio));
  m_dirty = m_hasScene;
  // The fit depends on the aspect and on the room the colour bar and overlay take; a layout
  // that settles after the first picture must not leave the camera fitted to the old shape.
  if (m_cameraFitted)
    m_resetCamera = true;
}

void SceneView::paintGL() {
  if (!m_window)
    return;
  const double ratio = devicePixelRatioF();
  const int w = static_cast<int>(width() * ratio);
  const int h = static_cast<int>(height() * ratio);
  if (m_dirty && m_hasScene) {
    try {
      const Vec3 centre = scene::fitBounds(m_scene).centre();
      if (!m_resetCamera && m_anchor) {
        // Follow the ship: move the camera with the fit box.
        vtkCamera* camera = m_renderer->GetActiveCamera();
        const Vec3 shift = centre - *m_anchor;
        double p[3], f[3];
        camera->GetPosition(p);
        camera->GetFocalPoint(f);
        camera->SetPosition(p[0] + shift.x(), p[1] + shift.y(), p[2] + shift.z());
        camera->SetFocalPoint(f[0] + shift.x(), f[1] + shift.y(), f[2] + shift.z());
      }
      m_painter->update(m_scene, w, h, m_resetCamera);
      m_anchor = centre;
      m_cameraFitted = m_cameraFitted || m_resetCamera;
      m_resetCamera = false;
    } catch (const std::exception&) {
      m_hasScene = false;
    }
    m_dirty = false;
  }
  vtkOpenGLState* state = m_window->GetState();
  state->Reset();
  state->Push();
  m_window->SetReadyForRendering(true);
  m_window->Render();
  m_window->SetReadyForRendering(false);
  state->Pop();
}

std::optional<Vec3> SceneView::pickHull(const QPoint& position) {
  if (!m_painter || m_painter->hullActor() == nullptr)
    return std::nullopt;
  const double ratio = devicePixelRatioF();
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.0005);
  picker->PickFromListOn();
  picker->AddPickList(m_painter->hullActor());
  const double x = position.x() * ratio;
  const double y = (height() - position.y()) * ratio;
  if (picker->Pick(x, y, 0.0, m_renderer) == 0)
    return std::nullopt;
  double p[3];
  picker->GetPickPosition(p);
  return Vec3(p[0], p[1], p[2]);
}

void SceneView::mousePressEvent(QMouseEvent* event) {
  m_pressAt = event->pos();
  m_lastAt = event->pos();
  m_dragged = false;
}

void SceneView::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & Qt::LeftButton) || !m_renderer)
    return;
  const QPoint d = event->pos() - m_lastAt;
  m_lastAt = event->pos();
  if ((event->pos() - m_pressAt).manhattanLength() > 3)
    m_dragged = true;
  // Orbit about the focal point.
  vtkCamera* camera = m_renderer->GetActiveCamera();
  m_cameraFitted = false;
  camera->Azimuth(-0.4 * d.x());
  camera->Elevation(0.4 * d.y());
  camera->OrthogonalizeViewUp();
  m_renderer->ResetCameraClippingRange();
  update();
}

void SceneView::mouseReleaseEvent(QMouseEvent* event) {
  if (m_dragged || !m_pickMode || event->button() != Qt::LeftButton)
    return;
  if (const auto point = pickHull(event->pos())) {
    setPickMode(false);
    emit pointPicked(*point);
  }
}

void SceneView::wheelEvent(QWheelEvent* event) {
  if (!m_renderer)
    return;
  vtkCamera* camera = m_renderer->GetActiveCamera();
  m_cameraFitted = false;
  const double factor = event->angleDelta().y() > 0 ? 1.1 : 1.0 / 1.1;
  if (camera->GetParallelProjection())
    camera->SetParallelScale(camera->GetParallelScale() / factor);
  else
    camera->Dolly(factor);
  m_renderer->ResetCameraClippingRange();
  update();
}

}  // namespace seaway::studio
