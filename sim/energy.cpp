#include "sim/energy.h"

#include "buoyancy/clipping.h"

namespace seaway::sim {

CalmWaterEnergy::CalmWaterEnergy(const buoyancy::Hull& hull, double rho, double g)
    : hull_(&hull), rho_(rho), g_(g), mesh_B_(hull.mesh_B()) {
  inertia_ = hull.mass_matrix() + hull.added_mass;
  w_.resize(mesh_B_.vertices.size());
}

double CalmWaterEnergy::potential_J(const Pose& pose) {
  for (std::size_t i = 0; i < w_.size(); ++i) w_[i] = pose.p_WB + pose.R_WB * mesh_B_.vertices[i];
  double zm = 0.0, vol = 0.0;
  std::array<buoyancy::ClipTriangle, 2> out;
  for (const auto& t : mesh_B_.triangles) {
    const std::array<double, 3> depth = {-w_[t[0]].z(), -w_[t[1]].z(), -w_[t[2]].z()};
    if (!(depth[0] > 0.0 || depth[1] > 0.0 || depth[2] > 0.0)) continue;  // dry
    const int n = buoyancy::clip_triangle(depth, out);
    for (int k = 0; k < n; ++k) {
      Eigen::Vector3d q[3];
      for (int v = 0; v < 3; ++v) {
        q[v].setZero();
        for (int j = 0; j < 3; ++j) q[v] += out[k][v].w[j] * w_[t[j]];
        if (out[k][v].on_surface) q[v].z() = 0.0;  // the crossing lies on z = 0
      }
      const double anz = 0.5 * (q[1] - q[0]).cross(q[2] - q[0]).z();  // n_z dA
      const double z0 = q[0].z(), z1 = q[1].z(), z2 = q[2].z();
      // ∫ ½ z² n_z dA = n_z A (Σ z_i² + Σ_{i<j} z_i z_j) / 12;  ∇ = ∫ z n_z dA = n_z A Σ z_i / 3
      zm += anz * (z0 * z0 + z1 * z1 + z2 * z2 + z0 * z1 + z1 * z2 + z2 * z0) / 12.0;
      vol += anz * (z0 + z1 + z2) / 3.0;
    }
  }
  z_moment_ = zm;
  volume_ = vol;
  return hull_->mass_kg * g_ * pose.p_WB.z() - rho_ * g_ * zm;
}

double CalmWaterEnergy::kinetic_J(const Pose& pose, const Twist& twist) const {
  Eigen::Matrix<double, 6, 1> nu;
  nu << pose.R_WB.transpose() * twist.v_WB, pose.R_WB.transpose() * twist.w_WB;
  return 0.5 * nu.dot(inertia_ * nu);
}

}  // namespace seaway::sim
