// The registry of the case's maps (case/case_keys.h): one explicit list of the tables each
// section's parser keeps beside it.

#include "seaway/case/case_keys.h"

#include <stdexcept>

#include "case_sections.h"
#include "seaway/case/sections.h"

namespace seaway {

namespace {

// The top level: the parser's own keys, then each registered force-model section's.
const CaseMap& topLevelMap() {
  static const CaseMap top = [] {
    CaseMap m = casefile::mainCaseMaps().front();
    for (const SectionType* t : sectionTypes())
      m.keys.push_back({t->key, std::nullopt, t->meaning, "none"});
    return m;
  }();
  return top;
}

}  // namespace

const std::vector<const CaseMap*>& caseMaps() {
  static const std::vector<const CaseMap*> maps = [] {
    std::vector<const CaseMap*> all = {&topLevelMap()};
    for (const std::vector<CaseMap>* section :
         {&casefile::mainCaseMaps(), &casefile::waveCaseMaps(), &casefile::controlCaseMaps()})
      for (const CaseMap& m : *section)
        if (!m.path.empty())
          all.push_back(&m);
    for (const SectionType* t : sectionTypes())
      for (const CaseMap& m : t->maps)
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
  std::vector<std::string> parts;
  for (const std::string& p : path)
    parts.push_back(casefile::isListIndex(p) ? "N" : p);
  // An element of a list of numbers takes its list's key: the trailing indices dropped.
  while (!parts.empty() && parts.back() == "N")
    parts.pop_back();
  if (parts.empty())
    return std::nullopt;
  std::string map;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i)
    map += (i ? "." : "") + parts[i];
  const CaseMap* m = findCaseMap(map);
  return m ? keyQuantity(m->keys, parts.back()) : std::nullopt;
}

}  // namespace seaway
