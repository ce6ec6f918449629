// The registry of the device types a case's `devices` list takes (case/components.h): one
// explicit list of the built-ins, and what the docs and the studio read of it.

#include <cstdio>
#include <sstream>

#include "seaway/case/components.h"
#include "seaway/devices/gyrostabiliser.h"
#include "seaway/devices/moving_mass.h"
#include "seaway/devices/utube_tank.h"

namespace seaway {

const std::vector<const DeviceType*>& deviceTypes() {
  static const std::vector<const DeviceType*> types = {
      &devices::uTubeTankType(),
      &devices::movingMassType(),
      &devices::gyrostabiliserType(),
  };
  return types;
}

std::vector<std::string> DeviceType::keyNames() const {
  return keyNamesOf({"type"}, keys);
}

const DeviceType* findDeviceType(const std::string& type) {
  return findType(deviceTypes(), type);
}

std::optional<Quantity> deviceKeyQuantity(const std::string& type, const std::string& key) {
  if (const DeviceType* t = findDeviceType(type))
    return keyQuantity(t->keys, key);
  return std::nullopt;
}

std::string placedMetres(double v) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3g m", v);
  return text;
}

std::string placedSeconds(double v) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3g s", v);
  return text;
}

std::string placedPoint(const Vec3& p) {
  char text[128];
  std::snprintf(text, sizeof text, "[%.2f m, %.2f m, %.2f m]", p.x(), p.y(), p.z());
  return text;
}

std::string placedNumber(double v) {
  char text[48];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

std::string deviceDocs() {
  std::ostringstream out;
  for (const DeviceType* t : deviceTypes()) {
    out << t->summary << "\n\n| key | meaning | default |\n|---|---|---|\n";
    for (const ComponentKey& k : t->keys) {
      std::string meaning = k.meaning;
      if (k.quantity && *k.quantity != Quantity::kDimensionless)
        meaning += " (" + std::string(quantityName(*k.quantity)) + ")";
      out << "| `" << k.name << "` | " << meaning << " | " << k.fallback << " |\n";
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace seaway
