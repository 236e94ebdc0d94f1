#include "net/geodesy.h"

#include <Eigen/Geometry>
#include <GeographicLib/Geocentric.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

#include "ocean/angles.h"

namespace seaway::net {

Eigen::Matrix3d R_BD() { return Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal(); }

LocalFrame::LocalFrame(const GeoOrigin& origin) : origin_(origin) {
  const auto& earth = GeographicLib::Geocentric::WGS84();
  std::vector<double> M(9);
  // M: the rotation from local east-north-up axes at the point to geocentric axes (row-major).
  earth.Forward(origin.lat_deg, origin.lon_deg, origin.height_m, p_E0_.x(), p_E0_.y(), p_E0_.z(),
                M);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_EW_(r, c) = M[3 * r + c];
}

Geodetic LocalFrame::to_geodetic(const Eigen::Vector3d& p_W) const {
  return ecef_to_geodetic(to_ecef(p_W));
}

Geodetic ecef_to_geodetic(const Eigen::Vector3d& p_E) {
  Geodetic g;
  GeographicLib::Geocentric::WGS84().Reverse(p_E.x(), p_E.y(), p_E.z(), g.lat_deg, g.lon_deg,
                                             g.height_m);
  return g;
}

Eigen::Vector3d geodetic_to_ecef(const Geodetic& g) {
  Eigen::Vector3d p;
  GeographicLib::Geocentric::WGS84().Forward(g.lat_deg, g.lon_deg, g.height_m, p.x(), p.y(), p.z());
  return p;
}

// DIS ψ, θ, φ are the Z-Y-X Euler angles of R_ED (ocean/angles.h, one decomposition for all)
Eigen::Matrix3d rotation_of(const DisEuler& e) {
  return ocean::rotation_of(ocean::ZyxEuler{e.psi, e.theta, e.phi});
}

DisEuler euler_of(const Eigen::Matrix3d& R) {
  const ocean::ZyxEuler z = ocean::zyx_euler_of(R);
  return {z.yaw_rad, z.pitch_rad, z.roll_rad};
}

double rotation_angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = 0.5 * ((a.transpose() * b).trace() - 1.0);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

}  // namespace seaway::net
