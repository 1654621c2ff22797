#pragma once
// The slow settling of a body between walls: Stokes drag with a wall correction, for checking
// the two-phase model against (docs/dpmp.md, "Settling").
//
// 2D, a cylinder of radius a midway between two plane walls a distance l from its axis each
// (Faxen 1946, as given by Happel & Brenner 1965, Low Reynolds Number Hydrodynamics, 7-5):
//   F / (mu U) = 4 pi / [ln(l/a) - 0.9157 + 1.7244 (a/l)^2 - 1.7302 (a/l)^4
//                        + 2.4056 (a/l)^6 - 4.5913 (a/l)^8]        (per unit length)
// and it settles where F balances its buoyant weight drho g pi a^2.
// 3D, a sphere on the axis of a circular cylinder of radius R (Haberman & Sayre 1958):
//   F = 6 pi mu a U K,  K = (1 - 0.75857 l^5) / (1 - 2.1050 l + 2.0865 l^3 - 1.7068 l^5
//                                                + 0.72603 l^6),  l = a/R,
// balancing drho g 4/3 pi a^3. Both hold at small Reynolds numbers and far from the floor.

#include "core/gravity.hpp"

namespace freshflow::mixture {

/// Faxen's bracket for the cylinder: 4 pi mu U / F; needs a < l (positive for a/l < 0.5).
double faxen_cylinder_mobility(double radius, double wall_distance);

/// The terminal speed (m/s, downward positive) of a cylinder of radius a midway between walls
/// at distance l from its axis, density difference drho (kg/m3), medium viscosity mu (Pa s).
double cylinder_between_walls_speed(double density_difference, double radius, double wall_distance,
                                    double viscosity, double gravity = kStandardGravity);

/// Haberman & Sayre's wall factor K for a sphere on the axis of a tube (a/R < 1).
double haberman_sayre_factor(double radius, double tube_radius);

/// The terminal speed (m/s) of a sphere of radius a on the axis of a tube of radius R.
double sphere_in_tube_speed(double density_difference, double radius, double tube_radius,
                            double viscosity, double gravity = kStandardGravity);

}  // namespace freshflow::mixture
