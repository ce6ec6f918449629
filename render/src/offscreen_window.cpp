#include "offscreen_window.h"

#include <vtkCommand.h>
#include <vtkUnsignedCharArray.h>

#include <dlfcn.h>

#include "seaway/error.h"

namespace seaway::render::detail {

void checkPictureSize(int width, int height) {
  constexpr int kMaxSize = 16384;
  if (width <= 0 || height <= 0 || width > kMaxSize || height > kMaxSize) {
    throw InputError("picture size must be between 1 and " + std::to_string(kMaxSize) +
                     " pixels a side");
  }
}

OffscreenWindow::OffscreenWindow(Backend backend, int width, int height, const char* what)
    : m_width(width), m_height(height) {
  // The GL loader interposer must be in the executable (seaway_enable_render in CMake).
  if (dlsym(RTLD_DEFAULT, "seawayRenderGlInterposer") == nullptr) {
    throw Error(std::string("this program cannot ") + what +
                ": it was not linked with the GL loader interposer "
                "(call seaway_enable_render(<target>) in its CMakeLists.txt)");
  }
  m_context = createContext(backend, width, height);
  // A generic window on that context, as the Renderer makes it.
  m_window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  m_window->SetOwnContext(false);
  m_window->SetIsCurrent(true);
  m_window->SetReadyForRendering(true);
  m_window->SetOffScreenRendering(1);
  m_window->SetMultiSamples(0);
  m_window->SetForceMaximumHardwareLineWidth(1.0f);
  m_window->SetSize(width, height);
  m_makeCurrent->SetClientData(m_context.get());
  m_makeCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<GlContext*>(client)->makeCurrent();
  });
  m_window->AddObserver(vtkCommand::WindowMakeCurrentEvent, m_makeCurrent);
  m_onError->SetClientData(&m_error);
  m_onError->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    auto* message = static_cast<std::string*>(client);
    if (message->empty() && call != nullptr)
      *message = static_cast<const char*>(call);
  });
  m_window->AddObserver(vtkCommand::ErrorEvent, m_onError);
}

OffscreenWindow::~OffscreenWindow() {
  m_context->makeCurrent();
  m_window->Finalize();
}

Image OffscreenWindow::render(const char* what) {
  m_context->makeCurrent();
  m_window->Render();
  if (!m_error.empty()) {
    throw BackendError(std::string("backend '") + backendName(m_context->backend()) +
                       "' failed to draw the " + what + ": " + m_error);
  }
  // The colour buffer, rows bottom-up, into the image.
  Image image;
  image.width = m_width;
  image.height = m_height;
  const std::size_t size =
      static_cast<std::size_t>(m_width) * static_cast<std::size_t>(m_height) * 3;
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetNumberOfComponents(3);
  m_window->GetPixelData(0, 0, m_width - 1, m_height - 1, 0, pixels, 0);
  const auto* begin = pixels->GetPointer(0);
  image.rgb.assign(begin, begin + size);
  return image;
}

}  // namespace seaway::render::detail
