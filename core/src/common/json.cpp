#include "seaway/json.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace seaway {

std::string jsonNumber(double value, int digits) {
  if (!std::isfinite(value))
    return "null";
  // %.*g, in the C locale whatever the process's (a comma locale would write 1,5).
  char buf[40];
  const auto [end, ec] =
      std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, digits);
  return ec == std::errc() ? std::string(buf, end) : std::string("null");
}

std::string jsonString(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x",
                    static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace seaway
