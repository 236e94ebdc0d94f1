// libFuzzer target for scenario JSON (sim/scenario.h read_scenario: world, sea, vessels,
// schedules, manoeuvres, outputs, expect, golden). Loads only; nothing is simulated. Every
// input ends in a Scenario or a seaway::Error.
#include <cstddef>
#include <cstdint>

#include "config/json_reader.h"
#include "config/scenario_json.h"
#include "core/error.h"
#include "fuzz/fuzz_support.h"
#include "sim/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto j = seaway::config::parse_json(seaway::fuzz::bytes(data, size), "fuzz.json");
    (void)seaway::config::read_scenario(j, "fuzz.json", SEAWAY_FUZZ_ASSETS "/scenarios");
  } catch (const seaway::Error&) {
  }
  return 0;
}
