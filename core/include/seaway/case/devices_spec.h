#pragma once
// The `devices` section of a case (see doc/case-file.md and `seaway devices`): a list of
// entries, each parsed by its registered type (case/components.h) and turned into force models
// by the model builder.
//
// The ship's mass, centre of gravity and gyradii in the case are those of the loaded ship with
// every device at rest in its neutral position (tank fluid level, mass at the track origin):
// the device models add only the change of the mass distribution from that position, the
// device degrees of freedom and their coupling with the ship.

#include <memory>
#include <vector>

#include "seaway/case/components.h"

namespace seaway {

struct DevicesSpec {
  std::vector<std::shared_ptr<const DeviceEntry>> entries;  // in the order of the list
};

}  // namespace seaway
