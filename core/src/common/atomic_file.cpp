#include "seaway/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <locale>
#include <system_error>
#include <vector>

#include "seaway/error.h"

namespace seaway {
namespace {

std::string reason(int err) {
  return err != 0 ? std::string(": ") + std::strerror(err) : std::string();
}

// fsync of a file or directory by path; the errno of the failure, else 0.
int syncPath(const std::filesystem::path& p, bool directory) {
  const int fd = ::open(p.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0)
    return errno;
  const int rc = ::fsync(fd);
  const int err = rc != 0 ? errno : 0;
  ::close(fd);
  return err;
}

}  // namespace

class AtomicFile::Buffer : public std::streambuf {
 public:
  explicit Buffer(int fd) : m_fd(fd), m_data(1 << 16) {
    setp(m_data.data(), m_data.data() + m_data.size());
  }
  ~Buffer() override { close(); }
  // The first failure's errno (0: none).
  int error() const { return m_error; }
  // Writes what is buffered, syncs the file to the disk and closes it; false on a failure.
  bool finish() {
    const bool ok = drain() && m_fd >= 0 && (::fsync(m_fd) == 0 || keep(errno));
    return close() && ok && m_error == 0;
  }

 protected:
  int overflow(int c) override {
    if (!drain())
      return traits_type::eof();
    if (c != traits_type::eof()) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool keep(int err) {
    if (m_error == 0)
      m_error = err != 0 ? err : EIO;
    return false;
  }
  bool drain() {
    if (m_error != 0 || m_fd < 0)
      return false;
    const char* p = pbase();
    while (p < pptr()) {
      const ssize_t n = ::write(m_fd, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR)
        continue;
      if (n <= 0)
        return keep(errno);
      p += n;
    }
    setp(m_data.data(), m_data.data() + m_data.size());
    return true;
  }
  bool close() {
    if (m_fd < 0)
      return true;
    const int rc = ::close(m_fd);
    m_fd = -1;
    return rc == 0 || keep(errno);
  }
  int m_fd;
  std::vector<char> m_data;
  int m_error = 0;
};

AtomicFile::AtomicFile(std::filesystem::path path) : AtomicFile(std::move(path), ".partial") {}

AtomicFile::AtomicFile(std::filesystem::path path, const std::string& temporarySuffix)
    : m_path(std::move(path)), m_tmp(m_path.string() + temporarySuffix) {
  // A folder in the way is the user's mistake, said before anything is written (the rename
  // would fail only after the whole file was written beside it).
  std::error_code ec;
  if (std::filesystem::is_directory(m_path, ec))
    throw InputError("is a folder, not a file to write", m_path.string());
  const int fd = ::open(m_tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw InputError("cannot write" + reason(errno), m_path.string());
  m_buffer = std::make_unique<Buffer>(fd);
  m_out = std::make_unique<std::ostream>(m_buffer.get());
  m_out->imbue(std::locale::classic());
}

AtomicFile::~AtomicFile() {
  if (m_done)
    return;
  m_out.reset();
  m_buffer.reset();
  std::error_code ec;
  std::filesystem::remove(m_tmp, ec);
}

void AtomicFile::commit() {
  m_done = true;
  auto fail = [&](const std::string& what, int err) {
    std::error_code ec;
    std::filesystem::remove(m_tmp, ec);
    throw Error(what + " " + m_path.string() + reason(err));
  };
  m_out->flush();
  const bool written = m_buffer->finish() && !m_out->fail();
  if (!written)
    fail("cannot write", m_buffer->error());
  std::error_code ec;
  std::filesystem::rename(m_tmp, m_path, ec);
  if (ec)
    fail("cannot rename " + m_tmp.string() + " to", ec.value());
  // The rename itself reaches the disk with the folder's entry.
  const std::filesystem::path folder =
      m_path.has_parent_path() ? m_path.parent_path() : std::filesystem::path(".");
  syncPath(folder, true);
}

void refuseOverwritingInput(const std::filesystem::path& output,
                            const std::vector<std::filesystem::path>& inputs,
                            const std::string& key) {
  std::error_code ec;
  for (const std::filesystem::path& in : inputs) {
    if (std::filesystem::exists(output, ec) && std::filesystem::equivalent(output, in, ec)) {
      throw InputError("is the input " + in.string() + ": refusing to write over it",
                       output.string(), 0, key);
    }
  }
}

}  // namespace seaway
