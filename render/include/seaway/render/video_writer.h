#pragma once
// Video of a sequence of scenes: .mp4 (H.264, yuv420p) through the ffmpeg program fed raw RGB
// frames on a pipe, or .ogv (Theora) through VTK's writer.

#include <memory>
#include <string>

#include "seaway/render/image.h"
#include "seaway/render/renderer.h"
#include "seaway/scene/scene.h"

namespace seaway::render {

class VideoWriter {
 public:
  VideoWriter();
  // Closes an open video; errors at that point are dropped (call close() to see them).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Starts a video of width x height at fps frames per second; the format comes from the
  // extension (.mp4 or .ogv); an odd size is padded by one pixel for mp4. Throws InputError
  // for another extension, a size that is not positive or fps outside (0, 240]; BackendError
  // as Renderer does; seaway::Error if ffmpeg cannot be started.
  void open(const std::string& path, int width, int height, double fps,
            Backend backend = Backend::kAuto);
  bool isOpen() const;
  // Renders a scene as the next frame. Throws seaway::Error if the encoder has failed.
  void addFrame(const scene::Scene& scene);
  // Adds a picture rendered elsewhere; throws InputError if its size is not the video's.
  void addFrame(const Image& image);
  int frameCount() const;
  // The renderer drawing the frames (valid while open).
  Renderer& renderer();
  // Finishes the file. Throws seaway::Error if the encoder fails (ffmpeg's exit status and
  // its last message).
  void close();

 private:
  void writeFrame(const Image& image, bool smooth);
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace seaway::render
