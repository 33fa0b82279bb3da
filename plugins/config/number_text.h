// Numbers as text: the shortest decimal that reads back to the same double,
// for every table, JSON-free text output and generated MJCF.
#pragma once

#include <string>

namespace finwing {

// The shortest text that std::strtod reads back to `v` exactly; "nan",
// "inf" and "-inf" for the non-finite values.
std::string FormatNumber(double v);

}  // namespace finwing
