#pragma once
// The rigid bodies of a run (coarse-aggregate clusters: thesis Section 4.3.3, the Passively
// Moving Solid model): each body is a set of member particles (Particles::body names it) that
// moves as one. The table keeps, per body, what a rigid motion needs between steps:
//   mass m = sum_i m_i, centre r_g = sum_i m_i r_i / m, velocity u_g = sum_i m_i u_i / m,
//   inertia about the centre I_g = sum_i m_i (|s_i|^2 1 - s_i s_i^T), s_i = r_i - r_g,
//   angular velocity omega with I_g omega = L = sum_i m_i s_i x u_i            (4.16)-(4.18),
// and the orientation q, the rotation that takes the body from its reference pose (q = 1 at
// the start) to where it is. The same form serves 2D and 3D: vectors in 3D components (2D: the
// plane z = 0, so omega and L have only a z component and I_g only its zz entry matters), the
// orientation a unit quaternion (2D: a rotation about z).

#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/vec.hpp"

namespace freshflow {

struct RigidBody {
  double mass = 0.0;                                                ///< kg (per metre in 2D)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();                 ///< r_g (m)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< q, unit
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               ///< u_g (m/s)
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< omega (rad/s)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();                ///< I_g (kg m2), world frame
};

/// A point of the particle store in 3D components (2D: z = 0).
template <int D>
Eigen::Vector3d as_3d(const Vec<D>& v) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int a = 0; a < D; ++a) out[a] = v[a];
  return out;
}

/// The mass, centre, velocity, inertia and angular velocity of body `b` from its members
/// (particles whose `body` is b) with masses `mass[i]`; the orientation is left as it is.
/// Throws std::invalid_argument for a body without members or of no mass. 2D takes omega_z =
/// L_z / I_zz; 3D solves I_g omega = L (4.17) (a body of one particle, or of collinear ones,
/// has a singular I_g: its omega is then the least-squares one, 0 along the line).
template <int D>
RigidBody measure_body(std::int32_t b, const std::vector<Vec<D>>& position,
                       const std::vector<Vec<D>>& velocity, const std::vector<std::int32_t>& body,
                       const std::vector<double>& mass, const RigidBody& previous = {}) {
  RigidBody out = previous;
  double m = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero(), momentum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < position.size(); ++i)
    if (body[i] == b)
      m += mass[i], first += mass[i] * as_3d<D>(position[i]),
          momentum += mass[i] * as_3d<D>(velocity[i]);
  if (!(m > 0.0)) throw std::invalid_argument("a rigid body without members or of no mass");
  out.mass = m;
  out.centre = first / m;
  out.velocity = momentum / m;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < position.size(); ++i) {
    if (body[i] != b) continue;
    const Eigen::Vector3d s = as_3d<D>(position[i]) - out.centre;
    inertia += mass[i] * (s.squaredNorm() * Eigen::Matrix3d::Identity() - s * s.transpose());
    angular_momentum += mass[i] * s.cross(as_3d<D>(velocity[i]) - out.velocity);
  }
  out.inertia = inertia;
  out.angular_velocity = Eigen::Vector3d::Zero();
  if constexpr (D == 2) {
    if (inertia(2, 2) > 0.0) out.angular_velocity[2] = angular_momentum[2] / inertia(2, 2);
  } else {
    out.angular_velocity = inertia.completeOrthogonalDecomposition().solve(angular_momentum);
  }
  return out;
}

/// The table of every body 0..count-1 measured from the members, orientations kept from
/// `previous` where it has the body.
template <int D>
std::vector<RigidBody> measure_bodies(std::int32_t count, const std::vector<Vec<D>>& position,
                                      const std::vector<Vec<D>>& velocity,
                                      const std::vector<std::int32_t>& body,
                                      const std::vector<double>& mass,
                                      const std::vector<RigidBody>& previous = {}) {
  std::vector<RigidBody> out;
  for (std::int32_t b = 0; b < count; ++b)
    out.push_back(measure_body<D>(b, position, velocity, body, mass,
                                  b < static_cast<std::int32_t>(previous.size())
                                      ? previous[static_cast<std::size_t>(b)]
                                      : RigidBody{}));
  return out;
}

}  // namespace freshflow
