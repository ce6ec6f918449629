#pragma once
// A thin reader over yaml-cpp that knows the file name, the dotted key path and the line of
// every node, so each bad entry becomes an InputError naming file, line and key. Private to
// core: yaml-cpp stays out of the public headers.

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seaway/error.h"
#include "seaway/frames.h"
#include "seaway/units.h"

namespace seaway::casefile {

class YamlReader {
 public:
  YamlReader(YAML::Node node, std::string path, std::shared_ptr<const std::string> file)
      : m_node(std::move(node)), m_path(std::move(path)), m_file(std::move(file)) {}

  const std::string& path() const { return m_path; }
  const std::string& file() const { return *m_file; }
  int line() const;  // 1-based line of this node, 0 if unknown
  bool isMap() const { return m_node.IsMap(); }
  bool isSequence() const { return m_node.IsSequence(); }
  bool isScalar() const { return m_node.IsScalar(); }
  bool has(const std::string& key) const;
  std::size_t size() const { return m_node.size(); }

  // The child at key (must exist), or at index of a sequence.
  YamlReader operator[](const std::string& key) const;
  YamlReader at(std::size_t index) const;
  std::optional<YamlReader> optional(const std::string& key) const;

  // Rejects keys not in the list (typos are errors, not silently ignored).
  void allowKeys(std::initializer_list<const char*> keys) const;
  void allowKeys(const std::vector<std::string>& keys) const;
  void requireMap() const;
  // The keys of a map in the order written (each a plain name).
  std::vector<std::string> keys() const;

  // Scalars.
  std::string text() const;
  double quantity(Quantity q) const;
  double positive(Quantity q) const;  // > 0
  double nonNegative(Quantity q) const;
  int integer(int minValue, int maxValue) const;
  bool boolean() const;
  // One of the listed words; returns its index.
  int choice(std::initializer_list<const char*> words) const;
  int choice(const std::vector<std::string>& words) const;
  // A sequence of n quantities.
  std::vector<double> quantities(Quantity q, std::size_t n) const;
  Vec3 vec3(Quantity q) const;

  // Convenience: value at key or a fallback.
  double quantityOr(const std::string& key, Quantity q, double fallback) const;
  std::string textOr(const std::string& key, const std::string& fallback) const;

  InputError error(const std::string& message) const;

 private:
  YAML::Node m_node;
  std::string m_path;
  std::shared_ptr<const std::string> m_file;
};

// A file path from a case: as given when absolute, else relative to the case's folder.
std::string resolvePath(const std::string& folder, const std::string& path);

// Parses YAML text, turning yaml-cpp syntax errors into InputError with the line.
YAML::Node parseYaml(const std::string& text, const std::string& file);
// Applies "a.b.c=value" overrides to the tree (the value parsed as YAML).
void applyOverride(YAML::Node& root, const std::string& assignment, const std::string& file);

}  // namespace seaway::casefile
