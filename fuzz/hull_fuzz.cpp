// libFuzzer target for hull JSON files (buoyancy/hull.h read_hull: generators, mesh
// references, mass properties, damping). Every input ends in a Hull or a seaway::Error.
#include <cstddef>
#include <cstdint>

#include "buoyancy/hull.h"
#include "config/hull_json.h"
#include "config/json_reader.h"
#include "core/error.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto j = seaway::config::parse_json(seaway::fuzz::bytes(data, size), "fuzz.json");
    (void)seaway::config::read_hull(j, "fuzz.json", SEAWAY_FUZZ_ASSETS "/hulls");
  } catch (const seaway::Error&) {
  }
  return 0;
}
