#include "net/nmea.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "core/error.h"
#include "ocean/angles.h"

namespace seaway::net {

namespace {

constexpr double kKnot = 1852.0 / 3600.0;  // m/s per knot (international nautical mile)

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string hhmmss(double utc) {
  const double whole = std::floor(utc);
  const std::time_t s = static_cast<std::time_t>(whole);
  std::tm tm{};
  gmtime_r(&s, &tm);
  int cs = static_cast<int>(std::lround((utc - whole) * 100.0));
  if (cs > 99) cs = 99;
  char b[64];
  std::snprintf(b, sizeof b, "%02d%02d%02d.%02d", tm.tm_hour, tm.tm_min, tm.tm_sec, cs);
  return b;
}

std::string ddmmyy(double utc) {
  const std::time_t s = static_cast<std::time_t>(std::floor(utc));
  std::tm tm{};
  gmtime_r(&s, &tm);
  char b[48];
  std::snprintf(b, sizeof b, "%02d%02d%02d", tm.tm_mday, tm.tm_mon + 1, tm.tm_year % 100);
  return b;
}

// latitude ddmm.mmmmm,N / longitude dddmm.mmmmm,E (minutes to 1e-5: 1.9 cm)
std::string angle(double deg, int deg_digits, char pos, char neg) {
  const char hemi = deg < 0 ? neg : pos;
  double a = std::abs(deg);
  long long total = std::llround(a * 60.0 * 1e5);  // 1e-5 minutes
  const long long d = total / (60LL * 100000LL);
  const double m = static_cast<double>(total - d * 60LL * 100000LL) / 1e5;
  char b[64];
  std::snprintf(b, sizeof b, "%0*lld%08.5f,%c", deg_digits, d, m, hemi);
  return b;
}

// [0, 360) after rounding to the printed 0.01° (359.996 prints as 0.00, not 360.00)
double wrap360(double d) {
  d = std::round(d * 100.0) / 100.0;
  d = std::fmod(d, 360.0);
  if (d < 0) d += 360.0;
  return (d >= 360.0 - 1e-9 || d == 0.0) ? 0.0 : d;  // also turns −0 into 0
}

}  // namespace

const char* sentence_name(Sentence s) {
  static const char* const n[] = {"GGA", "RMC", "VTG", "HDT", "ROT"};
  return n[static_cast<int>(s)];
}

std::uint8_t nmea_checksum(const std::string& body) {
  std::uint8_t c = 0;
  for (char ch : body) c ^= static_cast<std::uint8_t>(ch);
  return c;
}

std::string nmea_sentence(const std::string& body) {
  char cs[8];
  std::snprintf(cs, sizeof cs, "*%02X\r\n", nmea_checksum(body));
  return "$" + body + cs;
}

double parse_utc(const std::string& text, const std::string& flag) {
  int Y, M, D, h, m;
  double s;
  char z = 0;
  if (std::sscanf(text.c_str(), "%d-%d-%dT%d:%d:%lf%c", &Y, &M, &D, &h, &m, &s, &z) != 7 ||
      z != 'Z' || M < 1 || M > 12 || D < 1 || D > 31 || h < 0 || h > 23 || m < 0 || m > 59 ||
      s < 0 || s >= 61)
    throw UsageError(flag + ": expected UTC as YYYY-MM-DDThh:mm:ssZ, got '" + text + "'");
  std::tm tm{};
  tm.tm_year = Y - 1900;
  tm.tm_mon = M - 1;
  tm.tm_mday = D;
  tm.tm_hour = h;
  tm.tm_min = m;
  tm.tm_sec = 0;
  return static_cast<double>(timegm(&tm)) + s;
}

void parse_nmea_rates(const std::string& text, const std::string& flag, NmeaOptions& o) {
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    bool ok = false;
    if (eq != std::string::npos) {
      const std::string name = item.substr(0, eq);
      char* end = nullptr;
      const double hz = std::strtod(item.c_str() + eq + 1, &end);
      for (int k = 0; k < kSentenceTypes; ++k)
        if (name == sentence_name(static_cast<Sentence>(k)) && *end == 0 && hz >= 0 && hz <= 100) {
          o.rate_hz[k] = hz;
          ok = true;
        }
    }
    if (!ok)
      throw UsageError(flag + ": bad item '" + item +
                       "' (expected NAME=HZ, NAME one of GGA RMC VTG HDT ROT, 0 <= HZ <= 100)");
  }
}

NmeaSender::NmeaSender(const LocalFrame& frame, const NmeaOptions& opts, Output out)
    : frame_(frame),
      opts_(opts),
      out_(std::move(out)),
      rng_{Rng(opts.noise.seed * 5 + 0), Rng(opts.noise.seed * 5 + 1), Rng(opts.noise.seed * 5 + 2),
           Rng(opts.noise.seed * 5 + 3), Rng(opts.noise.seed * 5 + 4)} {}

