// libFuzzer target: a roll record (seaway::analysis::parseRollRecord) and, for a record it
// accepts, the decay analysis and fit of `seaway roll-decay fit` (analyseRollDecay,
// fitRollDecay). Seeds: tests/data/reference roll-decay tables.

#include <cstdint>
#include <sstream>

#include "fuzz_support.h"
#include "seaway/analysis/roll_decay.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return seaway::fuzz::guarded([&] {
    std::istringstream in{std::string(seaway::fuzz::asText(data, size))};
    const seaway::analysis::RollRecord record = seaway::analysis::parseRollRecord(in, "roll.csv");
    if (record.time.size() <= 20000) {
      (void)seaway::analysis::analyseRollDecay(record);
      (void)seaway::analysis::fitRollDecay(record);
    }
  });
}
