#include "core/isolated.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>

#include "core/error.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SEAWAY_BIG_SHADOW 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define SEAWAY_BIG_SHADOW 1
#endif
#endif

namespace seaway::core {
namespace {

// One message from child to parent: a kind byte, an 8-byte length, the bytes.
enum : unsigned char { kMsgOk = 'D', kMsgError = 'E', kMsgMemory = 'M', kMsgException = 'X' };

bool write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

[[noreturn]] void send_and_exit(int fd, unsigned char kind, const std::string& text) {
  const std::uint64_t n = text.size();
  const bool ok = write_all(fd, &kind, 1) && write_all(fd, &n, sizeof n) &&
                  write_all(fd, text.data(), text.size());
  ::_exit(ok ? 0 : 1);
}

#ifndef SEAWAY_BIG_SHADOW
// The child's own mapped size [bytes] (the first field of /proc/self/statm, in pages); 0 when
// unreadable.
std::size_t mapped_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long pages = 0;
  const int got = std::fscanf(f, "%llu", &pages);
  std::fclose(f);
  return got == 1
             ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE))
             : 0;
}
#endif

[[noreturn]] void child(int fd, int err_fd, const std::function<std::string()>& work,
                        const IsolationLimits& limits) {
  if (err_fd >= 0) ::dup2(err_fd, STDERR_FILENO);
  for (int s : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL, SIGXCPU, SIGPIPE})
    std::signal(s, SIG_DFL);
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  if (limits.cpu_seconds > 0) {
    const auto s = static_cast<rlim_t>(limits.cpu_seconds);
    const rlimit cpu{s, s + 5};  // SIGXCPU at the soft limit, SIGKILL at the hard one
    ::setrlimit(RLIMIT_CPU, &cpu);
  }
#ifndef SEAWAY_BIG_SHADOW
  if (limits.memory_bytes > 0) {
    const std::size_t as = mapped_bytes() + limits.memory_bytes;
    const rlimit mem{static_cast<rlim_t>(as), static_cast<rlim_t>(as)};
    ::setrlimit(RLIMIT_AS, &mem);
  }
#endif
  try {
    const std::string out = work();
    send_and_exit(fd, kMsgOk, out);
  } catch (const Error& e) {
    send_and_exit(fd, kMsgError, e.what());
  } catch (const std::bad_alloc&) {
    send_and_exit(fd, kMsgMemory, "");
  } catch (const std::exception& e) {
    send_and_exit(fd, kMsgException, e.what());
  } catch (...) {
    send_and_exit(fd, kMsgException, "unknown exception");
  }
}

// Appends everything fd gives until end of file (or an error) to out.
void read_all(int fd, std::string& out) {
  char buf[1 << 16];
  for (;;) {
    const ssize_t r = ::read(fd, buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    out.append(buf, static_cast<std::size_t>(r));
  }
}

}  // namespace

std::string last_line(const std::string& d, std::size_t max_chars) {
  std::size_t end = d.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return "";
  const std::size_t nl = d.rfind('\n', end);
  const std::size_t begin = nl == std::string::npos ? 0 : nl + 1;
  std::string line = d.substr(begin, end + 1 - begin);
  if (line.size() > max_chars) line = line.substr(0, max_chars) + "…";
  return line;
}

bool isolation_memory_limit_applies() {
#ifdef SEAWAY_BIG_SHADOW
  return false;
#else
  return true;
#endif
}

IsolatedOutcome run_isolated(const std::function<std::string()>& work,
                             const IsolationLimits& limits) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw Error(std::string("cannot start a reader process: pipe: ") + std::strerror(errno));
  // the child's stderr: an anonymous file both processes see (no pipe to drain concurrently)
  const int err_fd =
      limits.capture_stderr ? ::memfd_create("seaway-isolated-stderr", MFD_CLOEXEC) : -1;
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    if (err_fd >= 0) ::close(err_fd);
    throw Error(std::string("cannot start a reader process: fork: ") + std::strerror(e));
  }
  if (pid == 0) {
    ::close(fds[0]);
    child(fds[1], err_fd, work, limits);
  }
  ::close(fds[1]);
  std::string bytes;
  read_all(fds[0], bytes);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }

  IsolatedOutcome out;
  if (err_fd >= 0) {
    const off_t size = ::lseek(err_fd, 0, SEEK_END);
    const off_t keep = 1 << 16, from = size > keep ? size - keep : 0;
    if (size > 0 && ::lseek(err_fd, from, SEEK_SET) == from) read_all(err_fd, out.diagnostics);
    ::close(err_fd);
  }
  if (WIFSIGNALED(status)) {
    out.signal = WTERMSIG(status);
    out.kind =
        out.signal == SIGXCPU ? IsolatedOutcome::Kind::kCpuLimit : IsolatedOutcome::Kind::kSignal;
    return out;
  }
  out.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::uint64_t n = 0;
  constexpr std::size_t head = 1 + sizeof n;
  if (out.exit_status != 0 || bytes.size() < head) return out;  // kExit
  std::memcpy(&n, bytes.data() + 1, sizeof n);
  if (bytes.size() != head + n) return out;
  out.payload = bytes.substr(head);
  switch (static_cast<unsigned char>(bytes[0])) {
    case kMsgOk:
      out.kind = IsolatedOutcome::Kind::kOk;
      break;
    case kMsgError:
      out.kind = IsolatedOutcome::Kind::kError;
      break;
    case kMsgMemory:
      out.kind = IsolatedOutcome::Kind::kOutOfMemory;
      break;
    case kMsgException:
      out.kind = IsolatedOutcome::Kind::kException;
      break;
    default:
      out.payload.clear();
      break;
  }
  return out;
}

}  // namespace seaway::core
