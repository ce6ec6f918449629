// libFuzzer target: the WAMIT reader (seaway::hydro::readWamit) on PREFIX.1, PREFIX.3 and
// PREFIX.hst taken from the input in that order, separated by NUL bytes; an empty part is a
// missing file. Seeds: `seaway bem` output of a small box.

#include <cstdint>
#include <filesystem>

#include "fuzz_support.h"
#include "seaway/hydro/wamit.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts =
      seaway::fuzz::splitParts(seaway::fuzz::asText(data, size), 3);
  const char* extensions[] = {".1", ".3", ".hst"};
  const std::filesystem::path prefix = seaway::fuzz::scratchDir() / "body";
  for (int i = 0; i < 3; ++i) {
    const std::string name = "body" + std::string(extensions[i]);
    if (parts[static_cast<std::size_t>(i)].empty())
      std::filesystem::remove(seaway::fuzz::scratchDir() / name);
    else
      seaway::fuzz::writeScratch(name, parts[static_cast<std::size_t>(i)]);
  }
  return seaway::fuzz::guarded(
      [&] { (void)seaway::hydro::readWamit(prefix.string(), 1025.0, 9.81, 10.0); });
}
