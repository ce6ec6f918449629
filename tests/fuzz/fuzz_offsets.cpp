// libFuzzer target: the section-offsets reader (seaway::geometry::parseSectionOffsets) and,
// for offsets it accepts, the hull built from them (makeOffsetsHull) at 60 % of the highest
// point above the base line with 200 panels. Seeds: resources/hulls/*offsets*.csv.

#include <algorithm>
#include <cstdint>

#include "fuzz_support.h"
#include "seaway/geometry/offsets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return seaway::fuzz::guarded([&] {
    namespace g = seaway::geometry;
    const g::SectionOffsets offsets =
        g::parseSectionOffsets(seaway::fuzz::asText(data, size), "offsets.csv");
    double top = 0.0;
    for (const g::OffsetSection& s : offsets.sections)
      for (const double z : s.z)
        top = std::max(top, z);
    (void)g::makeOffsetsHull(offsets, 0.6 * top, 200);
  });
}
