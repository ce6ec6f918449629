// Not compiled: the layer check reads it as if it were in core/include/seaway/geometry/ (the
// test layer_check_catches_an_upward_include), to show that an upward include fails the check.
#include "seaway/build/run.h"
