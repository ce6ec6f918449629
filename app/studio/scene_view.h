#pragma once
// The 3D view: VTK drawing the render library's scene in a QOpenGLWidget (a
// vtkGenericOpenGLRenderWindow on the widget's context). Drag to orbit, wheel to zoom; in
// pick mode a click on the hull reports the point (earth frame).

#include <QOpenGLWidget>
#include <QPoint>
#include <memory>
#include <optional>

#include <vtkSmartPointer.h>

#include "seaway/frames.h"
#include "seaway/scene/scene.h"

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace seaway::render {
class ScenePainter;
}

namespace seaway::studio {

class SceneView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  // The default OpenGL format VTK needs (3.2 core profile, depth and stencil, no
  // multisampling); call before the QApplication is made.
  static void setDefaultSurfaceFormat();
  ~SceneView() override;

  // Shows the scene; with resetCamera, frames it from its camera preset (or the one chosen
  // with setCameraPreset). Without, the camera follows the ship: it moves with the centre of
  // the scene's fit box (the ship's horizontal motion, as seaway render frames it), keeping
  // the direction and distance the user gave it.
  void setScene(const scene::Scene& scene, bool resetCamera);
  // Frames the scene from a preset (bow, beam, three-quarter, underwater) from now on.
  void setCameraPreset(scene::CameraPreset preset);
  // Frames the scene again from the current preset.
  void resetView();
  // A translucent hull (opacity 0.35), so that the tanks and masses inside show.
  void setSeeThrough(bool on);
  bool seeThrough() const { return m_seeThrough; }
  // Where the ship is shown: the projection of the fit box's centre in widget coordinates
  // (y down), for checks that the view keeps the ship.
  std::optional<QPointF> shipOnScreen();
  bool hasScene() const { return m_hasScene; }
  const scene::Scene& scene() const { return m_scene; }
  // In pick mode the next click on the hull emits pointPicked instead of orbiting.
  void setPickMode(bool on);
  // Rewrites the scene's overlay and colour-bar title with tr() (setScene does it).
  void localise(scene::Scene& scene) const;
  bool pickMode() const { return m_pickMode; }
  // The hull point under a widget position, when the hull is there.
  std::optional<Vec3> pickHull(const QPoint& position);

 signals:
  void pointPicked(const seaway::Vec3& point);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> m_window;
  vtkSmartPointer<vtkRenderer> m_renderer;
  std::unique_ptr<render::ScenePainter> m_painter;
  scene::Scene m_scene;
  bool m_hasScene = false;
  bool m_dirty = false;
  bool m_resetCamera = true;
  // The camera is where the last fit put it (the user has not orbited or zoomed since): a
  // change of the view's size fits it again, so the ship stays framed as the renderer frames it.
  bool m_cameraFitted = false;
  std::optional<scene::CameraPreset> m_preset;  // chosen by the user; else the scene's
  std::optional<Vec3> m_anchor;                 // fit-box centre the camera was moved with
  bool m_pickMode = false;
  bool m_seeThrough = false;
  QPoint m_pressAt;
  QPoint m_lastAt;
  bool m_dragged = false;
};

}  // namespace seaway::studio
