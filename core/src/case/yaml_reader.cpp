#include "yaml_reader.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

namespace seaway::casefile {

int YamlReader::line() const {
  const YAML::Mark m = m_node.Mark();
  return m.is_null() || m.line < 0 ? 0 : m.line + 1;
}

InputError YamlReader::error(const std::string& message) const {
  return InputError(message, *m_file, line(), m_path);
}

bool YamlReader::has(const std::string& key) const {
  return m_node.IsMap() && m_node[key].IsDefined() && !m_node[key].IsNull();
}

void YamlReader::requireMap() const {
  if (!m_node.IsMap())
    throw error("expected a mapping of keys");
}

YamlReader YamlReader::operator[](const std::string& key) const {
  requireMap();
  const std::string childPath = m_path.empty() ? key : m_path + "." + key;
  YAML::Node child = m_node[key];
  if (!child.IsDefined() || child.IsNull()) {
    throw InputError("required key is missing", *m_file, line(), childPath);
  }
  return YamlReader(child, childPath, m_file);
}

YamlReader YamlReader::at(std::size_t index) const {
  if (!m_node.IsSequence())
    throw error("expected a list");
  if (index >= m_node.size())
    throw error("list is too short");
  return YamlReader(m_node[index], m_path + "." + std::to_string(index), m_file);
}

std::optional<YamlReader> YamlReader::optional(const std::string& key) const {
  if (!has(key))
    return std::nullopt;
  return (*this)[key];
}

std::vector<std::string> YamlReader::keys() const {
  requireMap();
  std::vector<std::string> out;
  for (const auto& kv : m_node) {
    if (!kv.first.IsScalar()) {
      const YAML::Mark mk = kv.first.Mark();
      throw InputError("a key must be a plain name, not a list or a map", *m_file,
                       mk.is_null() ? line() : mk.line + 1, m_path);
    }
    out.push_back(kv.first.Scalar());
  }
  return out;
}

void YamlReader::allowKeys(std::initializer_list<const char*> keys) const {
  allowKeys(std::vector<std::string>(keys.begin(), keys.end()));
}

void YamlReader::allowKeys(const std::vector<std::string>& keys) const {
  requireMap();
  for (const auto& kv : m_node) {
    if (!kv.first.IsScalar()) {
      // A complex key ("? - a"): YAML allows it, a case file has no use for it.
      const YAML::Mark mk = kv.first.Mark();
      throw InputError("a key must be a plain name, not a list or a map", *m_file,
                       mk.is_null() ? line() : mk.line + 1, m_path);
    }
    const std::string k = kv.first.Scalar();
    bool ok = false;
    for (const std::string& a : keys)
      ok = ok || k == a;
    if (!ok) {
      std::string list;
      for (const std::string& a : keys)
        list += (list.empty() ? "" : ", ") + a;
      const YAML::Mark mk = kv.first.Mark();
      throw InputError("unknown key (expected one of: " + list + ")", *m_file,
                       mk.is_null() ? line() : mk.line + 1, m_path.empty() ? k : m_path + "." + k);
    }
  }
}

std::string YamlReader::text() const {
  if (!m_node.IsScalar())
    throw error("expected a single value");
  return m_node.Scalar();
}

double YamlReader::quantity(Quantity q) const {
  try {
    return parseQuantity(text(), q);
  } catch (const QuantityError& e) {
    // Located here, the problem's parts kept (the studio words it in its own language).
    throw QuantityError(e.problem(), *m_file, line(), m_path);
  } catch (const InputError& e) {
    if (!e.file().empty())
      throw;
    throw error(e.detail());
  }
}

double YamlReader::positive(Quantity q) const {
  const double v = quantity(q);
  if (!(v > 0.0))
    throw error("must be positive");
  return v;
}

double YamlReader::nonNegative(Quantity q) const {
  const double v = quantity(q);
  if (v < 0.0)
    throw error("must not be negative");
  return v;
}

int YamlReader::integer(int minValue, int maxValue) const {
  const std::string s = text();
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(s, &used);
  } catch (const std::exception&) {
    throw error("'" + s + "' is not an integer");
  }
  if (used != s.size())
    throw error("'" + s + "' is not an integer");
  if (v < minValue || v > maxValue) {
    throw error("must be between " + std::to_string(minValue) + " and " + std::to_string(maxValue));
  }
  return static_cast<int>(v);
}

bool YamlReader::boolean() const {
  const std::string s = text();
  if (s == "true" || s == "yes" || s == "on")
    return true;
  if (s == "false" || s == "no" || s == "off")
    return false;
  throw error("'" + s + "' is not true or false");
}

int YamlReader::choice(std::initializer_list<const char*> words) const {
  return choice(std::vector<std::string>(words.begin(), words.end()));
}

int YamlReader::choice(const std::vector<std::string>& words) const {
  const std::string s = text();
  std::string list;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (s == words[i])
      return static_cast<int>(i);
    list += (list.empty() ? "" : ", ") + words[i];
  }
  throw error("'" + s + "' is not one of: " + list);
}

