// What the component registries share (case/components.h): the devices' (devices/registry.cpp)
// and the control laws' (case/controller_types.h).

#include "seaway/case/components.h"

namespace seaway {

std::vector<std::string> keyNamesOf(std::vector<std::string> first,
                                    const std::vector<ComponentKey>& keys) {
  for (const ComponentKey& k : keys)
    first.push_back(k.name);
  return first;
}

std::optional<Quantity> keyQuantity(const std::vector<ComponentKey>& keys, const std::string& key) {
  for (const ComponentKey& k : keys)
    if (k.name == key)
      return k.quantity;
  return std::nullopt;
}

}  // namespace seaway
