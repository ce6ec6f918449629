#pragma once
// Writes a file through a temporary name beside it (PATH.partial), renamed over PATH by
// commit(), so an existing file survives a failure or a crash in the middle of the write.

#include <filesystem>
#include <fstream>
#include <ostream>

namespace seaway {

class AtomicFile {
 public:
  // Opens PATH.partial; throws InputError naming it when it cannot be written.
  explicit AtomicFile(std::filesystem::path path);
  std::ostream& stream() { return m_out; }
  // Closes the temporary file and renames it over PATH; throws Error if the write or the
  // rename failed.
  void commit();

 private:
  std::filesystem::path m_path, m_tmp;
  std::ofstream m_out;
};

}  // namespace seaway
