#pragma once
// Reads back the numbers a model or a control law saved of its run state (checkpoints: seaway
// run --checkpoint-every, --resume). Throws InputError when the checkpoint holds fewer than
// asked for (a checkpoint of another case).

#include <cstddef>

#include "seaway/error.h"

namespace seaway::system {

class RunStateReader {
 public:
  RunStateReader(const double* data, std::size_t size) : m_p(data), m_end(data + size) {}
  double next() {
    need(1);
    return *m_p++;
  }
  void next(double* out, std::size_t n) {
    need(n);
    for (std::size_t i = 0; i < n; ++i)
      out[i] = *m_p++;
  }
  bool done() const { return m_p == m_end; }

 private:
  void need(std::size_t n) const {
    if (static_cast<std::size_t>(m_end - m_p) < n)
      throw InputError("the checkpoint holds less than this case's models keep (another case?)");
  }
  const double* m_p;
  const double* m_end;
};

}  // namespace seaway::system
