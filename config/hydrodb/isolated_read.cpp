#include "config/hydrodb/isolated_read.h"

#include <csignal>
#include <cstring>
#include <system_error>

#include "config/hydrodb/bemio.h"
#include "config/hydrodb/cache.h"
#include "config/hydrodb/capytaine.h"
#include "core/error.h"

namespace seaway::config {

core::IsolationLimits reader_limits(const std::filesystem::path& file) {
  core::IsolationLimits l;
  l.memory_bytes = std::size_t(512) << 20;
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec) l.memory_bytes += 32 * static_cast<std::size_t>(size);
  return l;
}

hydro::Database read_isolated(const std::filesystem::path& file, const std::string& library,
                              const std::string& format,
                              const std::function<hydro::Database()>& read,
                              const core::IsolationLimits& limits, std::string* diagnostics) {
  const std::string where = file.string();
  const core::IsolatedOutcome r = core::run_isolated(
      [&] {
        const hydro::Database db = read();
        hydro::validate(db, where);
        return database_to_json(db, "");
      },
      limits);
  if (diagnostics) *diagnostics = r.diagnostics;
  const std::string hint = "; the file is corrupted or not a " + format + " file";
  using K = core::IsolatedOutcome::Kind;
  switch (r.kind) {
    case K::kOk:
      return database_from_json(r.payload, "", where);
    case K::kError:
      throw Error(r.payload);
    case K::kOutOfMemory:
      throw Error(where + ": reading it needed more than " +
                  std::to_string(limits.memory_bytes >> 20) + " MiB" + hint);
    case K::kException:
      throw Error(where + ": " + library + " failed reading it (" + r.payload + ")" + hint);
    case K::kCpuLimit:
      throw Error(where + ": reading it took more than " + std::to_string(limits.cpu_seconds) +
                  " s of CPU" + hint);
    case K::kSignal:
      if (r.signal == SIGINT || r.signal == SIGTERM || r.signal == SIGHUP)
        throw Error(where + ": reading it was interrupted (" + strsignal(r.signal) + ")");
      {
        // glibc's or the library's last words, e.g. "free(): invalid pointer"
        const std::string said = core::last_line(r.diagnostics);
        throw Error(where + ": " + library + " crashed reading it (" + strsignal(r.signal) +
                    (said.empty() ? "" : ": " + said) + ")" + hint);
      }
    case K::kExit:
      break;
  }
  throw Error(where + ": the reader process stopped (exit status " + std::to_string(r.exit_status) +
              ") without a result" + hint);
}

hydro::Database read_capytaine_isolated(const std::filesystem::path& file,
                                        std::string* diagnostics) {
  return read_isolated(
      file, "libnetcdf", "Capytaine NetCDF", [&] { return read_capytaine(file); },
      reader_limits(file), diagnostics);
}

hydro::Database read_bemio_isolated(const std::filesystem::path& file, int body,
                                    std::string* diagnostics) {
  return read_isolated(
      file, "libhdf5", "BEMIO HDF5", [&] { return read_bemio(file, body); }, reader_limits(file),
      diagnostics);
}

}  // namespace seaway::config
