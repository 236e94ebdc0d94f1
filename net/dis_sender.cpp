#include "net/dis_sender.h"

#include <cmath>

namespace seaway::net {

std::uint32_t surface_appearance(double speed) {
  const std::uint32_t wake = speed < 0.5 ? 0 : speed < 4.0 ? 1 : speed < 8.0 ? 2 : 3;
  return wake << 7;
}

DisSender::DisSender(const LocalFrame& frame, const SenderOptions& opts, Output out)
    : frame_(frame), opts_(opts), out_(std::move(out)) {}

int DisSender::add_entity(const EntityConfig& c) {
  Entity e;
  e.config = c;
  entities_.push_back(std::move(e));
  return static_cast<int>(entities_.size()) - 1;
}

SenderCounts DisSender::total() const {
  SenderCounts s;
  for (const auto& e : entities_) {
    s.pdus += e.counts.pdus;
    s.position += e.counts.position;
    s.orientation += e.counts.orientation;
    s.heartbeat += e.counts.heartbeat;
    s.first += e.counts.first;
  }
  return s;
}

Kinematics DisSender::truth(const Pose& pose, const Twist& tw, const Eigen::Vector3d& a_W) const {
  Kinematics k;
  k.p_E = frame_.to_ecef(pose.p_WB);
  k.R_ED = frame_.R_ED(pose.R_WB);
  k.v_E = frame_.R_EW() * tw.v_WB;
  k.a_E = frame_.R_EW() * a_W;
  // ω in entity axes: ω_D = R_BDᵀ R_WBᵀ ω_W
  k.w_D = R_BD().transpose() * pose.R_WB.transpose() * tw.w_WB;
  return k;
}

bool DisSender::update(int i, double t, const Pose& pose, const Twist& twist) {
  Entity& e = entities_[i];
  // acceleration: Δv over the last ≥ accel_window_s
  e.v_history.emplace_back(t, twist.v_WB);
  while (e.v_history.size() > 2 && t - e.v_history[1].first >= opts_.accel_window_s)
    e.v_history.pop_front();
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  const double span = t - e.v_history.front().first;
  if (span > 0.0) a_W = (twist.v_WB - e.v_history.front().second) / span;
  const Kinematics k = truth(pose, twist, a_W);

  enum { kNo, kFirst, kPos, kOri, kBeat } why = kNo;
  if (!e.sent) {
    why = kFirst;
  } else {
    const double dt = t - e.t_sent;
    const Kinematics dr = extrapolate(e.basis, opts_.algorithm, dt);
    if ((dr.p_E - k.p_E).norm() > opts_.position_threshold_m)
      why = kPos;
    else if (rotation_angle_between(dr.R_ED, k.R_ED) > opts_.orientation_threshold_rad)
      why = kOri;
    else if (dt >= opts_.heartbeat_s - 1e-9)
      why = kBeat;
  }
  if (why == kNo) return false;

  EntityStatePdu p;
  p.version = opts_.version;
  p.exercise = opts_.exercise;
  p.timestamp = dis_timestamp(opts_.absolute_time ? opts_.start_utc_s + t : t, opts_.absolute_time);
  p.id = e.config.id;
  p.force = e.config.force;
  p.type = e.config.type;
  p.alt_type = e.config.type;
  p.v_E = k.v_E.cast<float>();
  p.p_E = k.p_E;
  const DisEuler eu = euler_of(k.R_ED);
  p.psi = static_cast<float>(eu.psi);
  p.theta = static_cast<float>(eu.theta);
  p.phi = static_cast<float>(eu.phi);
  p.appearance = surface_appearance(twist.v_WB.norm());
  p.dr = opts_.algorithm;
  p.a_E = k.a_E.cast<float>();
  p.w_D = k.w_D.cast<float>();
  p.marking = e.config.marking.substr(0, 11);
  const std::vector<std::uint8_t> bytes = encode(p);
  out_(bytes);
  e.sent = true;
  e.t_sent = t;
  e.basis = kinematics_of(p);
  ++e.counts.pdus;
  switch (why) {
    case kFirst:
      ++e.counts.first;
      break;
    case kPos:
      ++e.counts.position;
      break;
    case kOri:
      ++e.counts.orientation;
      break;
    default:
      ++e.counts.heartbeat;
  }
  if (on_sent) on_sent({i, t, pose, twist, p});
  return true;
}

}  // namespace seaway::net
