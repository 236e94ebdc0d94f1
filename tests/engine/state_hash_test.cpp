// ctest-labels: physics
// Determinism: two worlds built alike give bit-identical states after N steps, and the hash
// of that state is pinned. The pinned value is valid only for this binary (compiler, flags,
// Eigen, Bullet, libm); when a deliberate physics change or a toolchain change moves it, run
//   ./build/release/tests/engine_tests_physics --gtest_filter=*Pinned*
// read the "actual" hash it prints and update kPinned below, saying why in the commit.
#include "engine/state_hash.h"

#include <gtest/gtest.h>

#include "config/hull_json.h"
#include "core/thread_pool.h"
#include "ocean/sea_state.h"

namespace seaway::engine {
namespace {

constexpr std::uint64_t kPinned = 0xd509cad938268889ULL;  // GCC 12.2 -O3, Debian 12, x86-64

std::uint64_t run(int steps, ThreadPool* pool = nullptr) {
  ocean::SeaStateSpec s;
  s.type = ocean::SeaType::kJonswap;
  s.hs_m = 2;
  s.tp_s = 7;
  s.components = 16;
  s.spreading_s = 5;
  s.seed = 42;
  auto field = std::make_shared<const ocean::WaveField>(ocean::build_wave_field(s));
  static const buoyancy::Hull hull = config::load_hull("box_barge");
  WorldOptions o;
  o.pool = pool;
  World w(field, o);
  Pose p;
  p.p_WB = Eigen::Vector3d(0, 0, 0.5);
  Twist tw;
  tw.v_WB = Eigen::Vector3d(1, 0, 0);
  w.add_vessel(hull, "a", p, tw);
  p.p_WB = Eigen::Vector3d(40, 10, 0.6);
  w.add_vessel(hull, "b", p);
  w.step(steps);
  return state_hash(w);
}

TEST(StateHash, TwoRunsAreBitIdentical) {
  EXPECT_EQ(run(400), run(400));
  EXPECT_NE(run(400), run(401));
}

TEST(StateHash, BitIdenticalWithOneOrNThreads) {
  // the vessels' force stages run in parallel on the pool: same bits as the serial step
  const std::uint64_t serial = run(400);
  for (unsigned n : {2u, 3u}) {
    ThreadPool pool(n);
    EXPECT_EQ(run(400, &pool), serial) << n << " threads";
  }
}

TEST(StateHash, PinnedAfter400Steps) {
  const std::uint64_t h = run(400);
  EXPECT_EQ(h, kPinned) << "actual " << hash_hex(h)
                        << " (valid for one binary only: see this file's header)";
}

TEST(StateHash, Fnv1aReferenceValues) {
  // FNV-1a 64 test vectors (Fowler, Noll, Vo; IETF draft-eastlake-fnv)
  EXPECT_EQ(fnv1a("", 0), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a("a", 1), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a("foobar", 6), 0x85944171f73967e8ULL);
}

}  // namespace
}  // namespace seaway::engine
