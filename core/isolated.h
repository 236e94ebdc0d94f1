#pragma once
// Running work that may crash, hang or exhaust memory in a child process, so that the caller
// survives it and can report one line. Made for third-party readers of untrusted files:
// libnetcdf and libhdf5 abort ("free(): invalid pointer"), segfault or try multi-gigabyte
// allocations on some corrupted files (found by fuzzing, docs/fuzzing.md), which no check in
// our code can prevent.
//
// How: fork(); the child resets the fatal-signal handlers to their defaults (so a sanitizer's or
// fuzzer's handler inherited from the parent does not act for it), disables core files, limits
// its address space to what it already maps plus `memory_bytes` (RLIMIT_AS; not applied in
// AddressSanitizer builds, whose shadow memory makes an address-space limit meaningless) and
// its CPU time to `cpu_seconds` (RLIMIT_CPU), runs `work` and sends the string it returns (or
// the message of the Error it throws) back through a pipe, then leaves with _exit (no atexit
// handlers, no stdio flush of the parent's buffers).
//
// The parent uses none of the child's libraries' state, so their global state (libhdf5 is not
// thread-safe) is never shared between concurrent readers. glibc keeps malloc usable in a child
// of a multithreaded process; `work` must not wait on locks other parent threads may hold.
#include <cstddef>
#include <functional>
#include <string>

namespace seaway::core {

struct IsolationLimits {
  std::size_t memory_bytes = std::size_t(2) << 30;  ///< beyond what the process maps at fork
  int cpu_seconds = 120;
  /// The child's stderr goes to IsolatedOutcome::diagnostics instead of the parent's stderr
  /// (so glibc's "free(): invalid pointer" or a library's chatter is not a second line).
  bool capture_stderr = true;
};

struct IsolatedOutcome {
  enum class Kind {
    kOk,           ///< `payload` is what work returned
    kError,        ///< work threw seaway::Error; `payload` is its message
    kOutOfMemory,  ///< work threw std::bad_alloc (the memory limit)
    kException,    ///< work threw another std::exception; `payload` is its what()
    kCpuLimit,     ///< killed by SIGXCPU (the CPU limit)
    kSignal,       ///< killed by signal `signal` (a crash: SIGSEGV, SIGABRT, …)
    kExit,         ///< left with status `exit_status` without sending a result
  } kind = Kind::kExit;
  std::string payload;
  /// The child's stderr (its last 64 KiB) when captured.
  std::string diagnostics;
  int signal = 0;
  int exit_status = 0;
};

/// Runs `work` in a child process under `limits` and says how it ended. Throws seaway::Error
/// only when the child cannot be started (fork or pipe failing).
IsolatedOutcome run_isolated(const std::function<std::string()>& work,
                             const IsolationLimits& limits = {});

/// True when the build has AddressSanitizer (the memory limit is then not applied).
bool isolation_memory_limit_applies();

/// The last non-empty line of `diagnostics`, at most `max_chars` long ("" when none).
std::string last_line(const std::string& diagnostics, std::size_t max_chars = 160);

}  // namespace seaway::core
