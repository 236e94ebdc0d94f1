// libFuzzer target for the WAMIT importer (config/hydrodb/wamit.h). The input is split at '\x01'
// bytes into the texts of .1, .3, .3fk, .3sc and .hst. Every input must end in a database or
// a seaway::Error. Build as fuzz/mesh_fuzz.cpp says, target seaway_wamit_fuzz; run
//   build/fuzz/fuzz/seaway_wamit_fuzz -max_total_time=180 fuzz/corpus/wamit-work fuzz/corpus/wamit
#include <cstddef>
#include <cstdint>
#include <string>

#include "config/hydrodb/wamit.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  seaway::config::WamitTexts t;
  std::string* parts[5] = {&t.one, &t.three, &t.three_fk, &t.three_sc, &t.hst};
  std::size_t k = 0;
  for (char c : in) {
    if (c == '\x01') {
      if (++k == 5) break;
      continue;
    }
    parts[k]->push_back(c);
  }
  try {
    (void)seaway::config::parse_wamit(t, {});
  } catch (const seaway::Error&) {
  }
  return 0;
}
