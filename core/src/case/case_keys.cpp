// The registry of the case's maps (case/case_keys.h): one explicit list of the tables each
// section's parser keeps beside it.

#include "seaway/case/case_keys.h"

#include <algorithm>
#include <stdexcept>

#include "case_sections.h"

namespace seaway {

const std::vector<const CaseMap*>& caseMaps() {
  static const std::vector<const CaseMap*> maps = [] {
    std::vector<const CaseMap*> all;
    for (const std::vector<CaseMap>* section :
         {&casefile::mainCaseMaps(), &casefile::waveCaseMaps(), &casefile::propulsionCaseMaps(),
          &casefile::controlCaseMaps(), &casefile::greenWaterCaseMaps(),
          &casefile::loadsCaseMaps()})
      for (const CaseMap& m : *section)
        all.push_back(&m);
    return all;
  }();
  return maps;
}

const CaseMap* findCaseMap(const std::string& path) {
  for (const CaseMap* m : caseMaps())
    if (m->path == path)
      return m;
  return nullptr;
}

std::vector<std::string> caseMapKeyNames(const std::string& path) {
  const CaseMap* m = findCaseMap(path);
  if (!m)
    throw std::logic_error("no registered case map '" + path + "'");
  return keyNamesOf({}, m->keys);
}

std::optional<Quantity> caseKeyQuantity(const std::vector<std::string>& path) {
  const auto isIndex = [](const std::string& part) {
    return !part.empty() &&
           std::all_of(part.begin(), part.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  };
  std::vector<std::string> parts;
  for (const std::string& p : path)
    parts.push_back(isIndex(p) ? "N" : p);
  // The key in its map; an element of a list that is not a registered map takes its list's key.
  while (!parts.empty()) {
    std::string map;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i)
      map += (i ? "." : "") + parts[i];
    if (const CaseMap* m = findCaseMap(map)) {
      for (const ComponentKey& k : m->keys)
        if (k.name == parts.back())
          return k.quantity;
    }
    if (parts.back() != "N")
      return std::nullopt;
    parts.pop_back();
  }
  return std::nullopt;
}

}  // namespace seaway