std::vector<double> YamlReader::quantities(Quantity q, std::size_t n) const {
  if (!m_node.IsSequence() || m_node.size() != n) {
    throw error("expected a list of " + std::to_string(n) + " values");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(at(i).quantity(q));
  return out;
}

Vec3 YamlReader::vec3(Quantity q) const {
  const auto v = quantities(q, 3);
  return {v[0], v[1], v[2]};
}

double YamlReader::quantityOr(const std::string& key, Quantity q, double fallback) const {
  return has(key) ? (*this)[key].quantity(q) : fallback;
}

std::string YamlReader::textOr(const std::string& key, const std::string& fallback) const {
  return has(key) ? (*this)[key].text() : fallback;
}

std::string resolvePath(const std::string& folder, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_relative() ? (std::filesystem::path(folder) / p).string() : path;
}

namespace {

// A key given twice in one mapping is an error naming both lines (YAML leaves it undefined;
// yaml-cpp keeps the first, silently).
void checkDuplicateKeys(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (node.IsMap()) {
    std::map<std::string, int> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
      const int line = it->first.Mark().is_null() ? 0 : it->first.Mark().line + 1;
      const std::string full = path.empty() ? key : path + "." + key;
      if (!key.empty()) {
        const auto [at, fresh] = seen.emplace(key, line);
        if (!fresh) {
          throw InputError("given twice, at lines " + std::to_string(at->second) + " and " +
                               std::to_string(line),
                           file, line, full);
        }
      }
      checkDuplicateKeys(it->second, file, full);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      checkDuplicateKeys(node[i], file, path + "." + std::to_string(i));
  }
}

}  // namespace

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  // A case or sweep file is a few kilobytes; yaml-cpp took 53 s and 3.5 GB to refuse a 52 MB
  // list. Long data (records, meshes, tables) lives in files of its own.
  constexpr std::size_t kMaxBytes = 4u << 20;
  if (text.size() > kMaxBytes) {
    throw InputError("the file is " + std::to_string(text.size() >> 20) +
                         " MB, more than a case or sweep file may be (4 MB); long data belongs "
                         "in files of its own (meshes, records, WAMIT files)",
                     file);
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError("malformed YAML: " + e.msg, file, e.mark.is_null() ? 0 : e.mark.line + 1);
  }
  checkDuplicateKeys(root, file, "");
  return root;
}

void applyOverride(YAML::Node& root, const std::string& assignment, const std::string& file) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("override must look like key.path=value", file, 0, assignment);
  }
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw InputError("malformed override value: " + e.msg, file, 0, key);
  }
  // Walk the dotted path, creating maps as needed; numeric parts index lists.
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.'))
    parts.push_back(part);
  // A numeric part indexes a list: its index, refused when out of range; none for a map key.
  auto listIndex = [&](const std::string& p, const YAML::Node& node) -> std::optional<std::size_t> {
    if (p.empty() || p.find_first_not_of("0123456789") != std::string::npos || !node.IsSequence())
      return std::nullopt;
    std::size_t k = 0;
    const auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), k);
    if (ec != std::errc() || k >= node.size())
      throw InputError("list index out of range", file, 0, key);
    return k;
  };
  for (const std::string& p : parts)
    if (p.empty())
      throw InputError("override key has an empty part", file, 0, key);
  // Each step must go into a section (a map, or a list by index): a value cannot hold keys.
  auto intoSection = [&](const YAML::Node& node, std::size_t upTo) {
    if (node.IsScalar()) {
      std::string prefix;
      for (std::size_t j = 0; j < upTo; ++j)
        prefix += (j ? "." : "") + parts[j];
      throw InputError("'" + prefix + "' is a value, not a section with keys", file, 0, key);
    }
  };
  try {
    std::vector<YAML::Node> chain{root};
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node cur = chain.back();
      intoSection(cur, i);
      const std::string& p = parts[i];
      if (const auto k = listIndex(p, cur)) {
        chain.push_back(cur[*k]);
      } else {
        if (cur.IsSequence())
          throw InputError("'" + p + "' is not an index of the list", file, 0, key);
        if (!cur[p].IsDefined() || cur[p].IsNull())
          cur[p] = YAML::Node(YAML::NodeType::Map);
        chain.push_back(cur[p]);
      }
    }
    YAML::Node last = chain.back();
    intoSection(last, parts.size() - 1);
    const std::string& leaf = parts.back();
    if (const auto k = listIndex(leaf, last)) {
      last[*k] = parsed;
    } else {
      if (last.IsSequence())
        throw InputError("'" + leaf + "' is not an index of the list", file, 0, key);
      last[leaf] = parsed;
    }
  } catch (const YAML::Exception& e) {
    throw InputError("cannot set this key: " + e.msg, file, 0, key);
  }
}

}  // namespace seaway::casefile
