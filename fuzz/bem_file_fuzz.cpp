// libFuzzer target for the binary importers (config/hydrodb/capytaine.h NetCDF, bemio.h HDF5),
// read as the loader reads them: in a child process (config/hydrodb/isolated_read.h). The input
// is written to a scratch file and read by both; every input must end in a database or one
// seaway::Error in this process, whatever libnetcdf/libhdf5 do in the child (they are not
// instrumented; some corrupted files make them abort or segfault: docs/fuzzing.md).
//   build/fuzz/fuzz/seaway_bem_file_fuzz -max_total_time=180 fuzz/corpus/bem_file-work
//   fuzz/corpus/bem_file
// SEAWAY_BEM_FUZZ_IN_PROCESS=1 reads in this process instead: coverage-guided (a child's
// coverage never reaches libFuzzer), but a library crash then ends the process, so long runs
// use libFuzzer's fork mode, which survives them (scripts/fuzz.sh bem_file; docs/fuzzing.md).
// A sanitizer report from the child (our code is instrumented there as here) is printed once
// per distinct SUMMARY line, with the input's size, so that a long run's log shows it; the
// child's libFuzzer death callback also writes the input as a crash artifact.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>

#include "config/hydrodb/bemio.h"
#include "config/hydrodb/capytaine.h"
#include "config/hydrodb/isolated_read.h"
#include "core/error.h"

namespace {

void report_child(const std::string& diagnostics, std::size_t size) {
  static std::set<std::string> seen;
  const std::size_t at = diagnostics.find("SUMMARY: ");
  if (at == std::string::npos) return;
  const std::string summary = diagnostics.substr(at, diagnostics.find('\n', at) - at);
  if (seen.insert(summary).second)
    std::fprintf(stderr, "bem_file: child of a %zu-byte input: %s\n", size, summary.c_str());
}

bool in_process() {
  static const bool yes = [] {
    const char* v = std::getenv("SEAWAY_BEM_FUZZ_IN_PROCESS");
    return v && std::string(v) == "1";
  }();
  return yes;
}

// Both importers on one file, each in a child: each must end in a database or a seaway::Error.
void read_both(const std::string& path, std::size_t size) {
  if (in_process()) {
    try {
      (void)seaway::config::read_capytaine(path);
    } catch (const seaway::Error&) {
    }
    try {
      (void)seaway::config::read_bemio(path);
    } catch (const seaway::Error&) {
    }
    return;
  }
  for (int which = 0; which < 2; ++which) {
    std::string diagnostics;
    try {
      if (which == 0)
        (void)seaway::config::read_capytaine_isolated(path, &diagnostics);
      else
        (void)seaway::config::read_bemio_isolated(path, 1, &diagnostics);
    } catch (const seaway::Error&) {
    }
    report_child(diagnostics, size);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/seaway_bem_fuzz_" + std::to_string(::getpid());
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  read_both(path, size);
  return 0;
}
