#pragma once
// Off-screen rendering of a seaway::scene::Scene with VTK (kept private to this library).
// A window factory picks the OpenGL context: EGL (surfaceless Mesa, or the first EGL device),
// OSMesa (software, on a CPU buffer) or GLX (needs an X display). Executables that render must
// be set up with the CMake function seaway_enable_render(target), which links the GL loader
// interposer into them (see the project's rendering notes).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "seaway/error.h"
#include "seaway/render/image.h"
#include "seaway/scene/scene.h"

namespace seaway::render {

// The OpenGL context behind the render window. kAuto: glx when DISPLAY is set, else egl; if
// that fails, the next of egl and osmesa.
enum class Backend { kAuto, kEgl, kOsmesa, kGlx };

// "auto", "egl", "osmesa", "glx".
const char* backendName(Backend backend);
// Throws InputError (key --backend) naming the backends for any other text.
Backend parseBackend(std::string_view text);
// The backends this build has (egl, osmesa, glx; osmesa only when built with OSMesa).
std::vector<Backend> compiledBackends();

// A backend that cannot be used here: not built in, no X display for glx, no EGL device,
// no GL 3.2 core context, or mixing OSMesa with EGL/GLX in one process. The message names the
// backend, the reason and the backends that exist. Bad input (exit status 2 at the command line).
class BackendError : public InputError {
 public:
  explicit BackendError(const std::string& reason);
  // The reason without the list of backends.
  const std::string& reason() const { return m_reason; }

 private:
  std::string m_reason;
};

struct RenderOptions {
  int width = 1280;
  int height = 720;
  Backend backend = Backend::kAuto;
  // FXAA, a post-process at a fraction of the cost of multisampling: VTK's shader passes on a
  // GPU, the same algorithm on the read-back picture with software GL (llvmpipe).
  bool antiAliasing = true;
};

// One off-screen render window with its GL context. Not thread-safe; one thread at a time.
class Renderer {
 public:
  // Throws BackendError if the backend cannot be used, InputError if the size is not positive
  // or above 16384, and seaway::Error if this executable lacks the GL loader interposer.
  explicit Renderer(const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // The backend in use (kAuto resolved) and the GL implementation ("llvmpipe (LLVM 15...)").
  Backend backend() const;
  const std::string& glRenderer() const;
  int width() const;
  int height() const;

  // Draws the scene and reads the picture back. Keeps the pipeline between calls, so a
  // sequence of scenes with the same meshes (an animation) only uploads new data.
  // Throws InputError if the scene is invalid (see scene::validate).
  Image render(const scene::Scene& scene);
  // The same into out, reusing its storage (for a stream of frames).
  void render(const scene::Scene& scene, Image& out);
  // The same without the anti-aliasing pass that software GL takes on the CPU after reading
  // back (cpuAntiAliasing(): the picture then needs render::smoothEdges to be finished), so
  // that a video writer can take that pass on a thread of its own.
  void renderUnfinished(const scene::Scene& scene, Image& out);
  bool cpuAntiAliasing() const;
  // Draws the scene and writes it as a PNG. Throws seaway::Error if the file cannot be written.
  void renderToPng(const scene::Scene& scene, const std::string& path);

 private:
  void draw(const scene::Scene& scene, Image& out, bool finish);
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

// The CPU anti-aliasing pass of a picture from Renderer::renderUnfinished (FXAA 3.11), in
// place; work buffers are kept per thread.
void smoothEdges(Image& image);

// One-shot: a Renderer of that size and backend drawing one PNG.
void renderToPng(const scene::Scene& scene, const std::string& path, int width, int height,
                 Backend backend = Backend::kAuto);

}  // namespace seaway::render
