#pragma once
// Shared parts of the libFuzzer targets (tests/fuzz, see its CMakeLists.txt and
// packaging/fuzz.sh). A target feeds the bytes to one reader; the reader may accept them or
// refuse them with seaway::InputError (what the command line turns into exit status 2).
// Anything else is a finding: another exception aborts here with its message, and a crash,
// a sanitizer report, a leak, a hang (-timeout) or a runaway allocation (-rss_limit_mb) is
// caught by libFuzzer itself.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "seaway/error.h"

namespace seaway::fuzz {

// The bytes as text.
inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Splits at NUL bytes: a target that reads several files (or a file and overrides) takes them
// from one input in that order; a missing part is empty.
inline std::vector<std::string> splitParts(std::string_view text, std::size_t parts) {
  std::vector<std::string> out;
  while (out.size() + 1 < parts) {
    const std::size_t nul = text.find('\0');
    if (nul == std::string_view::npos)
      break;
    out.emplace_back(text.substr(0, nul));
    text.remove_prefix(nul + 1);
  }
  out.emplace_back(text);
  out.resize(parts);
  return out;
}

// A folder of this process's own for the files a reader opens by name.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("seaway-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// Writes bytes to NAME in the scratch folder and returns its path.
inline std::string writeScratch(const std::string& name, std::string_view bytes) {
  const std::filesystem::path path = scratchDir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path.string();
}

// Runs one reader: InputError is an answer, any other exception a finding.
template <class F>
int guarded(F&& reader) {
  try {
    reader();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: exception other than InputError: %s\n", e.what());
    std::abort();
  }
  return 0;
}

}  // namespace seaway::fuzz
