#pragma once
// Draws a seaway::scene::Scene into a VTK renderer owned by someone else: the off-screen
// Renderer of this library uses it, and so can a front end that hosts VTK in its own window
// (a vtkGenericOpenGLRenderWindow on a toolkit's GL context). This header needs VTK's headers;
// it names no GUI toolkit.

#include <memory>

#include <vtkSmartPointer.h>

#include "seaway/scene/scene.h"

class vtkActor;
class vtkRenderer;

namespace seaway::render {

// A vtkRenderer with the scene look of this library: gradient sky and plain alpha blending of
// the translucent water (no order-independent translucency).
vtkSmartPointer<vtkRenderer> makeSceneRenderer();

// The actors of one scene in one renderer, kept between updates so that an animation only
// uploads new data. Not thread-safe; use it on the thread that renders.
class ScenePainter {
 public:
  // Adds the painter's actors (meshes, lines, markers, colour bar, text) to renderer, which
  // must outlive the painter.
  explicit ScenePainter(vtkRenderer* renderer);
  ~ScenePainter();
  ScenePainter(const ScenePainter&) = delete;
  ScenePainter& operator=(const ScenePainter&) = delete;

  // Shows scene in a view of width x height pixels (text and colour bar sizes follow the
  // height); with placeCamera, frames the scene's fit box from its camera preset.
  // Throws InputError if the scene is invalid (see scene::validate).
  void update(const scene::Scene& scene, int width, int height, bool placeCamera = true);
  // The actor of the first mesh with the hull role (for picking a point on the hull), or null.
  vtkActor* hullActor() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace seaway::render
