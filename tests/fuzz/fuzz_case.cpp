// libFuzzer target: the case parser with overrides (seaway::parseCase). The input is the
// case text, then, after each NUL byte, one "dotted.key=value" override (up to four).
// Seeds: resources/cases/*.yaml.

#include <cstdint>

#include "fuzz_support.h"
#include "seaway/case/case.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts =
      seaway::fuzz::splitParts(seaway::fuzz::asText(data, size), 5);
  std::vector<std::string> overrides;
  for (std::size_t i = 1; i < parts.size(); ++i)
    if (!parts[i].empty())
      overrides.push_back(parts[i]);
  // Relative paths in the case (hull meshes, records) resolve beside this name, in a folder
  // that holds nothing, so they are refused as missing rather than read from the disk.
  const std::string path = (seaway::fuzz::scratchDir() / "case.yaml").string();
  return seaway::fuzz::guarded([&] { (void)seaway::parseCase(parts[0], path, overrides); });
}
