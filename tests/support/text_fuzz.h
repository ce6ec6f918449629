#pragma once
// Mutation fuzzing of text inputs (ROADMAP: hardening): small random damages of a valid file,
// for tests that every reader either accepts the damaged text or refuses it with an
// InputError, never another exception, a crash or a hang.

#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway::test {

inline std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    lines.push_back(l);
  return lines;
}

inline std::string joinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines)
    out += l + "\n";
  return out;
}

// A random index below n (n > 0).
inline std::size_t pickBelow(std::mt19937& rng, std::size_t n) {
  return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
}

// One random damage of `text`.
inline std::string mutate(const std::string& text, std::mt19937& rng) {
  auto pick = [&](std::size_t n) { return pickBelow(rng, n); };
  static const std::string kChars = ":-{}[],#'\"& *!|>%@`\t\n 0123456789.eE+abcxyz";
  static const std::vector<std::string> kNumbers = {
      "0",     "-1",   "1e308", "-1e308", "1e-320", "nan",      ".nan",  "inf",
      "-.inf", "1e6",  "-0",    "2e9",    "3.5e38", "0x1F",     "1_000", "",
      "~",     "null", "true",  "1 kn",   "5 deg",  "1 parsec", "-5 s",  "1e3 rad/s"};
  std::string s = text;
  switch (pick(7)) {
    case 0:  // drop a character
      if (!s.empty())
        s.erase(pick(s.size()), 1);
      break;
    case 1:  // insert a character
      s.insert(pick(s.size() + 1), 1, kChars[pick(kChars.size())]);
      break;
    case 2: {  // delete a line
      auto lines = splitLines(s);
      if (!lines.empty())
        lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(pick(lines.size())));
      s = joinLines(lines);
      break;
    }
    case 3: {  // double a line
      auto lines = splitLines(s);
      if (!lines.empty()) {
        const std::size_t i = pick(lines.size());
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), lines[i]);
      }
      s = joinLines(lines);
      break;
    }
    case 4: {  // move a line
      auto lines = splitLines(s);
      if (lines.size() > 1) {
        const std::size_t i = pick(lines.size()), j = pick(lines.size());
        std::swap(lines[i], lines[j]);
      }
      s = joinLines(lines);
      break;
    }
    case 5: {  // replace a number by an extreme or odd value
      std::vector<std::pair<std::size_t, std::size_t>> numbers;
      for (std::size_t i = 0; i < s.size();) {
        if (std::isdigit(static_cast<unsigned char>(s[i]))) {
          std::size_t j = i;
          while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.' ||
                                  s[j] == 'e' || s[j] == '-'))
            ++j;
          numbers.emplace_back(i, j - i);
          i = j;
        } else {
          ++i;
        }
      }
      if (!numbers.empty()) {
        const auto [at, len] = numbers[pick(numbers.size())];
        s.replace(at, len, kNumbers[pick(kNumbers.size())]);
      }
      break;
    }
    default:  // cut short
      s.resize(pick(s.size() + 1));
      break;
  }
  return s;
}

struct FuzzTally {
  int accepted = 0;
  int refused = 0;
};

// `count` damaged copies of `text` (every third damaged twice) handed to `read`, which parses
// them and throws what the reader throws. An InputError must name `file` (when `file` is not
// empty) and a line inside the damaged text (or none); anything else fails the test.
inline FuzzTally fuzzReader(const std::string& text, int count, std::mt19937& rng,
                            const std::string& file,
                            const std::function<void(const std::string&)>& read) {
  FuzzTally tally;
  for (int k = 0; k < count; ++k) {
    std::string damaged = mutate(text, rng);
    if (k % 3 == 0)
      damaged = mutate(damaged, rng);
    const int lines = static_cast<int>(std::count(damaged.begin(), damaged.end(), '\n')) + 1;
    try {
      read(damaged);
      ++tally.accepted;
    } catch (const InputError& e) {
      ++tally.refused;
      if (!file.empty()) {
        EXPECT_EQ(e.file(), file) << e.what();
      }
      EXPECT_GE(e.line(), 0) << e.what();
      EXPECT_LE(e.line(), lines) << e.what() << "\n--- damaged text:\n" << damaged;
      EXPECT_FALSE(e.detail().empty());
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": not an InputError: " << e.what() << "\n--- damaged text:\n"
                    << damaged;
    }
  }
  return tally;
}

// Writes text to path (replacing it).
inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace seaway::test
