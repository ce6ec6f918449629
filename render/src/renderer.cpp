#include "seaway/render/renderer.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_glew.h>

#include <dlfcn.h>

#include <algorithm>

#include "fxaa.h"
#include "gl_context.h"
#include "seaway/render/scene_painter.h"

namespace seaway::render {

namespace {

constexpr int kMaxSize = 16384;

}  // namespace

BackendError::BackendError(const std::string& reason)
    : InputError(reason + " (backends in this build: " + detail::compiledBackendList() + ")"),
      m_reason(reason) {}

const char* backendName(Backend backend) {
  switch (backend) {
    case Backend::kEgl:
      return "egl";
    case Backend::kOsmesa:
      return "osmesa";
    case Backend::kGlx:
      return "glx";
    case Backend::kAuto:
    default:
      return "auto";
  }
}

Backend parseBackend(std::string_view text) {
  for (Backend b : {Backend::kAuto, Backend::kEgl, Backend::kOsmesa, Backend::kGlx}) {
    if (text == backendName(b))
      return b;
  }
  throw InputError("unknown backend '" + std::string(text) + "' (backends: auto, " +
                       detail::compiledBackendList() + ")",
                   "", 0, "--backend");
}

std::vector<Backend> compiledBackends() {
  std::vector<Backend> out;
#ifdef SEAWAY_RENDER_HAVE_EGL
  out.push_back(Backend::kEgl);
#endif
#ifdef SEAWAY_RENDER_HAVE_OSMESA
  out.push_back(Backend::kOsmesa);
#endif
#ifdef SEAWAY_RENDER_HAVE_GLX
  out.push_back(Backend::kGlx);
#endif
  return out;
}

struct Renderer::Impl {
  std::unique_ptr<detail::GlContext> context;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  std::unique_ptr<ScenePainter> painter;
  vtkSmartPointer<vtkUnsignedCharArray> pixels;
  std::string glRenderer;
  std::string vtkError;
  bool cpuFxaa = false;
  detail::Fxaa fxaa;
  int width = 0;
  int height = 0;

  void setUpWindow(const RenderOptions& options);
  void draw(Image& image, bool finish = true);
};

void Renderer::Impl::setUpWindow(const RenderOptions& options) {
  // A generic window on the context made here, rendering into VTK's own framebuffers.
  window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window->SetOwnContext(false);
  window->SetIsCurrent(true);
  window->SetReadyForRendering(true);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetForceMaximumHardwareLineWidth(1.0f);
  window->SetSize(options.width, options.height);

  // VTK asks the window to make its context current before drawing.
  vtkNew<vtkCallbackCommand> makeCurrent;
  makeCurrent->SetClientData(context.get());
  makeCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<detail::GlContext*>(client)->makeCurrent();
  });
  window->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrent);
  // Errors of the window (a failed GL initialization) are kept for the exception.
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&vtkError);
  onError->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    auto* message = static_cast<std::string*>(client);
    if (message->empty() && call != nullptr)
      *message = static_cast<const char*>(call);
  });
  window->AddObserver(vtkCommand::ErrorEvent, onError);

  // The renderer (gradient sky, plain blending of translucent geometry; FXAA is chosen once
  // the GL implementation is known) and the scene's actors in it.
  renderer = makeSceneRenderer();
  window->AddRenderer(renderer);
  painter = std::make_unique<ScenePainter>(renderer);

  pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
}

void Renderer::Impl::draw(Image& image, bool finish) {
  // Render, then read the colour buffer back (rows bottom-up) straight into the image.
  context->makeCurrent();
  window->Render();
  image.width = width;
  image.height = height;
  const std::size_t size = static_cast<std::size_t>(width) * height * 3;
  image.rgb.resize(size);
  pixels->SetNumberOfComponents(3);
  pixels->SetArray(image.rgb.data(), static_cast<vtkIdType>(size), 1);
  window->GetPixelData(0, 0, width - 1, height - 1, 0, pixels, 0);
  if (pixels->GetPointer(0) != image.rgb.data()) {
    const auto* begin = pixels->GetPointer(0);
    std::copy(begin, begin + size, image.rgb.begin());
  }
  if (cpuFxaa && finish) {
    fxaa.apply(image);
  }
}

