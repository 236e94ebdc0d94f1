#include "engine/state_hash.h"

#include <cstdio>

namespace seaway::engine {

std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;  // FNV-1a 64-bit prime
  }
  return h;
}

std::uint64_t state_hash(const World& world) {
  const double t = world.time();
  std::uint64_t h = fnv1a(&t, sizeof t);
  for (std::size_t i = 0; i < world.vessel_count(); ++i) {
    const VesselTelemetry s = world.state(static_cast<int>(i));
    h = fnv1a(s.pose.p_WB.data(), 3 * sizeof(double), h);
    h = fnv1a(s.pose.R_WB.data(), 9 * sizeof(double), h);
    h = fnv1a(s.twist.v_WB.data(), 3 * sizeof(double), h);
    h = fnv1a(s.twist.w_WB.data(), 3 * sizeof(double), h);
  }
  return h;
}

std::string hash_hex(std::uint64_t h) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace seaway::engine
