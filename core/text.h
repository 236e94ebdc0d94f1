#pragma once
// Numbers in messages: one spelling everywhere an error or note quotes a value.
#include <string>

namespace seaway {

/// v as printf's "%g" (six significant digits, no trailing zeros): "0.05", "1e+06", "nan".
std::string num(double v);

}  // namespace seaway
