#include "seaway/render/video_writer.h"

#include <vtkImageData.h>
#include <vtkOggTheoraWriter.h>
#include <vtkSmartPointer.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

extern char** environ;

namespace seaway::render {

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The last lines of a file (ffmpeg's messages), trimmed.
std::string tailOf(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r'))
    s.pop_back();
  if (s.size() > 600)
    s = "..." + s.substr(s.size() - 600);
  return s;
}

// Writes all bytes to fd with SIGPIPE blocked, so a dead reader gives EPIPE, not a signal.
bool writeAll(int fd, const std::uint8_t* data, std::size_t size) {
  sigset_t pipeSet;
  sigset_t previous;
  sigemptyset(&pipeSet);
  sigaddset(&pipeSet, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipeSet, &previous);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      ok = false;
      break;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  // A SIGPIPE raised while blocked is taken off the pending set before unblocking.
  if (!ok && errno == EPIPE) {
    const timespec zero{0, 0};
    sigtimedwait(&pipeSet, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return ok;
}

// An encoder: takes bottom-up RGB frames of the video's size.
class Encoder {
 public:
  virtual ~Encoder() = default;
  // smooth: the frame still needs the CPU anti-aliasing pass (Renderer::renderUnfinished).
  virtual void write(const Image& frame, bool smooth) = 0;
  virtual void finish() = 0;
};

// H.264 through the ffmpeg program reading raw RGB on its standard input.
class FfmpegEncoder final : public Encoder {
 public:
  FfmpegEncoder(const std::string& path, int width, int height, double fps) : m_path(path) {
    // ffmpeg's messages go to a temporary file, read back when it fails.
    std::string logTemplate = "/tmp/seaway-ffmpeg-XXXXXX";
    const int logFd = mkstemp(logTemplate.data());
    if (logFd < 0)
      throw Error("cannot make a temporary file for ffmpeg's messages");
    m_log = logTemplate;

    int pipeFds[2];
    if (pipe2(pipeFds, O_CLOEXEC) != 0) {
      ::close(logFd);
      throw Error("cannot make a pipe to ffmpeg");
    }
    std::ostringstream size;
    size << width << "x" << height;
    std::ostringstream rate;
    rate.precision(10);
    rate << fps;
    // GL rows are bottom-up; yuv420p needs even sizes.
    std::string filter = "vflip";
    if (width % 2 != 0 || height % 2 != 0)
      filter += ",pad=ceil(iw/2)*2:ceil(ih/2)*2";
    std::vector<std::string> args{
        "ffmpeg",   "-hide_banner", "-loglevel",  "error",       "-y",       "-f",
        "rawvideo", "-pix_fmt",     "rgb24",      "-video_size", size.str(), "-framerate",
        rate.str(), "-i",           "pipe:0",     "-vf",         filter,     "-c:v",
        "libx264",  "-preset",      "superfast",  "-crf",        "20",       "-pix_fmt",
        "yuv420p",  "-movflags",    "+faststart", path};
    std::vector<char*> argv;
    for (std::string& a : args)
      argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipeFds[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, logFd, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, logFd, STDERR_FILENO);
    const int rc = posix_spawnp(&m_pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipeFds[0]);
    ::close(logFd);
    if (rc != 0) {
      ::close(pipeFds[1]);
      std::remove(m_log.c_str());
      throw Error(std::string("cannot start ffmpeg (needed for .mp4): ") + std::strerror(rc));
    }
    m_fd = pipeFds[1];
  }

  ~FfmpegEncoder() override {
    stopWriting();
    if (m_fd >= 0)
      ::close(m_fd);
    if (m_pid > 0) {
      int status = 0;
      waitpid(m_pid, &status, 0);
    }
    std::remove(m_log.c_str());
  }

  // The frame is copied into a queue that a thread of its own finishes (the CPU anti-aliasing
  // pass) and writes to ffmpeg, up to kQueued frames behind: drawing the next frame overlaps
  // the pass and ffmpeg's reading of this one (with both in line, each frame waited for them:
  // 23 frames a second where 28 to 31 now, BM_VideoExport).
  void write(const Image& frame, bool smooth) override {
    std::unique_lock<std::mutex> lock(m_mutex);
    if (!m_thread.joinable() && !m_broken)
      m_thread = std::thread([this] { writeFrames(); });
    m_cv.wait(lock, [&] { return m_broken || m_queue.size() < kQueued; });
    if (m_broken || m_fd < 0) {
      lock.unlock();
      stopWriting();
      fail("ffmpeg stopped reading frames");
    }
    Queued q;
    if (!m_free.empty()) {
      q.image = std::move(m_free.back());
      m_free.pop_back();
    }
    q.image.width = frame.width;
    q.image.height = frame.height;
    q.image.rgb.assign(frame.rgb.begin(), frame.rgb.end());
    q.smooth = smooth;
    m_queue.push_back(std::move(q));
    m_cv.notify_all();
  }

  void finish() override {
    stopWriting();
    const bool broken = m_broken;
    if (m_fd >= 0)
      ::close(m_fd);
    m_fd = -1;
    fail(broken ? "ffmpeg stopped reading frames" : "");
  }

 private:
  // Waits for ffmpeg; throws unless it exited with status 0 (and always when why is given).
  void fail(const std::string& why) {
    int status = 0;
    if (m_pid > 0) {
      while (waitpid(m_pid, &status, 0) < 0 && errno == EINTR) {
      }
      m_pid = -1;
    }
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (ok && why.empty())
      return;
    std::ostringstream message;
    message << "writing '" << m_path << "' failed: " << (why.empty() ? "ffmpeg" : why);
    if (WIFEXITED(status)) {
      message << " (ffmpeg exit status " << WEXITSTATUS(status) << ")";
    } else if (WIFSIGNALED(status)) {
      message << " (ffmpeg killed by signal " << WTERMSIG(status) << ")";
    }
    const std::string log = tailOf(m_log);
    if (!log.empty())
      message << ": " << log;
    throw Error(message.str());
  }

  // The writing thread: the queued frames in order, until told to stop and the queue is empty
  // (or a write fails: ffmpeg gone).
  void writeFrames() {
    std::unique_lock<std::mutex> lock(m_mutex);
    for (;;) {
      m_cv.wait(lock, [&] { return m_stopping || !m_queue.empty(); });
      if (m_queue.empty())
        return;
      Queued q = std::move(m_queue.front());
      m_queue.pop_front();
      lock.unlock();
      if (q.smooth)
        smoothEdges(q.image);
      const bool ok = !m_broken && writeAll(m_fd, q.image.rgb.data(), q.image.rgb.size());
      lock.lock();
      if (!ok) {
        m_broken = true;
        m_queue.clear();
      }
      m_free.push_back(std::move(q.image));
      m_cv.notify_all();
    }
  }
  // Writes what is queued and ends the thread.
  void stopWriting() {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_stopping = true;
    }
    m_cv.notify_all();
    if (m_thread.joinable())
      m_thread.join();
  }

  static constexpr std::size_t kQueued = 3;
  std::string m_path;
  std::string m_log;
  pid_t m_pid = -1;
  int m_fd = -1;
  std::thread m_thread;
  std::mutex m_mutex;
  std::condition_variable m_cv;
  struct Queued {
    Image image;
    bool smooth = false;
  };
  std::deque<Queued> m_queue;
  std::vector<Image> m_free;
  bool m_stopping = false;
  bool m_broken = false;
};

// Theora in Ogg through VTK's writer.
class TheoraEncoder final : public Encoder {
 public:
  TheoraEncoder(const std::string& path, int width, int height, double fps) : m_path(path) {
    m_frame = vtkSmartPointer<vtkImageData>::New();
    m_frame->SetDimensions(width, height, 1);
    m_frame->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    m_writer = vtkSmartPointer<vtkOggTheoraWriter>::New();
    m_writer->SetFileName(path.c_str());
    m_writer->SetInputData(m_frame);
    m_writer->SetRate(std::max(1, static_cast<int>(std::lround(fps))));
    m_writer->SetQuality(2);
    m_writer->SetSubsampling(1);
    m_writer->Start();
    check();
  }
  ~TheoraEncoder() override {
    if (!m_finished)
      m_writer->End();
  }

  void write(const Image& frame, bool smooth) override {
    if (smooth) {
      m_smoothed = frame;
      smoothEdges(m_smoothed);
    }
    const Image& shown = smooth ? m_smoothed : frame;
    std::memcpy(m_frame->GetScalarPointer(), shown.rgb.data(), shown.rgb.size());
    m_frame->Modified();
    m_writer->Write();
    check();
  }
  void finish() override {
    m_finished = true;
    m_writer->End();
    check();
  }

 private:
  void check() const {
    if (m_writer->GetError() != 0)
      throw Error("writing '" + m_path + "' failed (Ogg Theora)");
  }

  std::string m_path;
  vtkSmartPointer<vtkImageData> m_frame;
  Image m_smoothed;  // a frame after its anti-aliasing pass
  vtkSmartPointer<vtkOggTheoraWriter> m_writer;
  bool m_finished = false;
};

}  // namespace

struct VideoWriter::Impl {
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<Encoder> encoder;
  Image frame;
  int width = 0;
  int height = 0;
  int frames = 0;
};

VideoWriter::VideoWriter() : m_impl(std::make_unique<Impl>()) {}

VideoWriter::~VideoWriter() {
  if (isOpen()) {
    try {
      close();
    } catch (const std::exception&) {
      // The destructor cannot report; close() is the place to see errors.
    }
  }
}

void VideoWriter::open(const std::string& path, int width, int height, double fps,
                       Backend backend) {
  if (isOpen())
    close();
  const std::string ext = lower(path);
  const bool mp4 = endsWith(ext, ".mp4");
  const bool ogv = endsWith(ext, ".ogv");
  if (!mp4 && !ogv)
    throw InputError("video files are .mp4 or .ogv", path);
  if (width <= 0 || height <= 0)
    throw InputError("video size must be positive", path);
  if (!(fps > 0.0 && fps <= 240.0))
    throw InputError("frame rate must be in (0, 240]", path);
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.backend = backend;
  auto renderer = std::make_unique<Renderer>(options);
  if (mp4) {
    m_impl->encoder = std::make_unique<FfmpegEncoder>(path, width, height, fps);
  } else {
    m_impl->encoder = std::make_unique<TheoraEncoder>(path, width, height, fps);
  }
  m_impl->renderer = std::move(renderer);
  m_impl->width = width;
  m_impl->height = height;
  m_impl->frames = 0;
}

bool VideoWriter::isOpen() const {
  return m_impl->encoder != nullptr;
}

void VideoWriter::addFrame(const scene::Scene& scene) {
  if (!isOpen())
    throw Error("the video is not open");
  const bool smooth = m_impl->renderer->cpuAntiAliasing();
  if (smooth)
    m_impl->renderer->renderUnfinished(scene, m_impl->frame);
  else
    m_impl->renderer->render(scene, m_impl->frame);
  writeFrame(m_impl->frame, smooth);
}

void VideoWriter::addFrame(const Image& image) {
  writeFrame(image, false);
}

void VideoWriter::writeFrame(const Image& image, bool smooth) {
  if (!isOpen())
    throw Error("the video is not open");
  if (image.width != m_impl->width || image.height != m_impl->height ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw InputError("frame size " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " is not the video's " +
                     std::to_string(m_impl->width) + "x" + std::to_string(m_impl->height));
  }
  try {
    m_impl->encoder->write(image, smooth);
  } catch (...) {
    m_impl->encoder.reset();
    m_impl->renderer.reset();
    throw;
  }
  ++m_impl->frames;
}

int VideoWriter::frameCount() const {
  return m_impl->frames;
}

Renderer& VideoWriter::renderer() {
  if (!m_impl->renderer)
    throw Error("the video is not open");
  return *m_impl->renderer;
}

void VideoWriter::close() {
  if (!isOpen())
    return;
  std::unique_ptr<Encoder> encoder = std::move(m_impl->encoder);
  m_impl->renderer.reset();
  encoder->finish();
}

}  // namespace seaway::render
