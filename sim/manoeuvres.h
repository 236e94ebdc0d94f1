#pragma once
// Standard manoeuvres and their IMO measures, computed from a recorded track (so a test can
// check them on synthetic tracks), and the closed-loop zig-zag pilot that drives one.
// Definitions: IMO Resolution MSC.137(76) "Standards for ship manoeuvrability" (2002) and its
// explanatory notes MSC/Circ.1053 (2002); criteria in assets/reference/README.md:
//   turning circle (35° rudder, or the maximum): advance — distance travelled by the
//     midship point along the original course from the rudder order until the heading has
//     changed 90°; tactical diameter — distance travelled perpendicular to the original
//     course when the heading has changed 180°. Criteria: advance ≤ 4.5 L, tactical
//     diameter ≤ 5 L.
//   zig-zag δ/ψ (10/10, 20/20): rudder δ to one side; when the heading has changed ψ from the
//     initial heading, rudder δ to the other side; and so on. The first (second) overshoot
//     is the heading change beyond ψ after the first (second) rudder reversal. Criteria for
//     10/10: first ≤ 10° if L/V < 10 s, ≤ 5 + ½ L/V ° for 10 ≤ L/V < 30 s, ≤ 20° beyond;
//     second ≤ 25°, 17.5 + 0.75 L/V °, 40° likewise; 20/20: first ≤ 25°.
//     Initial turning ability: with 10° rudder, a heading change of 10° within 2.5 L of track.
//   stopping (full astern from full ahead): track reach — distance along the track from the
//     engine order until the ship is dead in the water (forward speed reaches zero);
//     criterion ≤ 15 L (20 L may be accepted for large, slow ships).
// The midship point is taken as G (the body origin): the track is of G.
#include <vector>

namespace seaway::sim {

/// One sample of a vessel's track (world: x east, y north).
struct TrackSample {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0;  ///< G
  double heading_rad = 0.0;     ///< compass heading, clockwise from north, unwrapped [rad]
  double u_m_s = 0.0;           ///< forward speed through the water (body x) [m/s]
};

/// Unwraps a heading to within π of the previous one.
double unwrap_heading(double previous_rad, double heading_rad);

struct TurningCircle {
  bool reached_90 = false, reached_180 = false;
  double advance_m = 0.0;            ///< along the original course at a 90° heading change
  double transfer_m = 0.0;           ///< perpendicular to it at 90°
  double tactical_diameter_m = 0.0;  ///< perpendicular at a 180° heading change
  double time_to_90_s = 0.0, time_to_180_s = 0.0;  ///< from the rudder order
};
/// Track from the rudder order (samples with t ≥ start_s; the first defines the original
/// position and course). Either turning direction; distances are magnitudes. The 90°/180°
/// crossings are interpolated linearly between samples.
TurningCircle turning_circle(const std::vector<TrackSample>& track, double start_s);

struct ZigZag {
  int reversals = 0;                  ///< rudder reversals seen (heading passed ±ψ)
  double first_overshoot_deg = 0.0;   ///< NaN until the first overshoot is complete
  double second_overshoot_deg = 0.0;  ///< NaN until the second is complete
  double initial_turning_m = 0.0;     ///< track length until the heading changed ψ (NaN if never)
};
/// From the heading alone: start_s the first rudder order, switch_rad ψ, first_to_starboard
/// the first rudder side (starboard rudder turns the heading clockwise).
ZigZag zigzag(const std::vector<TrackSample>& track, double start_s, double switch_rad,
              bool first_to_starboard);

struct Stopping {
  bool stopped = false;
  double track_reach_m = 0.0;        ///< along the track until u ≤ 0 (interpolated)
  double head_reach_m = 0.0;         ///< along the original course
  double lateral_deviation_m = 0.0;  ///< perpendicular to it, at the stop
  double time_s = 0.0;               ///< from the engine order to the stop
};
Stopping stopping(const std::vector<TrackSample>& track, double start_s);

/// The zig-zag helmsman: rudder δ to the first side at start_s, reversed each time the
/// heading change from the initial heading reaches ±ψ toward the side the rudder is on.
class ZigZagPilot {
 public:
  ZigZagPilot(double start_s, double rudder_rad, double switch_rad, bool first_to_starboard);
  /// Returns the rudder command (rudder_rad > 0 to port) for time t and unwrapped compass
  /// heading; before start_s returns NaN (keep the vessel's own command).
  double rudder(double t_s, double heading_rad);
  int reversals() const { return reversals_; }

 private:
  double start_s_, delta_, psi_;
  int side_;  // +1: rudder to starboard (heading increasing), −1: to port
  bool started_ = false;
  double psi0_ = 0.0;
  int reversals_ = 0;
};

}  // namespace seaway::sim
