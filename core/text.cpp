#include "core/text.h"

#include <cstdio>

namespace seaway {

std::string num(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace seaway
