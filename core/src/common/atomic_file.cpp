#include "seaway/atomic_file.h"

#include <system_error>

#include "seaway/error.h"

namespace seaway {

AtomicFile::AtomicFile(std::filesystem::path path)
    : m_path(std::move(path)), m_tmp(m_path.string() + ".partial") {
  m_out.open(m_tmp, std::ios::binary | std::ios::trunc);
  if (!m_out)
    throw InputError("cannot write", m_tmp.string());
}

void AtomicFile::commit() {
  m_out.close();
  if (!m_out)
    throw Error("cannot write " + m_tmp.string());
  std::error_code ec;
  std::filesystem::rename(m_tmp, m_path, ec);
  if (ec)
    throw Error("cannot rename " + m_tmp.string() + " to " + m_path.string() + ": " + ec.message());
}

}  // namespace seaway
