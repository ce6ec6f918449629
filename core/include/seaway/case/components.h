#pragma once
// The component registry of the case's `devices` list. Each device type is one file pair in
// core/include/seaway/devices/ and core/src/devices/ holding its physics (a force model), its
// case keys with their quantities, defaults and meanings, its parser, its builder, its drawing
// hook (its force model's draw, system/force_model.h) and the entry the studio places; one explicit
// list in core/src/devices/registry.cpp registers the built-ins. The case parser, the model
// builder, the signal lists, the scene, the studio's Place menu and unit hints, and the key tables
// of `seaway devices` (the docs) all read it, so adding a device edits no other file.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seaway/frames.h"
#include "seaway/units.h"

namespace seaway {

struct Case;
struct ControlSpec;
namespace system {
struct Model;
}
namespace casefile {
class YamlReader;
}

// One key of a device entry, for the docs and the studio.
struct ComponentKey {
  std::string name;                  // the key ("centre_distance"; "a or b" for alternatives)
  std::optional<Quantity> quantity;  // of its number, for unit hints (none: text, map, list)
  std::string meaning;               // one line, with its units where they are not a quantity
  std::string fallback;              // its default as the docs show it, or "required"
};

// One parsed entry of `devices`.
class DeviceEntry {
 public:
  virtual ~DeviceEntry() = default;
  std::string name;
  std::string key;  // dotted key of the entry ("devices.1"), for messages
  int line = 0;
  // The channels it publishes and the commands it takes (seaway/system/signals.h), as the
  // studio offers them to control laws before a model is built.
  virtual std::vector<std::string> sensors() const { return {}; }
  virtual std::vector<std::string> commands() const { return {}; }
  // Adds its force models to the model being built (the ship's mass, the water and gravity
  // are set); errors name the case's file, this entry's line and key. Those models draw the
  // device into the scene (system/force_model.h, ForceModel::draw).
  virtual void build(const Case& c, system::Model& m) const = 0;
};

// Where the studio places a new entry: the entry's number, the picked hull point (body frame)
// and the hull's size (zeros when not known).
struct PlaceContext {
  int index = 1;
  Vec3 picked = Vec3::Zero();
  double length = 0.0, beam = 0.0, draft = 0.0;
  double keelZ = 0.0;  // z of the keel in the body frame
};

// The entry placed (a YAML flow map) and where it sits.
struct PlacedEntry {
  std::string yaml;
  Vec3 position = Vec3::Zero();
};

// Marks a text the studio shows translated, with its translation context: the text itself here
// (core has no Qt); the studio's lupdate reads it as QT_TRANSLATE_NOOP (-tr-function-alias in
// app/studio/CMakeLists.txt), so translations/seaway_*.ts keep its entry.
#define SEAWAY_TRANSLATABLE(context, text) text

struct DeviceType {
  std::string type;     // the value of `type:`
  std::string menu;     // the studio's Place menu text, with its mnemonic ("U-tube &tank")
  std::string summary;  // the docs' paragraph (markdown)
  std::vector<ComponentKey> keys;  // besides `type`
  // Parses one entry (`index` its place in the list); shorthand laws go into `control`.
  std::function<std::unique_ptr<DeviceEntry>(const casefile::YamlReader&, std::size_t index,
                                             ControlSpec& control)>
      parse;
  std::function<PlacedEntry(const PlaceContext&)> place;
  // The key names an entry may carry ("type" and every name of `keys`, alternatives split).
  std::vector<std::string> keyNames() const;
};

// The text of a placed entry: a length with 3 significant digits ("2.5 m"), a time likewise
// ("8.13 s"), a point in metres with 2 decimals ("[1.00 m, 0.00 m, -2.00 m]"), a number with 3
// significant digits.
std::string placedMetres(double v);
std::string placedSeconds(double v);
std::string placedPoint(const Vec3& p);
std::string placedNumber(double v);

// What the registries of devices and control laws share: the type of a name in a list of types
// (null when none), the key names an entry may carry (`first` then every key's), and the
// quantity of a key (none for an unknown key or one that is not a number).
template <class Type>
const Type* findType(const std::vector<const Type*>& types, const std::string& type) {
  for (const Type* t : types)
    if (t->type == type)
      return t;
  return nullptr;
}
std::vector<std::string> keyNamesOf(std::vector<std::string> first,
                                    const std::vector<ComponentKey>& keys);
std::optional<Quantity> keyQuantity(const std::vector<ComponentKey>& keys, const std::string& key);

// The registered device types, in the order of the explicit list.
const std::vector<const DeviceType*>& deviceTypes();
const DeviceType* findDeviceType(const std::string& type);
// The quantity of a key of a device type (none for an unknown type or key, or a key that is
// not a number).
std::optional<Quantity> deviceKeyQuantity(const std::string& type, const std::string& key);
// The docs of the registered types: each type's paragraph and its key table (markdown).
std::string deviceDocs();

}  // namespace seaway
