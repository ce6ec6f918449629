#pragma once
// A VTK render window on one of our off-screen GL contexts, for the 2D pictures (plots, polar
// diagrams): the generic window made current through the context, VTK's first error kept, and
// the colour buffer read back into an Image.

#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <string>

#include "gl_context.h"
#include "seaway/render/image.h"
#include "seaway/render/renderer.h"

namespace seaway::render::detail {

// Throws InputError unless 1 <= width, height <= 16384.
void checkPictureSize(int width, int height);

class OffscreenWindow {
 public:
  // Throws seaway::Error when the program lacks the GL loader interposer (what it cannot
  // draw, `what`: "plot"), BackendError when the backend cannot be used.
  OffscreenWindow(Backend backend, int width, int height, const char* what);
  ~OffscreenWindow();
  OffscreenWindow(const OffscreenWindow&) = delete;
  OffscreenWindow& operator=(const OffscreenWindow&) = delete;

  vtkGenericOpenGLRenderWindow* window() { return m_window; }
  // Renders and reads the picture back; throws BackendError with VTK's first error.
  Image render(const char* what);

 private:
  std::unique_ptr<GlContext> m_context;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> m_window;
  vtkNew<vtkCallbackCommand> m_makeCurrent;
  vtkNew<vtkCallbackCommand> m_onError;
  std::string m_error;
  int m_width, m_height;
};

}  // namespace seaway::render::detail
