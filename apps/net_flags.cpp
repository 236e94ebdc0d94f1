#include "apps/net_flags.h"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>

#include "apps/vessel_art.h"
#include "core/error.h"
#include "ocean/constants.h"
#include "sim/recorder.h"
#include "sim/runner.h"

namespace seaway::apps {

namespace {

std::vector<double> numbers(const std::string& text, const std::string& flag, char sep,
                            std::size_t min_n, std::size_t max_n) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, sep)) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != 0 || !std::isfinite(x))
      throw UsageError(flag + ": bad number '" + item + "' in '" + text + "'");
    v.push_back(x);
  }
  if (v.size() < min_n || v.size() > max_n)
    throw UsageError(flag + ": expected " + std::to_string(min_n) + "-" + std::to_string(max_n) +
                     " values separated by '" + sep + "', got '" + text + "'");
  return v;
}

int ranged(double x, double lo, double hi, const std::string& flag) {
  if (x != std::floor(x) || x < lo || x > hi)
    throw UsageError(flag + ": " + std::to_string(x) + " is not an integer in [" +
                     std::to_string(static_cast<long long>(lo)) + ", " +
                     std::to_string(static_cast<long long>(hi)) + "]");
  return static_cast<int>(x);
}

}  // namespace

void declare_net_flags(ArgParser& a) {
  a.option("dis", "ADDR:PORT",
           "send DIS Entity State PDUs of every vessel (UDP; unicast, broadcast or multicast; "
           "3000 is usual)")
      .option("dis-version", "6|7", "DIS protocol version", "7")
      .option("dis-exercise", "N", "DIS exercise ID (1-255)", "1")
      .option("dis-dr", "rvw|fvw",
              "dead reckoning algorithm: rvw = DRM(R,V,W) (4), fvw = DRM(F,V,W) (5)", "rvw")
      .option("dis-id", "SITE:APP:FIRST", "entity IDs: site, application, first entity number",
              "1:1:1")
      .option("dis-force", "N", "force ID (0 other, 1 friendly, 2 opposing, 3 neutral)", "1")
      .option("dis-type", "COUNTRY:CATEGORY[:SUB[:SPECIFIC]]",
              "entity type after kind 1 (platform), domain 3 (surface)", "0:61")
      .option("dis-thresholds", "M,DEG,S",
              "send when dead reckoning is off by M metres or DEG degrees, or S seconds passed",
              "1,3,5")
      .flag("dis-absolute-time", "absolute DIS timestamps (UTC past the hour; default relative)")
      .option("dis-log", "FILE", "CSV of every PDU sent (time, IDs, pose, velocity, fields)")
      .option("origin", "LAT,LON[,H]",
              "geodetic origin of the world frame [deg, deg, m above the WGS-84 ellipsoid]",
              "0,0,0")
      .option("start-time", "UTC", "UTC at simulation time 0 (YYYY-MM-DDThh:mm:ssZ)",
              "2025-06-21T12:00:00Z")
      .option("nmea", "ADDR:PORT", "send one vessel's NMEA 0183 sentences (UDP; 10110 is usual)")
      .option("nmea-vessel", "NAME", "vessel whose sentences are sent (default: the first)")
      .option("nmea-rates", "S=HZ,...", "sentence rates (GGA RMC VTG HDT ROT; 0 = off)",
              "GGA=1,RMC=1,VTG=1,HDT=10,ROT=10")
      .option("nmea-noise", "SEED", "add seeded sensor noise (docs/interop.md)")
      .option("nmea-log", "FILE", "also write every sentence to FILE")
      .flag("real-time", "pace the run to the wall clock (for live receivers)");
}

net::GeoOrigin origin_from(const ArgParser& a) {
  const std::vector<double> v = numbers(a.str("origin"), "--origin", ',', 2, 3);
  if (std::abs(v[0]) > 90.0 || std::abs(v[1]) > 180.0)
    throw UsageError("--origin: latitude must be in [-90, 90], longitude in [-180, 180]");
  return {v[0], v[1], v.size() > 2 ? v[2] : 0.0};
}

