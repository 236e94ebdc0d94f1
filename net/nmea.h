#pragma once
// NMEA 0183 sentences of one vessel (NMEA 0183 v4.10 field layouts; positions from the
// scenario's geodetic origin, net/geodesy.h):
//   $GPGGA fix data     hhmmss.ss, ddmm.mmmmm,N/S, dddmm.mmmmm,E/W, quality 1, 08 satellites,
//                       HDOP 1.0, altitude of G above the mean sea surface (M), geoid
//                       separation = the origin's height (M), no DGPS
//   $GPRMC minimum data time, A, position, SOG [kn] 0.01, COG [deg true] 0.01, ddmmyy, no
//                       magnetic variation, mode A
//   $GPVTG course/speed COG 0.01 T, (no magnetic), SOG 0.01 N, SOG 0.01 K, mode A
//   $HEHDT heading      true heading of the bow 0.01, T
//   $HEROT rate of turn deg/min 0.1 (negative: bow turns to port), A
// Each ends "*HH\r\n", HH the XOR of the characters between '$' and '*' in hex.
// Rates: GGA, RMC, VTG 1 Hz; HDT, ROT 10 Hz (0 = off). UTC = start time + simulation time.
// Optional noise (seeded, each sentence type its own stream): zero-mean Gaussian with the
// standard deviations of NmeaNoise, added to what that sentence reports.
#include <array>
#include <cstdint>
#include <functional>
#include <string>

#include "core/frames.h"
#include "core/rng.h"
#include "net/geodesy.h"

namespace seaway::net {

enum class Sentence { kGGA, kRMC, kVTG, kHDT, kROT };
constexpr int kSentenceTypes = 5;
const char* sentence_name(Sentence s);

struct NmeaNoise {
  bool enabled = false;
  std::uint64_t seed = 1;
  double position_m = 2.0;   ///< GGA, RMC: σ of north and east position [m]
  double sog_m_s = 0.05;     ///< RMC, VTG: σ of speed over ground [m/s]
  double cog_deg = 0.5;      ///< RMC, VTG: σ of course over ground [deg]
  double heading_deg = 0.1;  ///< HDT [deg]
  double rot_deg_min = 1.0;  ///< ROT [deg/min]
};

struct NmeaOptions {
  std::array<double, kSentenceTypes> rate_hz = {1.0, 1.0, 1.0, 10.0, 10.0};
  std::string gps_talker = "GP", heading_talker = "HE";
  double start_utc_s = 0.0;  ///< UTC of simulation time 0 (Unix seconds)
  NmeaNoise noise;
};

/// "$" body "*HH\r\n".
std::string nmea_sentence(const std::string& body);
/// XOR of body's characters.
std::uint8_t nmea_checksum(const std::string& body);
/// Parses "YYYY-MM-DDThh:mm:ss[.fff]Z" into Unix seconds; throws seaway::UsageError naming flag.
double parse_utc(const std::string& text, const std::string& flag);
/// Parses "GGA=1,HDT=10,..." (Hz; 0 turns a sentence off) into rates; throws UsageError.
void parse_nmea_rates(const std::string& text, const std::string& flag, NmeaOptions& o);

class NmeaSender {
 public:
  using Output = std::function<void(const std::string&)>;
  NmeaSender(const LocalFrame& frame, const NmeaOptions& opts, Output out);
  /// After a step: emits each sentence type that is due (period 1/rate from t = 0).
  void update(double t, const Pose& pose, const Twist& twist);
  long long count(Sentence s) const { return counts_[static_cast<int>(s)]; }
  long long total() const;

  /// The sentences themselves (no noise), for tests and tools.
  std::string gga(double utc, const Geodetic& g) const;
  std::string rmc(double utc, const Geodetic& g, double sog_m_s, double cog_deg) const;
  std::string vtg(double sog_m_s, double cog_deg) const;
  std::string hdt(double heading_deg) const;
  std::string rot(double rot_deg_min) const;

 private:
  double gauss(int type);
  LocalFrame frame_;
  NmeaOptions opts_;
  Output out_;
  std::array<double, kSentenceTypes> next_{};
  std::array<long long, kSentenceTypes> counts_{};
  std::array<Rng, kSentenceTypes> rng_;
};

}  // namespace seaway::net
