// libFuzzer target: a measured wave record (seaway::waves::readElevationCsv) and, for a record
// it accepts, its components (measuredComponents, what a case with `waves.type: measured`
// builds). Seeds: resources/waves/*.csv.

#include <cstdint>

#include "fuzz_support.h"
#include "seaway/waves/measured_sea.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      seaway::fuzz::writeScratch("waves.csv", seaway::fuzz::asText(data, size));
  return seaway::fuzz::guarded([&] {
    const seaway::waves::ElevationRecord record = seaway::waves::readElevationCsv(path);
    if (record.time.size() <= 65536)
      (void)seaway::waves::measuredComponents(record, seaway::waves::MeasuredSeaParams{});
  });
}