long long NmeaSender::total() const {
  long long n = 0;
  for (long long c : counts_) n += c;
  return n;
}

double NmeaSender::gauss(int type) {
  // Box–Muller: z = sqrt(−2 ln u1) cos(2π u2), u1 in (0, 1]
  const double u1 = 1.0 - rng_[type].uniform(), u2 = rng_[type].uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

std::string NmeaSender::gga(double utc, const Geodetic& g) const {
  const double alt = g.height_m - frame_.origin().height_m;
  return nmea_sentence(opts_.gps_talker + "GGA," + hhmmss(utc) + "," +
                       angle(g.lat_deg, 2, 'N', 'S') + "," + angle(g.lon_deg, 3, 'E', 'W') +
                       ",1,08,1.0," + fmt("%.1f", alt) + ",M," +
                       fmt("%.1f", frame_.origin().height_m) + ",M,,");
}

std::string NmeaSender::rmc(double utc, const Geodetic& g, double sog, double cog) const {
  return nmea_sentence(opts_.gps_talker + "RMC," + hhmmss(utc) + ",A," +
                       angle(g.lat_deg, 2, 'N', 'S') + "," + angle(g.lon_deg, 3, 'E', 'W') + "," +
                       fmt("%.2f", sog / kKnot) + "," + fmt("%.2f", wrap360(cog)) + "," +
                       ddmmyy(utc) + ",,,A");
}

std::string NmeaSender::vtg(double sog, double cog) const {
  return nmea_sentence(opts_.gps_talker + "VTG," + fmt("%.2f", wrap360(cog)) + ",T,,M," +
                       fmt("%.2f", sog / kKnot) + ",N," + fmt("%.2f", sog * 3.6) + ",K,A");
}

std::string NmeaSender::hdt(double heading) const {
  return nmea_sentence(opts_.heading_talker + "HDT," + fmt("%.2f", wrap360(heading)) + ",T");
}

std::string NmeaSender::rot(double r) const {
  r = std::round(r * 10.0) / 10.0;
  if (r == 0.0) r = 0.0;  // no "-0.0"
  return nmea_sentence(opts_.heading_talker + "ROT," + fmt("%.1f", r) + ",A");
}

void NmeaSender::update(double t, const Pose& pose, const Twist& tw) {
  const double utc = opts_.start_utc_s + t;
  const bool noisy = opts_.noise.enabled;
  const NmeaNoise& nz = opts_.noise;
  for (int k = 0; k < kSentenceTypes; ++k) {
    if (opts_.rate_hz[k] <= 0.0 || t + 1e-9 < next_[k]) continue;
    const double period = 1.0 / opts_.rate_hz[k];
    while (next_[k] <= t + 1e-9) next_[k] += period;
    Eigen::Vector3d p = pose.p_WB;
    Eigen::Vector2d v = tw.v_WB.head<2>();
    std::string s;
    const auto sog_cog = [&](double& sog, double& cog) {
      sog = v.norm();
      cog = ocean::rad_to_deg(ocean::compass_of(v.x(), v.y()));  // clockwise from north
      if (noisy) {
        sog = std::max(0.0, sog + nz.sog_m_s * gauss(k));
        cog += nz.cog_deg * gauss(k);
      }
    };
    switch (static_cast<Sentence>(k)) {
      case Sentence::kGGA:
      case Sentence::kRMC: {
        if (noisy) {
          p.x() += nz.position_m * gauss(k);
          p.y() += nz.position_m * gauss(k);
        }
        const Geodetic g = frame_.to_geodetic(p);
        if (k == 0) {
          s = gga(utc, g);
        } else {
          double sog, cog;
          sog_cog(sog, cog);
          s = rmc(utc, g, sog, cog);
        }
        break;
      }
      case Sentence::kVTG: {
        double sog, cog;
        sog_cog(sog, cog);
        s = vtg(sog, cog);
        break;
      }
      case Sentence::kHDT: {
        double h = ocean::rad_to_deg(ocean::compass_heading_of(pose.R_WB));
        if (noisy) h += nz.heading_deg * gauss(k);
        s = hdt(h);
        break;
      }
      case Sentence::kROT: {
        // rate of turn about the vertical, clockwise positive: −ω_z (world z up) [deg/min]
        double r = ocean::rad_to_deg(-tw.w_WB.z()) * 60.0;
        if (noisy) r += nz.rot_deg_min * gauss(k);
        s = rot(r);
        break;
      }
    }
    out_(s);
    ++counts_[k];
  }
}

}  // namespace seaway::net
