#pragma once
// DIS Entity State PDUs for seaway's vessels. For each entity, after every simulation step,
// the sender dead-reckons the last PDU it sent exactly as a receiver would (from the PDU's
// encoded fields, net/dead_reckoning.h) and sends a new PDU when
//   |p_DR − p_true| > position threshold (1 m), or
//   angle(R_DR, R_true) > orientation threshold (3°), or
//   the last PDU is heartbeat_s old (5 s)
// (IEEE 1278.1-2012, 4.6 and Annex E: the standard's default thresholds and heartbeat).
// Acceleration is the change of the world velocity over the last ≥ accel_window_s of steps.
#include <cstdint>
#include <deque>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/frames.h"
#include "net/dead_reckoning.h"
#include "net/dis_pdu.h"
#include "net/geodesy.h"
#include "ocean/constants.h"

namespace seaway::net {

struct SenderOptions {
  std::uint8_t version = 7;
  std::uint8_t exercise = 1;
  DrAlgorithm algorithm = DrAlgorithm::kRVW;
  double position_threshold_m = 1.0;
  double orientation_threshold_rad = ocean::deg_to_rad(3.0);
  double heartbeat_s = 5.0;
  bool absolute_time = false;  ///< absolute timestamps (UTC past the hour) instead of relative
  double start_utc_s = 0.0;    ///< UTC of simulation time 0 (Unix seconds), for absolute time
  double accel_window_s = 0.1;
};

struct EntityConfig {
  EntityId id;
  std::uint8_t force = 1;
  EntityType type;
  std::string marking;
};

struct SenderCounts {
  long long pdus = 0, position = 0, orientation = 0, heartbeat = 0, first = 0;
};

/// What one PDU meant, in seaway's terms (for logs and tests).
struct SentRecord {
  int entity = 0;
  double t = 0.0;
  Pose pose;
  Twist twist;
  EntityStatePdu pdu;
};

class DisSender {
 public:
  using Output = std::function<void(std::span<const std::uint8_t>)>;
  DisSender(const LocalFrame& frame, const SenderOptions& opts, Output out);
  int add_entity(const EntityConfig& c);
  /// After a step: t simulation time [s], the vessel's G pose and twist (world frame).
  /// Returns true when a PDU was sent.
  bool update(int entity, double t, const Pose& pose, const Twist& twist);
  const SenderCounts& counts(int entity) const { return entities_[entity].counts; }
  SenderCounts total() const;
  std::size_t entity_count() const { return entities_.size(); }
  const EntityConfig& config(int entity) const { return entities_[entity].config; }
  /// Called with every PDU sent (optional).
  std::function<void(const SentRecord&)> on_sent;

  /// The kinematics of a body in DIS's frames (ECEF; entity axes).
  Kinematics truth(const Pose& pose, const Twist& twist, const Eigen::Vector3d& a_W) const;

 private:
  struct Entity {
    EntityConfig config;
    SenderCounts counts;
    bool sent = false;
    double t_sent = 0.0;
    Kinematics basis;  ///< what receivers dead-reckon from
    std::deque<std::pair<double, Eigen::Vector3d>> v_history;
  };
  LocalFrame frame_;
  SenderOptions opts_;
  Output out_;
  std::vector<Entity> entities_;
};

/// Appearance word of a surface platform: wake (bits 7–8: 0 none, 1 small, 2 medium, 3 large)
/// from the speed (< 0.5, < 4, < 8, ≥ 8 m/s); everything else 0 (no damage, no smoke, lights
/// off). SISO-REF-010, surface platform appearance.
std::uint32_t surface_appearance(double speed_m_s);

}  // namespace seaway::net