double start_utc_from(const ArgParser& a) {
  return net::parse_utc(a.str("start-time"), "--start-time");
}

net::GeoOrigin origin_for(const ArgParser& a, const sim::Scenario& s) {
  if (a.given("origin") || !s.geo.given) return origin_from(a);
  return {s.geo.origin_lat_deg, s.geo.origin_lon_deg, s.geo.origin_height_m};
}

double start_utc_for(const ArgParser& a, const sim::Scenario& s) {
  if (a.given("start-time") || s.geo.start_utc.empty()) return start_utc_from(a);
  return net::parse_utc(s.geo.start_utc, s.file + ": geo.start_utc");
}

std::vector<net::EntityId> entity_ids_for(const ArgParser& a, const sim::Scenario& s) {
  const std::vector<double> id = numbers(a.str("dis-id"), "--dis-id", ':', 3, 3);
  const int site = ranged(id[0], 0, 65535, "--dis-id"), app = ranged(id[1], 0, 65535, "--dis-id"),
            first = ranged(id[2], 1, 65534, "--dis-id");
  std::vector<const sim::VesselSpec*> all;
  for (const auto& v : s.vessels) all.push_back(&v);
  for (const auto& v : s.traffic) all.push_back(&v);
  if (first + all.size() - 1 > 65534)
    throw UsageError("--dis-id: too many vessels for the first entity number");
  std::vector<net::EntityId> ids;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto& e = all[i]->dis_entity_id;
    net::EntityId x{static_cast<std::uint16_t>(site), static_cast<std::uint16_t>(app),
                    static_cast<std::uint16_t>(first + i)};
    if (e.size() == 3)
      x = {static_cast<std::uint16_t>(e[0]), static_cast<std::uint16_t>(e[1]),
           static_cast<std::uint16_t>(e[2])};
    for (std::size_t k = 0; k < ids.size(); ++k)
      if (ids[k] == x)
        throw Error(s.file + ": vessels: '" + all[i]->name + "' and '" + all[k]->name +
                    "' have the same DIS entity ID " + std::to_string(x.site) + ":" +
                    std::to_string(x.application) + ":" + std::to_string(x.entity));
    ids.push_back(x);
  }
  return ids;
}

struct NetOut::Traffic {
  const sim::VesselSpec* spec = nullptr;
  std::unique_ptr<RaoShip> rao;
  bool has_prev = false;
  double t_prev = 0.0;
  Pose prev;
};

NetOut::NetOut() = default;

