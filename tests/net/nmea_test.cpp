// ctest-labels: unit
// NMEA 0183 sentences: the checksum against the published example of the format (NMEA 0183
// v4.10, 5.3; the classic $GPGGA,123519,4807.038,N,... *47), field formats, rates, UTC, noise.
#include "net/nmea.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace seaway::net {
namespace {

TEST(Nmea, ChecksumOfThePublishedExample) {
  EXPECT_EQ(nmea_checksum("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), 0x47);
  EXPECT_EQ(nmea_sentence("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"),
            "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n");
}

TEST(Nmea, FieldFormats) {
  NmeaOptions o;
  const NmeaSender s(LocalFrame({0, 0, 0}), o, [](const std::string&) {});
  const double utc = parse_utc("2026-12-15T10:20:30.25Z", "t");
  // 48°07.038' N, 11°31.000' E
  const std::string gga = s.gga(utc, {48 + 7.038 / 60, 11 + 31.0 / 60, 545.4});
  EXPECT_EQ(gga.substr(0, 60), "$GPGGA,102030.25,4807.03800,N,01131.00000,E,1,08,1.0,545.4,M");
  const std::string sw = s.gga(utc, {-(33 + 0.5 / 60), -(151 + 12.25 / 60), 0});
  EXPECT_NE(sw.find(",3300.50000,S,15112.25000,W,"), std::string::npos) << sw;
  // RMC: 5 m/s = 9.72 kn, date 151226
  const std::string rmc = s.rmc(utc, {48, 11, 0}, 5.0, 359.996);
  EXPECT_NE(rmc.find(",A,4800.00000,N,01100.00000,E,9.72,0.00,151226,,,A*"), std::string::npos)
      << rmc;
  EXPECT_EQ(s.vtg(5.0, 90.0).substr(0, 34), "$GPVTG,90.00,T,,M,9.72,N,18.00,K,A");
  EXPECT_EQ(s.hdt(-1.5).substr(0, 16), "$HEHDT,358.50,T*");
  EXPECT_EQ(s.hdt(-0.001).substr(0, 14), "$HEHDT,0.00,T*");
  EXPECT_EQ(s.rot(-12.34).substr(0, 15), "$HEROT,-12.3,A*");
  for (const std::string& l : {gga, rmc}) {
    ASSERT_GE(l.size(), 5u);
    EXPECT_EQ(l.substr(l.size() - 2), "\r\n");
    EXPECT_LE(l.size(), 82u);  // the standard's maximum sentence length
  }
}

TEST(Nmea, RatesAndUtc) {
  NmeaOptions o;
  o.start_utc_s = parse_utc("2025-06-21T12:00:00Z", "t");
  std::vector<std::string> lines;
  NmeaSender s(LocalFrame({10, 20, 0}), o, [&](const std::string& l) { lines.push_back(l); });
  Pose p;
  Twist tw;
  tw.w_WB.z() = -0.01;  // turning to starboard at 0.573°/s = 34.4°/min
  for (int k = 0; k <= 2000; ++k) s.update(k * 0.005, p, tw);  // 10 s
  EXPECT_EQ(s.count(Sentence::kGGA), 11);
  EXPECT_EQ(s.count(Sentence::kRMC), 11);
  EXPECT_EQ(s.count(Sentence::kVTG), 11);
  EXPECT_EQ(s.count(Sentence::kHDT), 101);
  EXPECT_EQ(s.count(Sentence::kROT), 101);
  EXPECT_EQ(lines[0].substr(0, 17), "$GPGGA,120000.00,");
  std::string last_gga;
  for (const auto& l : lines)
    if (l.rfind("$GPGGA", 0) == 0) last_gga = l;
  EXPECT_EQ(last_gga.substr(0, 17), "$GPGGA,120010.00,");
  bool rot = false;
  for (const auto& l : lines) rot |= l.rfind("$HEROT,34.4,A*", 0) == 0;
  EXPECT_TRUE(rot);
  // heading of the identity attitude: body x east = 090°
  bool hdt = false;
  for (const auto& l : lines) hdt |= l.rfind("$HEHDT,90.00,T*", 0) == 0;
  EXPECT_TRUE(hdt);

  NmeaOptions off;
  parse_nmea_rates("GGA=0,HDT=1", "--nmea-rates", off);
  EXPECT_EQ(off.rate_hz[0], 0.0);
  EXPECT_EQ(off.rate_hz[3], 1.0);
  EXPECT_THROW(parse_nmea_rates("XYZ=1", "--nmea-rates", off), UsageError);
  EXPECT_THROW(parse_utc("2025-06-21 12:00:00", "--start-time"), UsageError);
}

TEST(Nmea, SeededNoiseHasTheStatedSpread) {
  const auto headings = [](std::uint64_t seed) {
    NmeaOptions o;
    o.noise.enabled = true;
    o.noise.seed = seed;
    o.rate_hz = {0, 0, 0, 10, 0};
    std::vector<double> h;
    NmeaSender s(LocalFrame({0, 0, 0}), o, [&](const std::string& l) {
      h.push_back(std::stod(l.substr(7)) - 90.0);  // $HEHDT,<heading>
    });
    for (int k = 0; k < 20000; ++k) s.update(k * 0.1, {}, {});
    return h;
  };
  const std::vector<double> a = headings(5), b = headings(5), c = headings(6);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double m = 0, v = 0;
  for (double x : a) m += x / a.size();
  for (double x : a) v += (x - m) * (x - m) / a.size();
  // σ = 0.1° (NmeaNoise::heading_deg); printed to 0.01° (adds 0.01²/12 of variance)
  EXPECT_NEAR(std::sqrt(v), 0.1, 0.003);
  EXPECT_NEAR(m, 0.0, 0.003);
}

}  // namespace
}  // namespace seaway::net
