// libFuzzer target for hull JSON files (config/hull_json.h read_vessel: generators, mesh
// references, mass properties, damping, actuators). Every input ends in a VesselDesign or a
// seaway::Error.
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
    (void)seaway::config::read_vessel(j, "fuzz.json", SEAWAY_FUZZ_ASSETS "/hulls",
                                      seaway::config::Hydrodynamics::kSpecOnly);
  } catch (const seaway::Error&) {
  }
  return 0;
}
