#pragma once
// GLSL interval arithmetic for the interval variant of the surface phase
// (thesis §5, §6.1 Bounds): IkF1..IkF4 are float intervals {lo, hi},
// IkI1 an int interval, IkB a three-valued bool {canBeTrue, canBeFalse}.
// Every operation returns an interval containing every result the exact
// operation could give for operands in its argument intervals.
#include <string>

namespace openfab::openfl {

std::string intervalPrelude();

}  // namespace openfab::openfl
