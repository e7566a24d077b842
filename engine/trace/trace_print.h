// Text of calls and values for debugging (`lampa trace-info --dump`). Unlike `apitrace dump` (7 and 16
// significant digits), floats print with 9 and doubles with 17, so the text round-trips to the same bits.
#pragma once

#include <string>

#include "trace/trace_value.h"

namespace lampa::trace {

std::string formatFloat(float f);     // %.9g; nan/inf spelled as C does
std::string formatDouble(double d);   // %.17g
std::string formatValue(const Value& v);
// "9 glLightfv(light = GL_LIGHT0, pname = GL_POSITION, params = {5, 5, 10, 0})", plus " = ret" and flags.
std::string formatCall(const Call& c);

}  // namespace lampa::trace
