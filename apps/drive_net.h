#pragma once
// seaway drive on the network (--dis, --nmea; docs/interop.md): after each frame's physics
// every scenario vessel (physics and RAO traffic) goes out as Entity State PDUs and the
// selected vessel as NMEA, and the --dis address is also listened on: remote entities (any
// entity ID seaway is not sending itself) are dead-reckoned on the arrival clock, drawn with a
// generic hull of --dis-remote-size, named by their marking, and dropped after 12 s of silence.
// Vessels spawned during the session are not sent.
#include <memory>
#include <optional>
#include <vector>

#include "apps/cli.h"
#include "apps/drive_sim.h"
#include "apps/net_flags.h"
#include "net/dis_receiver.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace seaway::apps {

/// declare_net_flags and --dis-remote-size.
void declare_drive_net_flags(ArgParser& a);

class DriveNet {
 public:
  /// nullptr without --dis and --nmea.
  static std::unique_ptr<DriveNet> from_args(const ArgParser& a, const sim::Scenario& s);
  /// After the frame's physics: send (on new simulation time), receive, expire.
  void update(const DriveSim& sim);
  /// Remote entities' instances (their mesh registered with r on first use).
  void draw(render::Renderer& r, std::vector<render::MeshInstance>& meshes);
  /// Labels at the remote ships (the marking) and a "Network" panel.
  void panel(const render::Camera& camera, double aspect);

 private:
  DriveNet() = default;
  std::unique_ptr<NetOut> out_;
  std::optional<net::UdpSocket> rx_socket_;
  net::DisReceiver rx_{net::TimeBase::kArrival};
  net::LocalFrame frame_;
  std::vector<net::EntityId> own_;
  Eigen::Vector3d size_m_{120.0, 20.0, 12.0};  // length, beam, depth
  int mesh_ = -1;
  double last_t_ = -1.0;
  double wall0_ = 0.0;
  long long own_echoes_ = 0;
  std::vector<Pose> traffic_prev_;
  std::vector<std::pair<std::string, Eigen::Vector3d>> labels_;
  std::string text_;
};

/// A generic closed hull of length L, beam B, depth D about its centre (body frame: x forward,
/// y port, z up): a box with a pointed bow over the forward fifth.
render::MeshData generic_hull_mesh(const Eigen::Vector3d& size_m);

}  // namespace seaway::apps
