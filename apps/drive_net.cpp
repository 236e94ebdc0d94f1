#include "apps/drive_net.h"

#include <imgui.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "net/geodesy.h"

namespace seaway::apps {

namespace {

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

void declare_drive_net_flags(ArgParser& a) {
  declare_net_flags(a);
  a.option("dis-remote-size", "LxBxD", "size of the generic hull drawn for remote DIS entities [m]",
           "120x20x12");
}

render::MeshData generic_hull_mesh(const Eigen::Vector3d& s) {
  const float L = float(s.x()) / 2, B = float(s.y()) / 2, D = float(s.z()) / 2, xb = 0.6f * L;
  // deck (z = +D) and keel (z = −D) outlines: stern port, stern starboard, shoulder starboard,
  // bow, shoulder port
  const float ring[5][2] = {{-L, B}, {-L, -B}, {xb, -B}, {L, 0}, {xb, B}};
  render::MeshData m;
  for (float z : {D, -D})
    for (const auto& p : ring) m.positions.insert(m.positions.end(), {p[0], p[1], z});
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    m.indices.insert(m.indices.end(), {a, b, c});
  };
  // deck (counter-clockwise seen from above), keel (reversed), sides
  tri(0, 1, 2), tri(0, 2, 4), tri(4, 2, 3);
  tri(5, 7, 6), tri(5, 9, 7), tri(9, 8, 7);
  for (std::uint32_t i = 0; i < 5; ++i) {
    const std::uint32_t j = (i + 1) % 5;
    tri(i, i + 5, j), tri(j, i + 5, j + 5);
  }
  return m;
}

std::unique_ptr<DriveNet> DriveNet::from_args(const ArgParser& a, const sim::Scenario& s) {
  std::unique_ptr<NetOut> out = NetOut::from_args(a, s);
  if (!out) return nullptr;
  std::unique_ptr<DriveNet> n(new DriveNet());
  n->out_ = std::move(out);
  n->frame_ = net::LocalFrame(origin_for(a, s));
  n->wall0_ = wall_now();
  n->traffic_prev_.resize(s.traffic.size());
  {
    double L, B, D;
    char x1, x2;
    std::stringstream ss(a.str("dis-remote-size"));
    if (!(ss >> L >> x1 >> B >> x2 >> D) || x1 != 'x' || x2 != 'x' || !(L > 0 && B > 0 && D > 0))
      throw UsageError("drive: --dis-remote-size: expected LxBxD in metres, e.g. 120x20x12");
    n->size_m_ = {L, B, D};
  }
  if (a.given("dis")) {
    const net::Endpoint ep = net::parse_endpoint(a.str("dis"), "--dis");
    n->rx_socket_.emplace(net::UdpSocket::receiver(ep));
    // our own entities (echoes on a shared port or multicast loopback) are not remote
    for (const net::EntityId& id : entity_ids_for(a, s)) n->own_.push_back(id);
  }
  return n;
}

void DriveNet::update(const DriveSim& sim) {
  const double t = sim.time();
  if (t != last_t_) {
    const std::size_t n_phys = std::min(sim.vessel_count(), sim.scenario().vessels.size());
    for (std::size_t i = 0; i < n_phys; ++i) {
      const engine::VesselTelemetry st = sim.vessel_state(i);
      out_->update(int(i), t, st.pose, st.twist);
    }
    const std::vector<HullPose> tp = sim.traffic_poses();
    const double dt = t - last_t_;
    for (std::size_t k = 0; k < tp.size() && k < traffic_prev_.size(); ++k) {
      Pose p;
      p.R_WB = tp[k].R_WH;
      p.p_WB = tp[k].p_WH + tp[k].R_WH * sim.traffic()[k].hull->cg_H;
      Twist tw;  // from the change of pose since the last frame
      if (last_t_ >= 0.0 && dt > 0.0) {
        tw.v_WB = (p.p_WB - traffic_prev_[k].p_WB) / dt;
        const Eigen::AngleAxisd d(traffic_prev_[k].R_WB.transpose() * p.R_WB);
        tw.w_WB = p.R_WB * (d.axis() * d.angle() / dt);
      }
      traffic_prev_[k] = p;
      out_->update(int(sim.scenario().vessels.size() + k), t, p, tw);
    }
    last_t_ = t;
  }
  if (!rx_socket_) return;
  const double now = wall_now() - wall0_;
  std::vector<std::uint8_t> buf(65536);
  for (int i = 0; i < 256; ++i) {  // what has arrived; never blocks
    const auto n = rx_socket_->receive(buf, 0);
    if (!n) break;
    const std::span<const std::uint8_t> d(buf.data(), *n);
    const auto p = net::decode(d, nullptr);
    if (p && std::find(own_.begin(), own_.end(), p->id) != own_.end()) {
      ++own_echoes_;
      continue;
    }
    rx_.on_datagram(d, now);
  }
  rx_.expire(now);
}

void DriveNet::draw(render::Renderer& r, std::vector<render::MeshInstance>& meshes) {
  labels_.clear();
  if (rx_.entities().empty()) return;
  if (mesh_ < 0) mesh_ = r.add_mesh(generic_hull_mesh(size_m_));
  const double now = wall_now() - wall0_;
  for (const auto& [id, e] : rx_.entities()) {
    const net::Kinematics k = rx_.state_at(e, now);
    render::MeshInstance m;
    m.mesh = mesh_;
    m.R_WB = frame_.R_WB(k.R_ED);
    m.p_WB = frame_.from_ecef(k.p_E);
    m.color = {0.85f, 0.45f, 0.10f};  // remote: orange
    if (!m.R_WB.allFinite() || !m.p_WB.allFinite()) continue;
    meshes.push_back(m);
    labels_.emplace_back(e.last.marking.empty() ? "?" : e.last.marking,
                         m.p_WB + Eigen::Vector3d(0, 0, size_m_.z()));
  }
}

void DriveNet::panel(const render::Camera& camera, double aspect) {
  const ImVec2 disp = ImGui::GetIO().DisplaySize;
  const Eigen::Matrix4f vp = camera.projection(aspect) * camera.view();
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  for (const auto& [name, p] : labels_) {
    const Eigen::Vector4f c = vp * Eigen::Vector4f(float(p.x()), float(p.y()), float(p.z()), 1);
    if (c.w() <= 0) continue;  // behind the eye
    const float x = (c.x() / c.w() + 1) * 0.5f * disp.x, y = (1 - c.y() / c.w()) * 0.5f * disp.y;
    dl->AddText(ImVec2(x, y), IM_COL32(255, 200, 120, 255), name.c_str());
  }
  ImGui::SetNextWindowPos(ImVec2(disp.x * 0.5f, disp.y - 10.0f), ImGuiCond_FirstUseEver,
                          ImVec2(0.5f, 1.0f));
  ImGui::Begin("Network", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  for (const std::string& l : out_->summary_lines()) ImGui::TextUnformatted(l.c_str());
  if (rx_socket_) {
    const net::ReceiverCounts& c = rx_.counts();
    ImGui::Text("received %lld PDUs, %lld bad, %lld timeouts, %lld own echoes", c.entity_states,
                c.bad(), c.timeouts, own_echoes_);
    for (const auto& [id, e] : rx_.entities())
      ImGui::Text("  %u:%u:%u %-11s %lld PDUs", id.site, id.application, id.entity,
                  e.last.marking.c_str(), e.pdus);
  }
  ImGui::End();
}

}  // namespace seaway::apps
