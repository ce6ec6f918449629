// The registry of the case's maps (case/case_keys.h): the parser takes each map's keys from its
// table (an unknown key is refused with exactly the registered keys listed, for every
// registered map), doc/case-file.md documents every key in its section, and a value's quantity
// is its key's where it sits.

#include "seaway/case/case_keys.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway {
namespace {

// A case with every registered map: the control shorthand here, the list form below.
const std::string kEveryMap = R"(name: keys
ship:
  hull: {generate: "box:20,5,3,2", panels: 200}
  draft: 1.5 m
  kg: 1.5 m
  gyradius: [2 m, 5 m, 5 m]
  initial: {roll: 2 deg}
hydrodynamics:
  added_mass: {diagonal: [0, 0, 0, 0, 0, 0]}
  damping: {diagonal: [0, 0, 0, 0, 0, 0]}
  radiation: {bem: {count: 10}}
damping:
  roll: {linear: 0.05 critical, ikeda: {amplitude: 10 deg}}
simulation: {duration: 10 s, dt: 0.05 s}
output: {every: 0.1 s, points: [{name: bow, position: [10 m, 0 m, 2 m]}]}
waves: {type: irregular, spectrum: jonswap, hs: 1 m, tp: 8 s, spreading: {type: cos2s, s: 2}}
appendages:
  - {name: rudder, role: rudder, position: [-10 m, 0 m, -1 m], span: 1 m, root_chord: 0.5 m}
  - {name: fin, role: fin, position: [0 m, 2 m, -1 m], span: 1 m, root_chord: 0.5 m}
propulsion:
  resistance: {model: ittc57}
  thrust: {model: constant}
control:
  autopilot: {kp: 1}
  roll_stabiliser: {mode: learning, network: {hidden: [4]}}
green_water:
  deck: {height: 3 m}
  freeing_ports: [{x: [0 m, 2 m], area: 0.1 m2}]
loads:
  stations: [0 m]
  mass_items: [{mass: 1 t, x: [-1 m, 1 m]}]
  weight_curve: {points: [[-10, 100], [10, 100]]}
  elastic: {stiffness: [[0, 1e9, 1e9, 1e9, 1e9]]}
)";

std::string withControlList() {
  std::string text = kEveryMap;
  const std::string shorthand =
      "control:\n  autopilot: {kp: 1}\n  roll_stabiliser: {mode: learning, network: {hidden: "
      "[4]}}\n";
  const std::size_t at = text.find(shorthand);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, shorthand.size(),
               "control:\n  - {type: learning, name: learner, network: {hidden: [4]}}\n");
  return text;
}

