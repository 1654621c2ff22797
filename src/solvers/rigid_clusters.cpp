#include "solvers/rigid_clusters.hpp"

#include <stdexcept>

#include "core/parallel.hpp"

namespace freshflow {
namespace {

template <int D>
Vec<D> from_3d(const Eigen::Vector3d& v) {
  Vec<D> out;
  for (int a = 0; a < D; ++a) out[a] = v[a];
  return out;
}

/// I_g = sum m (|s|^2 1 - s s^T) over arms s (3D components).
Eigen::Matrix3d inertia_of(const std::vector<Eigen::Vector3d>& arms, double member_mass) {
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const auto& s : arms)
    inertia += member_mass * (s.squaredNorm() * Eigen::Matrix3d::Identity() - s * s.transpose());
  return inertia;
}

/// omega = I^-1 L; 2D: L_z / I_zz. A body of one particle (or of collinear ones in 3D) has a
/// singular I: the least-squares omega, which is 0 along the line.
template <int D>
Eigen::Vector3d angular_velocity_of(const Eigen::Matrix3d& inertia, const Eigen::Vector3d& l) {
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  if constexpr (D == 2) {
    if (inertia(2, 2) > 0.0) omega[2] = l[2] / inertia(2, 2);
  } else {
    omega = inertia.completeOrthogonalDecomposition().solve(l);
  }
  return omega;
}

}  // namespace

template <int D>
std::vector<std::vector<std::size_t>> body_members(const Particles<D>& particles) {
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto b = particles.body[i];
    if (b < 0) continue;
    if (static_cast<std::size_t>(b) >= members.size()) members.resize(b + 1);
    members[static_cast<std::size_t>(b)].push_back(i);
  }
  return members;
}

template <int D>
void attach_bodies(Particles<D>& particles, double member_mass) {
  const auto members = body_members(particles);
  const std::vector<double> mass(particles.size(), member_mass);  // read for members only
  particles.bodies.clear();
  for (std::size_t b = 0; b < members.size(); ++b) {
    if (members[b].empty()) throw std::invalid_argument("a rigid body id without members");
    particles.bodies.push_back(measure_body<D>(static_cast<std::int32_t>(b), particles.position,
                                               particles.velocity, particles.body, mass));
    for (auto i : members[b])
      particles.body_offset[i] =
          from_3d<D>(as_3d<D>(particles.position[i]) - particles.bodies.back().centre);
  }
}

template <int D>
void move_rigid_bodies(Particles<D>& particles, double dt, bool again) {
  const auto members = body_members(particles);
  const auto update = [&](std::size_t b) {
    const auto& list = members[b];
    if (list.empty()) return;
    RigidBody& body = particles.bodies[b];
    const double m = body.mass / static_cast<double>(list.size());
    const auto count = static_cast<double>(list.size());
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(), centre = Eigen::Vector3d::Zero();
    for (auto i : list)
      velocity += as_3d<D>(particles.velocity[i]), centre += as_3d<D>(particles.position[i]);
    velocity /= count;
    centre /= count;
    // (4.16)-(4.18) with the arms where the members stood at the step's start (again: where the
    // last update placed them).
    const Eigen::Matrix3d turn = body.orientation.toRotationMatrix();
    std::vector<Eigen::Vector3d> arms;
    arms.reserve(list.size());
    Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();
    for (auto i : list) {
      arms.push_back(turn * as_3d<D>(particles.body_offset[i]));
      angular_momentum += m * arms.back().cross(as_3d<D>(particles.velocity[i]) - velocity);
    }
    const Eigen::Vector3d omega = angular_velocity_of<D>(inertia_of(arms, m), angular_momentum);
    const Eigen::Vector3d turn_rate =
        again ? Eigen::Vector3d(omega - body.angular_velocity) : omega;
    const double angle = turn_rate.norm() * dt;
    if (angle > 0.0)
      body.orientation =
          (Eigen::Quaterniond(Eigen::AngleAxisd(angle, turn_rate.normalized())) * body.orientation)
              .normalized();
    const Eigen::Matrix3d turned = body.orientation.toRotationMatrix();
    for (std::size_t k = 0; k < list.size(); ++k)
      arms[k] = turned * as_3d<D>(particles.body_offset[list[k]]);
    body.inertia = inertia_of(arms, m);
    const Eigen::Vector3d spin = angular_velocity_of<D>(body.inertia, angular_momentum);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const auto i = list[k];
      particles.position[i] = from_3d<D>(centre + arms[k]);
      particles.velocity[i] = from_3d<D>(velocity + spin.cross(arms[k]));
    }
    body.centre = centre;
    body.velocity = velocity;
    body.angular_velocity = spin;
  };
  // A parallel region costs more than a few bodies' update (a settling case has one).
  if (members.size() >= 64)
    for_each_index(members.size(), update);
  else
    for (std::size_t b = 0; b < members.size(); ++b) update(b);
}

template void attach_bodies(Particles<2>&, double);
template void attach_bodies(Particles<3>&, double);
template std::vector<std::vector<std::size_t>> body_members(const Particles<2>&);
template std::vector<std::vector<std::size_t>> body_members(const Particles<3>&);
template void move_rigid_bodies(Particles<2>&, double, bool);
template void move_rigid_bodies(Particles<3>&, double, bool);

}  // namespace freshflow
