#pragma once
// The one way Seaway writes a file: through a temporary name beside it (PATH.partial), flushed
// to the disk and renamed over PATH by commit(), so that an existing file survives a failure,
// a full disk or a kill in the middle of the write; a failed or abandoned write removes its
// temporary file. Numbers written through stream() are in the C locale ('.' decimals) whatever
// the process's locale.

#include <filesystem>
#include <memory>
#include <ostream>
#include <streambuf>
#include <string>
#include <vector>

namespace seaway {

class AtomicFile {
 public:
  // Opens PATH.partial; throws InputError naming it (and the system's reason) when it cannot
  // be written.
  explicit AtomicFile(std::filesystem::path path);
  // The same with the temporary named PATH + suffix: unique per writer where several processes
  // may write the same file at once (a sweep's result, computed twice by two engines).
  AtomicFile(std::filesystem::path path, const std::string& temporarySuffix);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ostream& stream() { return *m_out; }
  // Flushes, syncs and closes the temporary file and renames it over PATH; throws Error with
  // the system's reason ("No space left on device") if any of it failed, removing the
  // temporary file.
  void commit();
  const std::filesystem::path& path() const { return m_path; }

 private:
  class Buffer;  // writes to a POSIX descriptor and keeps the errno of a failed write
  std::filesystem::path m_path, m_tmp;
  std::unique_ptr<Buffer> m_buffer;
  std::unique_ptr<std::ostream> m_out;
  bool m_done = false;
};

// Throws InputError (naming `key`) when `output` is one of the `inputs` (the same file, by any
// path): a command must not write its results over the file it reads.
void refuseOverwritingInput(const std::filesystem::path& output,
                            const std::vector<std::filesystem::path>& inputs,
                            const std::string& key);

}  // namespace seaway
