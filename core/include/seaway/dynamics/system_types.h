#pragma once
// The system layer's interfaces the simulator and the control system drive
// (seaway/system/force_model.h, seaway/system/model.h), named in the dynamics namespace.

#include "seaway/system/force_model.h"
#include "seaway/system/model.h"

namespace seaway::dynamics {

using system::ForceModel;
using system::Model;
using system::ModelSlot;
using system::RunStateReader;
using system::ShipKinematics;
using system::StageContext;
using system::StageOutput;
using system::State;

}  // namespace seaway::dynamics
