#include "command.h"

#include <algorithm>
#include <cmath>

#include "seaway/error.h"
#include "seaway/units.h"

namespace seaway::cli {

Args::Args(std::vector<std::string> tokens, std::string command) : m_command(std::move(command)) {
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    if (t.size() > 2 && t.rfind("--", 0) == 0) {
      const std::string body = t.substr(2);
      const auto eq = body.find('=');
      if (eq != std::string::npos) {
        m_options.emplace(body.substr(0, eq), body.substr(eq + 1));
      } else if (i + 1 < tokens.size() &&
                 !(tokens[i + 1].size() > 2 && tokens[i + 1].rfind("--", 0) == 0)) {
        m_options.emplace(body, tokens[i + 1]);
        ++i;
      } else {
        m_options.emplace(body, std::nullopt);
      }
    } else {
      m_positionals.push_back(t);
    }
  }
}

std::optional<std::string> Args::value(const std::string& name) {
  auto range = m_options.equal_range(name);
  if (range.first == range.second)
    return std::nullopt;
  m_used.insert(name);
  auto last = range.first;
  for (auto it = range.first; it != range.second; ++it)
    last = it;
  if (!last->second)
    throw InputError("option needs a value", "", 0, "--" + name);
  return last->second;
}

std::string Args::valueOr(const std::string& name, const std::string& fallback) {
  auto v = value(name);
  return v ? *v : fallback;
}

std::string Args::required(const std::string& name) {
  auto v = value(name);
  if (!v)
    throw InputError("required option is missing", "", 0, "--" + name);
  return *v;
}

std::vector<std::string> Args::values(const std::string& name) {
  std::vector<std::string> out;
  auto range = m_options.equal_range(name);
  for (auto it = range.first; it != range.second; ++it) {
    m_used.insert(name);
    if (!it->second)
      throw InputError("option needs a value", "", 0, "--" + name);
    out.push_back(*it->second);
  }
  return out;
}

std::optional<double> Args::number(const std::string& name, int quantity) {
  auto v = value(name);
  if (!v)
    return std::nullopt;
  try {
    return parseQuantity(*v, static_cast<Quantity>(quantity));
  } catch (const InputError& e) {
    throw InputError(e.detail(), "", 0, "--" + name);
  }
}

int Args::integer(const std::string& name, int fallback, int lo, int hi) {
  const auto v = number(name);
  if (!v)
    return fallback;
  if (!(*v >= lo && *v <= hi) || std::floor(*v) != *v) {
    throw InputError(
        "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi), "", 0,
        "--" + name);
  }
  return static_cast<int>(*v);
}

bool Args::flag(const std::string& name) {
  auto range = m_options.equal_range(name);
  if (range.first == range.second)
    return false;
  m_used.insert(name);
  for (auto it = range.first; it != range.second; ++it) {
    // A flag swallowed a positional ("--json FILE"): give it back.
    if (it->second)
      m_positionals.push_back(*it->second);
  }
  return true;
}

std::string Args::positional(std::size_t i, const std::string& what) const {
  if (i >= m_positionals.size())
    throw InputError("missing " + what, "", 0, m_command);
  m_positionalsRead = std::max(m_positionalsRead, i + 1);
  return m_positionals[i];
}

const std::vector<std::string>& Args::positionals() const {
  m_positionalsRead = m_positionals.size();
  return m_positionals;
}

void Args::finish() const {
  if (m_positionals.size() > m_positionalsRead) {
    throw InputError("unexpected argument '" + m_positionals[m_positionalsRead] + "' (see seaway " +
                         m_command + " --help)",
                     "", 0, m_command);
  }
  for (const auto& [name, v] : m_options) {
    if (!m_used.count(name)) {
      throw InputError(
          "unknown option for '" + m_command + "' (see seaway " + m_command + " --help)", "", 0,
          "--" + name);
    }
  }
}

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> commands;
  return commands;
}

// Comma-separated numbers; InputError names the option.
std::vector<double> parseNumberList(const std::string& text, const std::string& key) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    try {
      std::size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size())
        throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError("not a number: '" + item + "'", "", 0, key);
    }
    start = end + 1;
  }
  return out;
}

std::vector<double> parseQuantityList(const std::string& text, int quantity,
                                      const std::string& key) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    try {
      out.push_back(
          parseQuantity(text.substr(start, end - start), static_cast<Quantity>(quantity)));
    } catch (const InputError& e) {
      throw InputError(e.detail(), "", 0, key);
    }
    start = end + 1;
  }
  return out;
}

geometry::StaticWave parseStaticWave(const std::string& text, const std::string& key) {
  const std::vector<double> parts =
      parseQuantityList(text, static_cast<int>(Quantity::kLength), key);
  if (parts.size() < 2 || parts.size() > 3)
    throw InputError("expected LENGTH,HEIGHT or LENGTH,HEIGHT,CREST", "", 0, key);
  if (!(parts[0] > 0.0) || !(parts[1] >= 0.0) || parts[1] > parts[0] / 7.0)
    throw InputError(
        "the wave needs a positive length and a height from 0 to a seventh of the length (the "
        "steepest wave there is)",
        "", 0, key);
  return geometry::StaticWave{parts[0], parts[1], parts.size() == 3 ? parts[2] : 0.0};
}

}  // namespace seaway::cli
