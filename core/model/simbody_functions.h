// SimTK::Function objects the model builder hands to Simbody: joint-axis
// functions with a fixed argument count, and coupler constraint functions.
#pragma once

#include <SimTKcommon.h>

#include "core/functions/function.h"

namespace kinesim {

// f(x_0..x_{n-1}) for a joint axis driven by n coordinates. A null function
// is the constant 0 (an axis no coordinate drives). Simbody owns the result.
SimTK::Function* makeAxisFunction(FunctionPtr f, int numArguments);

// Simbody's CoordinateCoupler wants g(q_ind..., q_dep) = 0:
// g = scale * f(q_ind...) - q_dep. Simbody owns the result.
SimTK::Function* makeCouplerFunction(FunctionPtr f, int numIndependent, double scale);

// f(t) for a prescribed coordinate. Simbody owns the result.
SimTK::Function* makeTimeFunction(FunctionPtr f);

}  // namespace kinesim
