#pragma once
// The FNV-1a 64-bit hash (Fowler, Noll, Vo), the project's content hash of files (a run's
// timeseries, the files a sweep's case refers to) and of sweep entries. Private to core.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace seaway {

class Fnv1a64 {
 public:
  void add(const char* data, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      m_h ^= static_cast<unsigned char>(data[i]);
      m_h *= 1099511628211ull;
    }
  }
  void add(std::string_view s) { add(s.data(), s.size()); }
  // A value no byte has, after a field: ("ab", "c") and ("a", "bc") hash apart.
  void endField() {
    m_h ^= 0x100u;
    m_h *= 1099511628211ull;
  }
  // 16 lower-case hex digits.
  std::string hex() const {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(m_h));
    return buf;
  }

 private:
  std::uint64_t m_h = 1469598103934665603ull;
};

}  // namespace seaway
