#include "apps/drive_telemetry.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/error.h"

namespace seaway::apps {

namespace fs = std::filesystem;

namespace {

std::string cannot_write(const fs::path& p, const std::string& why) {
  return "drive: --telemetry: cannot write '" + p.string() + "': " + why;
}

}  // namespace

TelemetryLog::TelemetryLog(fs::path path, double flush_interval_s)
    : path_(std::move(path)), flush_interval_s_(flush_interval_s) {
  if (path_.empty() || path_.filename().empty())
    throw UsageError("drive: --telemetry: expected a file name, got '" + path_.string() + "'");
  std::error_code ec;
  if (fs::is_directory(path_, ec)) throw Error(cannot_write(path_, "it is a directory"));
  const fs::path dir = path_.parent_path().empty() ? fs::path(".") : path_.parent_path();
  if (!fs::is_directory(dir, ec))
    throw Error(cannot_write(path_, "no such directory '" + dir.string() + "'"));
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(cannot_write(path_, std::strerror(errno)));
  buffer_ = "run," + telemetry_csv_header();
  last_flush_ = std::chrono::steady_clock::now();
  flush();  // the header is on disk at once: the path is known to take writes
}

TelemetryLog::~TelemetryLog() {
  try {
    close();
  } catch (const Error&) {
    // a destructor does not report: close() explicitly to see write errors
  }
}

void TelemetryLog::append(int run, const TelemetrySample& s) {
  buffer_ += std::to_string(run);
  buffer_ += ',';
  buffer_ += telemetry_csv_row(s);
  ++rows_;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_flush_).count() >= flush_interval_s_) flush();
}

void TelemetryLog::write_all(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;  // a signal arrived (SIGINT: the loop ends after this)
      const std::string why = std::strerror(errno);
      if (::ftruncate(fd_, on_disk_) == 0) ::lseek(fd_, on_disk_, SEEK_SET);  // no part row
      throw Error(cannot_write(path_, why));
    }
    done += static_cast<std::size_t>(n);
  }
  on_disk_ += static_cast<off_t>(bytes.size());
}

void TelemetryLog::flush() {
  last_flush_ = std::chrono::steady_clock::now();
  if (fd_ < 0 || buffer_.empty()) return;
  write_all(buffer_);  // whole rows only: the buffer ends at a row's end
  buffer_.clear();
}

void TelemetryLog::close() {
  if (fd_ < 0) return;
  std::string err;
  try {
    flush();
  } catch (const Error& e) {
    err = e.what();
  }
  if (::close(fd_) != 0 && err.empty()) err = cannot_write(path_, std::strerror(errno));
  fd_ = -1;
  if (!err.empty()) throw Error(err);
}

void TelemetryLog::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  buffer_.clear();
  std::error_code ec;
  fs::remove(path_, ec);
}

}  // namespace seaway::apps
