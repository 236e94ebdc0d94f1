// ctest-labels: unit
// core::run_isolated: work in a child process comes back as a result, an Error's message, or
// a classified death (signal, memory limit, CPU limit, exit) — and the calling process is never
// harmed by it.
#include "core/isolated.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/error.h"

namespace seaway::core {
namespace {

using K = IsolatedOutcome::Kind;

TEST(Isolated, ReturnsTheWorksResultWhole) {
  // 3 MB: many pipe buffers' worth, every byte value
  std::string big(3'000'000, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 131 % 256);
  const IsolatedOutcome r = run_isolated([&] { return big; });
  ASSERT_EQ(r.kind, K::kOk);
  EXPECT_EQ(r.payload, big);
}

TEST(Isolated, PassesAnErrorsMessage) {
  const IsolatedOutcome r =
      run_isolated([]() -> std::string { throw Error("file.nc: omega: must be ascending"); });
  EXPECT_EQ(r.kind, K::kError);
  EXPECT_EQ(r.payload, "file.nc: omega: must be ascending");
}

TEST(Isolated, ChildStateDoesNotReachTheParent) {
  static int counter = 1;
  const IsolatedOutcome r = run_isolated([] {
    counter = 99;
    return std::to_string(counter);
  });
  EXPECT_EQ(r.payload, "99");
  EXPECT_EQ(counter, 1);
}

TEST(Isolated, ASegfaultIsASignalAndTheParentLives) {
  const IsolatedOutcome r = run_isolated([]() -> std::string {
    std::raise(SIGSEGV);
    return "not reached";
  });
  EXPECT_EQ(r.kind, K::kSignal);
  EXPECT_EQ(r.signal, SIGSEGV);
}

TEST(Isolated, AnAbortsLastWordsAreCaptured) {
  const IsolatedOutcome r = run_isolated([]() -> std::string {
    std::fprintf(stderr, "some chatter\nfree(): invalid pointer\n");
    std::abort();
  });
  EXPECT_EQ(r.kind, K::kSignal);
  EXPECT_EQ(r.signal, SIGABRT);
  EXPECT_EQ(last_line(r.diagnostics), "free(): invalid pointer");
}

TEST(Isolated, AnExitWithoutAResultIsReported) {
  const IsolatedOutcome r = run_isolated([]() -> std::string { ::_exit(3); });
  EXPECT_EQ(r.kind, K::kExit);
  EXPECT_EQ(r.exit_status, 3);
}

TEST(Isolated, TheMemoryLimitStopsAHugeAllocation) {
  if (!isolation_memory_limit_applies())
    GTEST_SKIP() << "sanitizer build: no address-space limit (core/isolated.h)";
  IsolationLimits l;
  l.memory_bytes = std::size_t(256) << 20;
  const IsolatedOutcome r = run_isolated(
      [] {
        std::vector<char> v(std::size_t(1) << 30, 'x');  // 1 GiB > 256 MiB
        return std::string(1, v[v.size() / 2]);
      },
      l);
  EXPECT_EQ(r.kind, K::kOutOfMemory);
  // within the limit the same work succeeds
  l.memory_bytes = std::size_t(2) << 30;
  const IsolatedOutcome ok = run_isolated(
      [] {
        std::vector<char> v(std::size_t(1) << 30, 'x');
        return std::string(1, v[v.size() / 2]);
      },
      l);
  EXPECT_EQ(ok.kind, K::kOk);
  EXPECT_EQ(ok.payload, "x");
}

TEST(Isolated, TheCpuLimitStopsALoop) {
  IsolationLimits l;
  l.cpu_seconds = 1;
  const IsolatedOutcome r = run_isolated(
      []() -> std::string {
        volatile unsigned long x = 0;
        for (;;) x = x + 1;
      },
      l);
  EXPECT_EQ(r.kind, K::kCpuLimit);
  EXPECT_EQ(r.signal, SIGXCPU);
}

TEST(Isolated, LastLine) {
  EXPECT_EQ(last_line(""), "");
  EXPECT_EQ(last_line("\n\n  \n"), "");
  EXPECT_EQ(last_line("a\nb\n\n"), "b");
  EXPECT_EQ(last_line("only"), "only");
  EXPECT_EQ(last_line(std::string(300, 'z'), 10), std::string(10, 'z') + "…");
}

}  // namespace
}  // namespace seaway::core
