#pragma once
// The integrators the simulator offers (the case's simulation.integrator): classic RK4 and the
// 4th-order Adams-Bashforth-Moulton predictor-corrector.

namespace seaway {

enum class IntegratorKind { kRk4, kAbm4 };

}  // namespace seaway