Renderer::Renderer(const RenderOptions& options) : m_impl(std::make_unique<Impl>()) {
  if (options.width <= 0 || options.height <= 0 || options.width > kMaxSize ||
      options.height > kMaxSize) {
    throw InputError("picture size must be between 1 and " + std::to_string(kMaxSize) +
                     " pixels a side");
  }
  // The GL loader interposer must be in the executable (seaway_enable_render in CMake).
  if (dlsym(RTLD_DEFAULT, "seawayRenderGlInterposer") == nullptr) {
    throw Error(
        "this program cannot render: it was not linked with the GL loader interposer "
        "(call seaway_enable_render(<target>) in its CMakeLists.txt)");
  }
  m_impl->width = options.width;
  m_impl->height = options.height;
  m_impl->context = detail::createContext(options.backend, options.width, options.height);
  m_impl->setUpWindow(options);
  // A first, empty frame initializes GL in VTK and reports a failure now rather than later.
  Image first;
  m_impl->draw(first);
  if (!m_impl->vtkError.empty()) {
    throw BackendError(std::string("backend '") + backendName(backend()) +
                       "' failed to initialize: " + m_impl->vtkError);
  }
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  m_impl->glRenderer = name != nullptr ? name : "unknown";
  // FXAA: VTK's shader passes on a GPU; on software GL the same algorithm on the CPU after
  // reading back, at a fraction of the cost.
  const bool software = m_impl->glRenderer.find("llvmpipe") != std::string::npos ||
                        m_impl->glRenderer.find("softpipe") != std::string::npos ||
                        m_impl->glRenderer.find("swrast") != std::string::npos;
  m_impl->cpuFxaa = options.antiAliasing && software;
  m_impl->renderer->SetUseFXAA(options.antiAliasing && !software);
}

Renderer::~Renderer() {
  if (m_impl && m_impl->context) {
    m_impl->context->makeCurrent();
    m_impl->window->Finalize();
  }
}

Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

Backend Renderer::backend() const {
  return m_impl->context->backend();
}
const std::string& Renderer::glRenderer() const {
  return m_impl->glRenderer;
}
int Renderer::width() const {
  return m_impl->width;
}
int Renderer::height() const {
  return m_impl->height;
}

Image Renderer::render(const scene::Scene& scene) {
  Image image;
  render(scene, image);
  return image;
}

void Renderer::render(const scene::Scene& scene, Image& out) {
  draw(scene, out, true);
}

void Renderer::renderUnfinished(const scene::Scene& scene, Image& out) {
  draw(scene, out, false);
}

bool Renderer::cpuAntiAliasing() const {
  return m_impl->cpuFxaa;
}

void Renderer::draw(const scene::Scene& scene, Image& out, bool finish) {
  m_impl->context->makeCurrent();
  m_impl->painter->update(scene, m_impl->width, m_impl->height);
  m_impl->draw(out, finish);
  if (!m_impl->vtkError.empty()) {
    const std::string message = m_impl->vtkError;
    m_impl->vtkError.clear();
    throw Error("rendering failed: " + message);
  }
}

void Renderer::renderToPng(const scene::Scene& scene, const std::string& path) {
  writePng(render(scene), path);
}

void smoothEdges(Image& image) {
  thread_local detail::Fxaa fxaa;
  fxaa.apply(image);
}

void renderToPng(const scene::Scene& scene, const std::string& path, int width, int height,
                 Backend backend) {
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.backend = backend;
  Renderer(options).renderToPng(scene, path);
}

}  // namespace seaway::render
