#pragma once
// The rigid motion of coarse-aggregate clusters: the Passively Moving Solid model (Koshizuka,
// Nobe & Oka 1998) as the thesis uses it (4.3.4, (4.16)-(4.20)). The fluid step moves each
// elementary particle as a fluid particle of the aggregate's phase (gravity, viscosity (4.5)/
// (4.7), pressure (4.9)); then, per body with members i of mass m_i and total mass M,
//
//   u_g     = sum m_i u_i' / M                        the momentum the fluid step gave it
//   r_g'    = sum m_i r_i' / M                        the mean displacement it gave
//   L       = sum m_i (r_i^n - r_g^n) x (u_i' - u_g)  (4.16), arms at the step's start
//   omega   = (I_g^n)^-1 L                            (4.17)-(4.18)
//   q^{n+1} = exp(omega dt) q^n                       a rotation by |omega| dt about omega
//   r_i^{n+1} = r_g' + R(q^{n+1}) s_i                 (4.19), s_i the body-frame offset
//   u_i^{n+1} = u_g + omega' x (r_i^{n+1} - r_g'),    omega' = (I_g^{n+1})^-1 L   (4.20)
//
// Two departures from the literal (4.19)-(4.20), both so that a body stays a rigid body:
// (4.19) turns the members by omega x s dt, which lengthens every arm by a factor
// sqrt(1 + |omega dt|^2) a step; here they are placed by the rotation itself from their fixed
// body-frame offsets, so member distances hold to round-off over any number of steps. And the
// new velocities take omega' from the turned inertia I_g^{n+1} = R I_ref R^T, so that the
// members carry exactly the angular momentum L: a body tumbling in vacuum keeps its momentum
// and angular momentum to round-off (in 2D I_zz does not turn and omega' = omega).

#include <vector>

#include "core/particles.hpp"

namespace freshflow {

/// Fills the rigid-body table from the members where they stand (Particles::body), each member
/// of mass `member_mass`: each body as measure_body (core/rigid_body.hpp) finds it, with the
/// identity orientation, and every member's body-frame offset s_i = r_i - r_g. A geometry
/// calls it once, after placing the members; throws std::invalid_argument for a body id
/// without members.
template <int D>
void attach_bodies(Particles<D>& particles, double member_mass);

/// The members of each body, by index into the particles (bodies without members: empty).
template <int D>
std::vector<std::vector<std::size_t>> body_members(const Particles<D>& particles);

/// The rigid update above, for every body, after a fluid step of length dt that moved the
/// members to r_i' with velocities u_i' (the particles' own position and velocity). Updates
/// Particles::bodies (centre, orientation, velocity, angular velocity, world inertia).
/// `again` = true for a further update in the same step (a further pressure projection moved
/// the members of bodies updated once already): the arms are then where the members stand
/// now, and the body turns only by the change of omega times dt, so that over the step it turns
/// by the last omega times dt.
template <int D>
void move_rigid_bodies(Particles<D>& particles, double dt, bool again = false);

}  // namespace freshflow
