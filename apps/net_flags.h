#pragma once
// The network flags shared by seaway run and seaway drive (--dis, --nmea and their options)
// and NetOut, which sends every vessel's Entity State PDUs and one vessel's NMEA sentences
// (net/: docs/interop.md).
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "buoyancy/panel_forces.h"
#include "engine/world.h"
#include "net/dis_sender.h"
#include "net/geodesy.h"
#include "net/nmea.h"
#include "net/udp_socket.h"
#include "sim/scenario.h"

namespace seaway::apps {

/// Declares --dis, --dis-version, --dis-exercise, --dis-dr, --dis-id, --dis-force, --dis-type,
/// --dis-absolute-time, --dis-log, --origin, --start-time, --nmea, --nmea-vessel,
/// --nmea-rates, --nmea-noise, --nmea-log.
void declare_net_flags(ArgParser& a);
/// (also --real-time)
/// --origin LAT,LON[,H] (default 0,0,0).
net::GeoOrigin origin_from(const ArgParser& a);
/// --start-time (default 2025-06-21T12:00:00Z) as Unix seconds.
double start_utc_from(const ArgParser& a);
/// The origin and start time of a scenario run: the flag when given, else the scenario's
/// "geo" block, else the flag's default.
net::GeoOrigin origin_for(const ArgParser& a, const sim::Scenario& s);
double start_utc_for(const ArgParser& a, const sim::Scenario& s);
/// The DIS entity ID of each vessel (physics vessels, then traffic): its scenario
/// "dis_entity_id" when given, else SITE:APP:FIRST + index from --dis-id. Duplicates rejected.
std::vector<net::EntityId> entity_ids_for(const ArgParser& a, const sim::Scenario& s);

class NetOut {
 public:
  /// nullptr when neither --dis nor --nmea was given. Vessels: the scenario's physics vessels
  /// then its traffic, entity numbers first, first + 1, … (--dis-id SITE:APP:FIRST).
  /// field: the scenario's wave field when the caller has built it (nullptr: built here).
  static std::unique_ptr<NetOut> from_args(const ArgParser& a, const sim::Scenario& s,
                                           std::shared_ptr<const ocean::WaveField> field = nullptr);
  ~NetOut();
  /// Vessel i (physics vessels, then traffic) after a step at simulation time t.
  void update(int i, double t, const Pose& pose, const Twist& twist);
  /// After a step of seaway run (sim::RunOptions::on_step): every physics vessel of the
  /// world, then the traffic on its straight course with its closed-form RAO heave and pitch
  /// (twist from the change of pose over the step). With --real-time, waits until the wall
  /// clock has caught up with the simulation time.
  void step(const engine::World& w);
  bool dis() const { return dis_ != nullptr; }
  bool nmea() const { return nmea_ != nullptr; }
  /// Text lines for the run summary.
  std::vector<std::string> summary_lines() const;
  nlohmann::json summary_json() const;

 private:
  NetOut();
  struct Traffic;
  std::vector<std::string> names_;
  std::optional<net::UdpSocket> dis_socket_, nmea_socket_;
  std::unique_ptr<net::DisSender> dis_;
  std::unique_ptr<net::NmeaSender> nmea_;
  int nmea_vessel_ = 0;
  std::string dis_text_, nmea_text_;
  long long send_failures_ = 0;
  std::FILE* dis_log_ = nullptr;
  std::FILE* nmea_log_ = nullptr;
  std::string dis_log_path_, nmea_log_path_;
  net::LocalFrame frame_;
  std::vector<std::unique_ptr<Traffic>> traffic_;
  std::shared_ptr<const ocean::WaveField> field_;
  bool real_time_ = false;
  double wall0_ = -1.0;
};

}  // namespace seaway::apps
