// libFuzzer target for the DIS receive path (net/dis_pdu.h, net/dis_receiver.h): every
// datagram must be decoded or counted as bad — never a crash, an out-of-bounds read, undefined
// behaviour or a leak. An accepted PDU must re-encode to a datagram that decodes again, and
// dead reckoning any accepted state (NaN and huge floats included) must not crash.
// Build and run (docs/interop.md, "Fuzzing"):
//   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
//         -DSEAWAY_BUILD_FUZZ=ON -DSEAWAY_BUILD_TESTS=OFF -DSEAWAY_BUILD_BENCH=OFF
//   cmake --build build/fuzz --target seaway_dis_pdu_fuzz
//   build/fuzz/fuzz/seaway_dis_pdu_fuzz -max_total_time=600 -max_len=1500
//         fuzz/corpus/dis_pdu-work fuzz/corpus/dis_pdu
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "net/dis_pdu.h"
#include "net/dis_receiver.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static seaway::net::DisReceiver rx(seaway::net::TimeBase::kTimestamp);
  const std::span<const std::uint8_t> d(data, size);
  seaway::net::DecodeError err;
  const auto pdu = seaway::net::decode(d, &err);
  if (pdu) {
    const auto again = seaway::net::decode(seaway::net::encode(*pdu), &err);
    if (!again || again->id != pdu->id || again->marking != pdu->marking.substr(0, 11))
      std::abort();
  }
  const auto id = rx.on_datagram(d, 0.0);
  if (id) (void)rx.state_at(rx.entities().at(*id), 1.0);
  if (rx.entities().size() > 1000) rx.expire(1e9);  // bounded table
  return 0;
}
