// ctest-labels: unit
// DisSender's thresholds and heartbeat (IEEE 1278.1-2012 defaults: 1 m, 3°, 5 s) on exact
// motions, and DisReceiver's table: one entry per entity ID, dead-reckoned with the sender's
// algorithm, dropped after 12 s of silence, bad datagrams counted.
#include "net/dis_sender.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "net/dis_receiver.h"

namespace seaway::net {
namespace {

struct Capture {
  std::vector<std::vector<std::uint8_t>> pdus;
  DisSender::Output out() {
    return [this](std::span<const std::uint8_t> b) { pdus.emplace_back(b.begin(), b.end()); };
  }
};

// a steady turn in the world frame starting north at the origin, turning to starboard
void turn_state(double V, double r, double t, Pose& p, Twist& tw) {
  const double h = r * t, rho = V / r;
  p.p_WB = {rho * (1 - std::cos(h)), rho * std::sin(h), 0};
  p.R_WB = Eigen::AngleAxisd(M_PI / 2 - h, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tw.v_WB = {V * std::sin(h), V * std::cos(h), 0};
  tw.w_WB = {0, 0, -r};
}

long long turn_pdus(DrAlgorithm a, double T) {
  Capture c;
  SenderOptions o;
  o.algorithm = a;
  DisSender s(LocalFrame({10, 20, 0}), o, c.out());
  s.add_entity({});
  Pose p;
  Twist tw;
  for (int k = 0; k <= static_cast<int>(T / 0.05); ++k) {
    turn_state(8.0, 1.0 * M_PI / 180, k * 0.05, p, tw);
    s.update(0, k * 0.05, p, tw);
  }
  EXPECT_EQ(static_cast<long long>(c.pdus.size()), s.counts(0).pdus);
  return s.counts(0).pdus;
}

TEST(DisSender, HeartbeatOnlyWhenStill) {
  Capture c;
  DisSender s(LocalFrame({0, 0, 0}), {}, c.out());
  s.add_entity({{1, 2, 3}, 3, {}, "still"});
  Pose p;
  for (int k = 0; k <= 6000; ++k) s.update(0, k * 0.005, p, {});  // 30 s
  EXPECT_EQ(s.counts(0).pdus, 7);                                 // t = 0, 5, …, 30
  EXPECT_EQ(s.counts(0).heartbeat, 6);
  const auto q = decode(c.pdus.back(), nullptr);
  ASSERT_TRUE(q);
  EXPECT_EQ(q->marking, "still");
  EXPECT_EQ(q->id, (EntityId{1, 2, 3}));
  EXPECT_EQ(q->force, 3);
  EXPECT_NEAR(dis_timestamp_seconds(q->timestamp), 30.0, 1e-5);
}

TEST(DisSender, SteadyTurnSendsFewPdusWithRotationFewerThanFixed) {
  // 1°/s at 8 m/s for 60 s: FVW's fixed orientation is 3° off after 3 s, RVW's exact
  const long long rvw = turn_pdus(DrAlgorithm::kRVW, 60), fvw = turn_pdus(DrAlgorithm::kFVW, 60);
  EXPECT_LE(rvw, 60 / 5 + 1 + 2);  // heartbeats (and a position PDU or two)
  EXPECT_GE(fvw, 60 / 3);
}

TEST(DisSender, PositionThreshold) {
  // a ship that stops dead at t = 2 s after sailing at 2 m/s: the receivers' picture runs on at
  // 2 m/s, 1 m off after 0.5 s
  Capture c;
  SenderOptions o;
  o.algorithm = DrAlgorithm::kFVW;
  DisSender s(LocalFrame({0, 0, 0}), o, c.out());
  s.add_entity({});
  double t_sent = -1;
  s.on_sent = [&](const SentRecord& r) { t_sent = r.t; };
  Pose p;
  Twist tw;
  for (int k = 0; k <= 400; ++k) {
    const double t = k * 0.01;
    tw.v_WB = t < 2.0 ? Eigen::Vector3d(0, 2, 0) : Eigen::Vector3d::Zero();
    p.p_WB = {0, 2 * std::min(t, 2.0), 0};
    s.update(0, t, p, tw);
  }
  EXPECT_EQ(s.counts(0).position, 1);
  // the acceleration estimate (Δv over 0.1 s) sees the stop: sent within 0.5 s + one window
  EXPECT_GT(t_sent, 2.0);
  EXPECT_LT(t_sent, 2.6);
}

TEST(DisReceiver, TracksEntitiesDeadReckonsAndTimesOut) {
  Capture c;
  SenderOptions o;
  DisSender s(LocalFrame({0, 0, 0}), o, c.out());
  s.add_entity({{1, 1, 1}, 1, {}, "a"});
  s.add_entity({{1, 1, 2}, 1, {}, "b"});
  Pose p;
  Twist tw;
  tw.v_WB = {3, 0, 0};
  s.update(0, 0.0, p, tw);
  s.update(1, 0.0, p, {});
  DisReceiver rx(TimeBase::kTimestamp);
  for (const auto& d : c.pdus) rx.on_datagram(d, 100.0);
  ASSERT_EQ(rx.entities().size(), 2u);
  const RemoteEntity& a = rx.entities().at({1, 1, 1});
  const LocalFrame f({0, 0, 0});
  EXPECT_NEAR((f.from_ecef(rx.state_at(a, 4.0).p_E) - Eigen::Vector3d(12, 0, 0)).norm(), 0, 1e-6);
  // bad datagrams
  std::vector<std::uint8_t> bad = c.pdus[0];
  bad.resize(50);
  rx.on_datagram(bad, 101.0);
  bad = c.pdus[0];
  bad[2] = 99;
  rx.on_datagram(bad, 101.0);
  EXPECT_EQ(rx.counts().truncated, 1);
  EXPECT_EQ(rx.counts().unknown_type, 1);
  EXPECT_EQ(rx.counts().entity_states, 2);
  // "b" keeps talking, "a" falls silent: gone 12 s after its last PDU
  rx.on_datagram(c.pdus[1], 110.0);
  EXPECT_TRUE(rx.expire(111.9).empty());
  const auto gone = rx.expire(112.1);
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0], (EntityId{1, 1, 1}));
  EXPECT_EQ(rx.entities().size(), 1u);
}

TEST(DisReceiver, UnwrapsTimestampsPastTheHour) {
  EntityStatePdu p;
  DisReceiver rx(TimeBase::kTimestamp);
  p.timestamp = dis_timestamp(3599.0, false);
  rx.on_datagram(encode(p), 0);
  p.timestamp = dis_timestamp(3604.0, false);  // 4 s past the next hour
  rx.on_datagram(encode(p), 5);
  EXPECT_NEAR(rx.entities().begin()->second.t_basis, 3604.0, 1e-5);
}

}  // namespace
}  // namespace seaway::net
