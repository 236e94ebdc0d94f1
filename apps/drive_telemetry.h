#pragma once
// `seaway drive --telemetry FILE.csv`: the selected vessel's telemetry streamed to disk as it
// is produced. The file is created (and its header written) when the log is opened, so an
// unwritable path fails at start with one line, before any window opens. Rows are kept whole:
// they are buffered and handed to the file in whole rows with write(2), at least once per
// wall-clock second and at close(), so a session killed even by SIGKILL leaves every row but
// the last second's, each complete. Columns: "run," then telemetry_csv_header()
// (apps/drive_sim.h); a reset starts a new run number (t_s restarts at 0).
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "apps/drive_sim.h"

namespace seaway::apps {

class TelemetryLog {
 public:
  /// Creates (truncates) path and writes the header. Throws seaway::Error
  /// "drive: --telemetry: cannot write 'PATH': <reason>" when it cannot.
  explicit TelemetryLog(std::filesystem::path path, double flush_interval_s = 1.0);
  ~TelemetryLog();  ///< close(), errors ignored
  TelemetryLog(const TelemetryLog&) = delete;
  TelemetryLog& operator=(const TelemetryLog&) = delete;

  /// Appends one row (written out when a flush is due).
  void append(int run, const TelemetrySample& s);
  /// Writes the buffered rows now. Throws seaway::Error naming the file and the system's
  /// reason (disk full, …) on a failed write.
  void flush();
  /// Flushes and closes the file (idempotent).
  void close();
  /// Closes and removes the file (a session that failed before it began).
  void discard();
  std::size_t rows() const { return rows_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  void write_all(const std::string& bytes);
  std::filesystem::path path_;
  double flush_interval_s_;
  int fd_ = -1;
  std::string buffer_;
  std::size_t rows_ = 0;
  off_t on_disk_ = 0;  // bytes written: whole rows
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace seaway::apps