std::unique_ptr<NetOut> NetOut::from_args(const ArgParser& a, const sim::Scenario& s,
                                          std::shared_ptr<const ocean::WaveField> field) {
  if (!a.given("dis") && !a.given("nmea")) return nullptr;
  std::unique_ptr<NetOut> o(new NetOut());
  o->frame_ = net::LocalFrame(origin_for(a, s));
  const double utc0 = start_utc_for(a, s);
  for (const auto& v : s.vessels) o->names_.push_back(v.name);
  for (const auto& v : s.traffic) o->names_.push_back(v.name);
  o->real_time_ = a.flag_set("real-time");
  if (!s.traffic.empty()) {
    o->field_ = field ? std::move(field) : sim::scenario_wave_field(s);
    for (const auto& v : s.traffic) {
      auto t = std::make_unique<Traffic>();
      t->spec = &v;
      t->rao =
          std::make_unique<RaoShip>(*v.hull, nullptr, s.sea.density_kg_m3, 9.81);  // closed form
      t->rao->bind(*o->field_);
      o->traffic_.push_back(std::move(t));
    }
  }
  if (a.given("dis")) {
    const net::Endpoint ep = net::parse_endpoint(a.str("dis"), "--dis");
    net::SenderOptions so;
    so.version = static_cast<std::uint8_t>(ranged(a.number("dis-version"), 6, 7, "--dis-version"));
    so.exercise =
        static_cast<std::uint8_t>(ranged(a.number("dis-exercise"), 1, 255, "--dis-exercise"));
    const auto dr = net::parse_dr_algorithm(a.str("dis-dr"));
    if (!dr || (*dr != net::DrAlgorithm::kRVW && *dr != net::DrAlgorithm::kFVW))
      throw UsageError("--dis-dr: expected rvw (4) or fvw (5), got '" + a.str("dis-dr") + "'");
    so.algorithm = *dr;
    so.absolute_time = a.flag_set("dis-absolute-time");
    const std::vector<double> th = numbers(a.str("dis-thresholds"), "--dis-thresholds", ',', 3, 3);
    if (!(th[0] > 0 && th[1] > 0 && th[2] > 0))
      throw UsageError("--dis-thresholds: each value must be > 0");
    so.position_threshold_m = th[0];
    so.orientation_threshold_rad = ocean::deg_to_rad(th[1]);
    so.heartbeat_s = th[2];
    so.start_utc_s = utc0;
    const std::vector<net::EntityId> ids = entity_ids_for(a, s);
    const int force = ranged(a.number("dis-force"), 0, 255, "--dis-force");
    const std::vector<double> ty = numbers(a.str("dis-type"), "--dis-type", ':', 2, 4);
    net::EntityType type;
    type.country = static_cast<std::uint16_t>(ranged(ty[0], 0, 65535, "--dis-type"));
    type.category = static_cast<std::uint8_t>(ranged(ty[1], 0, 255, "--dis-type"));
    if (ty.size() > 2)
      type.subcategory = static_cast<std::uint8_t>(ranged(ty[2], 0, 255, "--dis-type"));
    if (ty.size() > 3)
      type.specific = static_cast<std::uint8_t>(ranged(ty[3], 0, 255, "--dis-type"));
    o->dis_socket_.emplace(net::UdpSocket::sender(ep));
    o->dis_ = std::make_unique<net::DisSender>(o->frame_, so,
                                               [p = o.get()](std::span<const std::uint8_t> b) {
                                                 if (!p->dis_socket_->send(b)) ++p->send_failures_;
                                               });
    for (std::size_t i = 0; i < o->names_.size(); ++i) {
      net::EntityConfig c;
      c.id = ids[i];
      c.force = static_cast<std::uint8_t>(force);
      c.type = type;  // --dis-type, unless the hull file names its own (dis_entity_type)
      const buoyancy::Hull& hull =
          i < s.vessels.size() ? *s.vessels[i].hull : *s.traffic[i - s.vessels.size()].hull;
      if (!a.given("dis-type") && !hull.dis_entity_type.empty()) {
        const auto& h = hull.dis_entity_type;
        c.type.country = static_cast<std::uint16_t>(h[0]);
        c.type.category = static_cast<std::uint8_t>(h[1]);
        c.type.subcategory = static_cast<std::uint8_t>(h.size() > 2 ? h[2] : 0);
        c.type.specific = static_cast<std::uint8_t>(h.size() > 3 ? h[3] : 0);
      }
      c.marking = o->names_[i];
      o->dis_->add_entity(c);
    }
    o->dis_text_ = ep.text + ", version " + std::to_string(so.version) + ", exercise " +
                   std::to_string(so.exercise) + ", " + net::dr_name(so.algorithm);
    if (a.given("dis-log")) {
      o->dis_log_path_ = a.str("dis-log");
      o->dis_log_ = std::fopen(o->dis_log_path_.c_str(), "w");
      if (!o->dis_log_) throw Error(o->dis_log_path_ + ": cannot write the DIS log");
      std::fprintf(o->dis_log_,
                   "t_s,site,application,entity,marking,x_m,y_m,z_m,heading_deg,pitch_deg,"
                   "roll_deg,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,ecef_x_m,ecef_y_m,"
                   "ecef_z_m,psi_rad,theta_rad,phi_rad,timestamp\n");
      o->dis_->on_sent = [p = o.get()](const net::SentRecord& r) {
        const sim::Attitude at = sim::attitude_of(r.pose.R_WB);
        const auto& q = r.pdu;
        std::fprintf(p->dis_log_,
                     "%.17g,%d,%d,%d,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                     "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.9g,%.9g,%.9g,%u\n",
                     r.t, q.id.site, q.id.application, q.id.entity, q.marking.c_str(),
                     r.pose.p_WB.x(), r.pose.p_WB.y(), r.pose.p_WB.z(),
                     ocean::rad_to_deg(at.heading_rad), ocean::rad_to_deg(at.pitch_rad),
                     ocean::rad_to_deg(at.roll_rad), r.twist.v_WB.x(), r.twist.v_WB.y(),
                     r.twist.v_WB.z(), r.twist.w_WB.x(), r.twist.w_WB.y(), r.twist.w_WB.z(),
                     q.p_E.x(), q.p_E.y(), q.p_E.z(), q.psi, q.theta, q.phi, q.timestamp);
      };
    }
  }
  if (a.given("nmea")) {
    const net::Endpoint ep = net::parse_endpoint(a.str("nmea"), "--nmea");
    net::NmeaOptions no;
    no.start_utc_s = utc0;
    net::parse_nmea_rates(a.str("nmea-rates"), "--nmea-rates", no);
    if (a.given("nmea-noise")) {
      no.noise.enabled = true;
      no.noise.seed = static_cast<std::uint64_t>(
          ranged(a.number("nmea-noise"), 0, 2147483647.0, "--nmea-noise"));
    }
    if (a.given("nmea-vessel")) {
      const std::string want = a.str("nmea-vessel");
      o->nmea_vessel_ = -1;
      for (std::size_t i = 0; i < o->names_.size(); ++i)
        if (o->names_[i] == want) o->nmea_vessel_ = static_cast<int>(i);
      if (o->nmea_vessel_ < 0)
        throw UsageError("--nmea-vessel: no vessel '" + want + "' in " + s.file);
    }
    if (a.given("nmea-log")) {
      o->nmea_log_path_ = a.str("nmea-log");
      o->nmea_log_ = std::fopen(o->nmea_log_path_.c_str(), "w");
      if (!o->nmea_log_) throw Error(o->nmea_log_path_ + ": cannot write the NMEA log");
    }
    o->nmea_socket_.emplace(net::UdpSocket::sender(ep));
    o->nmea_ =
        std::make_unique<net::NmeaSender>(o->frame_, no, [p = o.get()](const std::string& l) {
          if (!p->nmea_socket_->send(l)) ++p->send_failures_;
          if (p->nmea_log_) std::fputs(l.c_str(), p->nmea_log_);
        });
    o->nmea_text_ = ep.text + ", vessel " + o->names_.at(o->nmea_vessel_);
  }
  return o;
}