// The message of a case with one override, or empty when it parses.
std::string errorWith(const std::string& text, const std::string& override) {
  try {
    parseCase(text, "keys.yaml", {override});
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(CaseKeys, TheParserTakesEveryRegisteredMapsKeysFromItsTable) {
  ASSERT_NO_THROW(parseCase(kEveryMap, "keys.yaml"));
  ASSERT_NO_THROW(parseCase(withControlList(), "keys.yaml"));
  std::size_t checked = 0;
  for (const CaseMap* m : caseMaps()) {
    // The map in the case: list entries N as the first entry; the learner's network of a law
    // in the list form.
    std::string at = m->path;
    for (std::size_t p; (p = at.find(".N")) != std::string::npos;)
      at.replace(p, 2, ".0");
    const bool list = m->path.rfind("control.N", 0) == 0;
    const std::string key = at.empty() ? "no_such_key" : at + ".no_such_key";
    const std::string message = errorWith(list ? withControlList() : kEveryMap, key + "=1");
    std::string expected;
    for (const std::string& k : caseMapKeyNames(m->path))
      expected += (expected.empty() ? "" : ", ") + k;
    EXPECT_NE(message.find("'" + key + "'"), std::string::npos) << m->path << ": " << message;
    EXPECT_NE(message.find("unknown key (expected one of: " + expected + ")"), std::string::npos)
        << m->path << ": " << message;
    ++checked;
  }
  EXPECT_GE(checked, 30u);
  EXPECT_THROW(caseMapKeyNames("no.such.map"), std::logic_error);
}

// The text of the section of doc/case-file.md a map belongs to: from the heading that names
// its first part to the next heading of that level.
std::string sectionOf(const std::string& doc, const std::string& path) {
  const std::string section = path.substr(0, path.find('.'));
  std::size_t at = 0;
  while ((at = doc.find("\n## ", at)) != std::string::npos) {
    const std::size_t end = doc.find('\n', at + 1);
    const std::string heading = doc.substr(at + 4, end - at - 4);
    std::size_t word = 0;
    bool names = false;
    while (!names && (word = heading.find(section, word)) != std::string::npos) {
      const std::size_t after = word + section.size();
      names = (word == 0 || heading[word - 1] == ' ') &&
              (after == heading.size() || heading[after] == ',');
      ++word;
    }
    if (names)
      return doc.substr(at, doc.find("\n## ", end) - at);
    at = end;
  }
  return {};
}

bool isWordChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// Whether text holds key as a whole word inside a code span (`key`, `{key: 1, ...}`,
// `deck.key`, `surge sway heave`).
bool inCode(const std::string& text, const std::string& key) {
  std::size_t open = 0;
  while ((open = text.find('`', open)) != std::string::npos) {
    const std::size_t close = text.find('`', open + 1);
    if (close == std::string::npos)
      return false;
    const std::string span = text.substr(open + 1, close - open - 1);
    for (std::size_t w = span.find(key); w != std::string::npos; w = span.find(key, w + 1)) {
      const std::size_t after = w + key.size();
      if ((w == 0 || !isWordChar(span[w - 1])) &&
          (after == span.size() || !isWordChar(span[after])))
        return true;
    }
    open = close + 1;
  }
  return false;
}

// Whether a top-level key has a heading of its own (## key, or a part of one: ## a, b, key).
bool hasHeading(const std::string& doc, const std::string& key) {
  for (const char* level : {"\n## ", "\n### "}) {
    std::size_t at = 0;
    while ((at = doc.find(level, at)) != std::string::npos) {
      const std::size_t start = at + std::string(level).size();
      const std::string heading = doc.substr(start, doc.find('\n', start) - start);
      const std::size_t w = heading.find(key);
      if (w != std::string::npos && (w == 0 || !isWordChar(heading[w - 1])) &&
          (w + key.size() == heading.size() || !isWordChar(heading[w + key.size()])))
        return true;
      at = start;
    }
  }
  return false;
}

TEST(CaseKeys, TheCaseFileDocDocumentsEveryKeyInItsSection) {
  const std::string doc = test::fileText(test::sourcePath("doc/case-file.md"));
  for (const CaseMap* m : caseMaps()) {
    if (m->path.empty()) {
      for (const ComponentKey& k : m->keys)
        EXPECT_TRUE(hasHeading(doc, k.name)) << k.name << " has no heading in doc/case-file.md";
      continue;
    }
    const std::string section = sectionOf(doc, m->path);
    ASSERT_FALSE(section.empty()) << m->path << ": no section in doc/case-file.md";
    for (const ComponentKey& k : m->keys)
      EXPECT_TRUE(inCode(section, k.name))
          << m->path << "." << k.name << " is not in its section of doc/case-file.md";
  }
  // The check can fail: a key the section does not name, a section without a heading.
  EXPECT_FALSE(inCode(sectionOf(doc, "loads"), "no_such_key"));
  EXPECT_FALSE(inCode(sectionOf(doc, "loads"), "weight"));  // only inside weight_curve
  EXPECT_TRUE(sectionOf(doc, "no_such_section").empty());
  EXPECT_FALSE(hasHeading(doc, "no_such_key"));
}

TEST(CaseKeys, AValuesQuantityIsItsKeysWhereItSits) {
  const auto q = [](const std::vector<std::string>& path) { return caseKeyQuantity(path); };
  // The same name, different quantities where it sits.
  EXPECT_EQ(q({"damping", "roll", "ikeda", "amplitude"}), Quantity::kAngle);
  EXPECT_EQ(q({"waves", "amplitude"}), Quantity::kLength);
  EXPECT_EQ(q({"damping", "roll", "ikeda", "frequency"}), Quantity::kAngularRate);
  EXPECT_EQ(q({"ship", "initial", "heave"}), Quantity::kLength);
  EXPECT_EQ(q({"ship", "initial", "roll"}), Quantity::kAngle);
  EXPECT_EQ(q({"ship", "initial", "p"}), Quantity::kAngularRate);
  EXPECT_EQ(q({"loads", "elastic", "damping"}), Quantity::kDimensionless);
  EXPECT_FALSE(q({"hydrodynamics", "damping"}).has_value());  // a matrix in SI
  // Elements of lists: of numbers by the list's key, of maps by their own keys.
  EXPECT_EQ(q({"ship", "gyradius", "2"}), Quantity::kLength);
  EXPECT_EQ(q({"hydrodynamics", "radiation", "bem", "omegas", "3"}), Quantity::kAngularRate);
  EXPECT_EQ(q({"loads", "mass_items", "1", "x", "0"}), Quantity::kLength);
  EXPECT_EQ(q({"loads", "mass_items", "1", "mass"}), Quantity::kMass);
  EXPECT_EQ(q({"green_water", "freeing_ports", "0", "area"}), Quantity::kArea);
  EXPECT_EQ(q({"propulsion", "resistance", "forces", "4"}), Quantity::kForce);
  EXPECT_EQ(q({"control", "0", "network", "angle_scale"}), Quantity::kAngle);
  EXPECT_EQ(q({"control", "autopilot", "kd"}), Quantity::kTime);
  // None: text, maps, lists of mixed units, unknown keys.
  EXPECT_FALSE(q({"name"}).has_value());
  EXPECT_FALSE(q({"output", "points", "0"}).has_value());
  EXPECT_FALSE(q({"loads", "weight_curve", "points", "0", "1"}).has_value());
  EXPECT_FALSE(q({"ship", "no_such_key"}).has_value());
  EXPECT_FALSE(q({"no_such_section", "draft"}).has_value());
  EXPECT_FALSE(q({}).has_value());
}

}  // namespace
}  // namespace seaway
