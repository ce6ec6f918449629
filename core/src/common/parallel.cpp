#include "seaway/parallel.h"

#include <algorithm>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace seaway {

int loopThreads() {
#if defined(_OPENMP)
  return std::max(1, omp_get_max_threads());
#else
  return 1;
#endif
}

void setLoopThreads(int n) {
#if defined(_OPENMP)
  omp_set_num_threads(std::max(1, n));
#else
  (void)n;
#endif
}

namespace {
thread_local int t_stageThreads = 1;
}

int stageThreads() {
  return t_stageThreads;
}

void setStageThreads(int n) {
#if defined(_OPENMP)
  t_stageThreads = std::max(1, n);
#else
  (void)n;
#endif
}

bool haveLoopThreads() {
#if defined(_OPENMP)
  return true;
#else
  return false;
#endif
}

}  // namespace seaway
