// No allocation in the integrator step: a full LAMP-2 step (body-nonlinear Froude-Krylov and
// restoring on the instantaneous wetted hull, radiation memory from the panel method's impulse
// responses, active fins with their servos under a control law, an active U-tube tank under
// its pump law, roll damping) allocates nothing once the run is under way. The count is of
// every malloc of this program (operator new and Eigen's heap both end there): this program
// replaces malloc, calloc, realloc and the aligned allocators with counting wrappers around
// glibc's own (__libc_malloc, ...), so it runs alone, not under a sanitizer.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>

#include "lamp2_controlled_case.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway_test.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SEAWAY_COUNTING_MALLOC 0
#else
#define SEAWAY_COUNTING_MALLOC 1
#endif

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
// SEAWAY_ALLOC_TRAP=1 under gdb stops at the first allocation in the counted steps (its
// backtrace names the culprit).
bool g_trap = false;
inline void counted() {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (g_trap)
      __builtin_trap();
  }
}
}  // namespace

#if SEAWAY_COUNTING_MALLOC
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t n) {
  counted();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  counted();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  counted();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  counted();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  counted();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  counted();
  void* p = __libc_memalign(alignment, n);
  if (!p)
    return 12;  // ENOMEM
  *out = p;
  return 0;
}
}
#endif

namespace seaway {
namespace {

class StepAllocation : public test::ScratchFolderTest {};

TEST_F(StepAllocation, ALamp2StepWithFinsTankAndRadiationMemoryAllocatesNothing) {
#if !SEAWAY_COUNTING_MALLOC
  GTEST_SKIP() << "the counting malloc does not run under a sanitizer";
#endif
  // The counter counts: an allocation made while counting is seen.
  g_counting = true;
  void* probe = std::malloc(64);
  g_counting = false;
  std::free(probe);
  ASSERT_EQ(g_allocations.exchange(0), 1);

  const std::string text = "name: step_allocation\n" + test::kLamp2ControlledShip + R"(
control:
  - {type: feedback, name: fins, gains: {roll_rate: -4 s}, outputs: [fin.angle]}
simulation: {duration: 30 s, dt: 0.1 s, integrator: rk4, dofs: [heave, roll, pitch]}
)";
  const Case c = parseCase(text, path("step_allocation.yaml"));
  build::Run run(c);
  // The model has what the test is about.
  std::vector<std::string> names;
  for (const system::ModelSlot& slot : run.built().model->forces)
    names.push_back(slot.model->name());
  for (const char* expected :
       {"pressure (body-nonlinear Froude-Krylov)", "radiation (impulse response memory)", "control",
        "appendages", "U-tube tank tank"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  dynamics::Simulator& sim = run.simulator();
  system::State& state = run.state();
  // Under way: the first steps may size what they keep (the memory's history is sized at
  // the build; nothing here should grow, but the count starts after them).
  for (int i = 0; i < 5; ++i)
    ASSERT_TRUE(sim.step(state, 0.1).ok);
  g_allocations = 0;
  g_trap = std::getenv("SEAWAY_ALLOC_TRAP") != nullptr;
  g_counting = true;
  bool ok = true;
  for (int i = 0; i < 50 && ok; ++i)
    ok = sim.step(state, 0.1).ok;
  g_counting = false;
  ASSERT_TRUE(ok);
  EXPECT_EQ(g_allocations.load(), 0) << "allocations in 50 steps";
  // The run moved: the steps were not empty.
  EXPECT_GT(std::abs(state.x[kRoll]) + std::abs(state.x[kHeave]), 0.0);
}

}  // namespace
}  // namespace seaway