NetOut::~NetOut() {
  if (dis_log_) std::fclose(dis_log_);
  if (nmea_log_) std::fclose(nmea_log_);
}

void NetOut::update(int i, double t, const Pose& pose, const Twist& twist) {
  if (dis_) dis_->update(i, t, pose, twist);
  if (nmea_ && i == nmea_vessel_) nmea_->update(t, pose, twist);
}

void NetOut::step(const engine::World& w) {
  const double t = w.time();
  const int n = static_cast<int>(w.vessel_count());
  for (int i = 0; i < n; ++i) {
    const engine::VesselTelemetry st = w.state(i);
    update(i, t, st.pose, st.twist);
  }
  for (std::size_t k = 0; k < traffic_.size(); ++k) {
    Traffic& tr = *traffic_[k];
    const sim::VesselSpec& v = *tr.spec;
    const Eigen::Vector2d dir(std::sin(v.heading_rad), std::cos(v.heading_rad));
    const Eigen::Vector2d xy = Eigen::Vector2d(v.x_m, v.y_m) + v.speed_m_s * t * dir;
    const HullPose hp = tr.rao->pose(xy, v.heading_rad, v.speed_m_s, t);
    Pose pose;
    pose.R_WB = hp.R_WH;
    pose.p_WB = hp.p_WH + hp.R_WH * v.hull->cg_H;
    Twist tw;
    if (tr.has_prev && t > tr.t_prev) {
      // v = Δp/Δt; ω from the rotation R_prevᵀ R over the step (body axes), then to world
      const double dt = t - tr.t_prev;
      tw.v_WB = (pose.p_WB - tr.prev.p_WB) / dt;
      const Eigen::AngleAxisd d(tr.prev.R_WB.transpose() * pose.R_WB);
      tw.w_WB = pose.R_WB * (d.axis() * d.angle() / dt);
    } else {
      tw.v_WB = Eigen::Vector3d(dir.x(), dir.y(), 0.0) * v.speed_m_s;
    }
    tr.has_prev = true;
    tr.t_prev = t;
    tr.prev = pose;
    update(n + static_cast<int>(k), t, pose, tw);
  }
  if (real_time_) {
    const double now =
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    if (wall0_ < 0.0) wall0_ = now - t;
    const double ahead = t - (now - wall0_);
    if (ahead > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
  }
}

std::vector<std::string> NetOut::summary_lines() const {
  std::vector<std::string> l;
  char b[256];
  if (dis_) {
    l.push_back("dis: " + dis_text_);
    for (std::size_t i = 0; i < dis_->entity_count(); ++i) {
      const auto& c = dis_->counts(static_cast<int>(i));
      const auto& id = dis_->config(static_cast<int>(i)).id;
      std::snprintf(b, sizeof b,
                    "  %-12s %d:%d:%d  %lld PDUs (position %lld, orientation %lld, heartbeat %lld)",
                    names_[i].c_str(), id.site, id.application, id.entity, c.pdus, c.position,
                    c.orientation, c.heartbeat);
      l.push_back(b);
    }
  }
  if (nmea_) {
    std::string s = "nmea: " + nmea_text_ + ":";
    for (int k = 0; k < net::kSentenceTypes; ++k)
      s += " " + std::string(net::sentence_name(static_cast<net::Sentence>(k))) + " " +
           std::to_string(nmea_->count(static_cast<net::Sentence>(k)));
    l.push_back(s);
  }
  if (send_failures_) l.push_back("net: " + std::to_string(send_failures_) + " datagrams not sent");
  return l;
}

nlohmann::json NetOut::summary_json() const {
  nlohmann::json j = nlohmann::json::object();
  if (dis_) {
    nlohmann::json d = nlohmann::json::array();
    for (std::size_t i = 0; i < dis_->entity_count(); ++i) {
      const auto& c = dis_->counts(static_cast<int>(i));
      const auto& id = dis_->config(static_cast<int>(i)).id;
      d.push_back({{"vessel", names_[i]},
                   {"entity_id", {id.site, id.application, id.entity}},
                   {"pdus", c.pdus},
                   {"position", c.position},
                   {"orientation", c.orientation},
                   {"heartbeat", c.heartbeat}});
    }
    j["dis"] = d;
  }
  if (nmea_) {
    nlohmann::json n;
    for (int k = 0; k < net::kSentenceTypes; ++k)
      n[net::sentence_name(static_cast<net::Sentence>(k))] =
          nmea_->count(static_cast<net::Sentence>(k));
    j["nmea"] = n;
  }
  j["send_failures"] = send_failures_;
  return j;
}

}  // namespace seaway::apps
