#pragma once
// Runs a case to its end into memory, for the tests that read its recorded columns: the run is
// expected to complete (a test failure with the run's message where it stops early).

#include <gtest/gtest.h>

#include "seaway/build/run.h"
#include "seaway/case/case.h"

namespace seaway::test {

inline build::MemoryRecorder recordRun(const Case& c, const build::RunOptions& options = {},
                                       build::RunSummary* summary = nullptr) {
  build::Run run(c);
  build::MemoryRecorder rec;
  const build::RunSummary s = run.execute(rec, options);
  EXPECT_EQ(s.reason, dynamics::StopReason::kCompleted) << s.message;
  if (summary)
    *summary = s;
  return rec;
}

}  // namespace seaway::test
