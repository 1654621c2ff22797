#pragma once
// The deposit a Bingham fluid leaves on a horizontal no-slip floor, from shallow-layer theory.
//
// A long, thin layer stops where the yield stress tau_0 holds the hydrostatic thrust: the shear
// stress on the floor, rho g h |dh/dx| in two dimensions, is at most tau_0, and a layer that
// came to rest by a slow viscous approach is at that limit everywhere. In a channel of width l
// the two side walls carry tau_0 too, and the balance of a slice reads
//   dh/dx = -(tau_0 / (rho g)) (1/h + 2/l)           (Roussel 2007, the LCPC box),
// whose limit l -> infinity is the plane deposit
//   h(x) = sqrt(2 tau_0 (x_f - x) / (rho g))          (Liu & Mei 1989),
// x measured from the back wall (a symmetry plane) and x_f the run-out. With the area A (per unit
// width) of the released column, int_0^{x_f} h dx = A gives in 2D
//   x_f = (3 A / 2)^(2/3) (rho g / (2 tau_0))^(1/3),  h(0) = sqrt(2 tau_0 x_f / (rho g)).
// In the channel, integrating from the front (h = 0) back, with k = tau_0 / (rho g),
//   x_f - x = (1/k) int_0^h s ds / (1 + 2 s / l),   A = (1/k) int_0^{h(0)} s^2 ds / (1 + 2 s / l),
// so h(0) solves the second and x_f is the first at h(0).
//
// Sources: K. F. Liu and C. C. Mei, "Slow spreading of a sheet of Bingham fluid on an inclined
// plane", J. Fluid Mech. 207, 505-529 (1989); N. J. Balmforth, R. V. Craster, A. C. Rust and
// R. Sassi, "Viscoplastic flow over an inclined surface", J. Non-Newtonian Fluid Mech. 139,
// 103-127 (2006), for the slow approach to this state from below (the front creeps up to x_f);
// N. Roussel, "The LCPC BOX: a cheap and simple technique for yield stress measurements of SCC",
// Materials and Structures 40, 889-896 (2007), for the channel. Valid where the deposit is long
// and thin, tau_0 / (rho g H) a few per cent for a column of height H.

#include <limits>

namespace freshflow {

struct BinghamDeposit {
  double runout_m = 0.0;       ///< x_f, from the back wall
  double back_height_m = 0.0;  ///< h(0)
};

/// The plane (2D) deposit of area `area` (m^2 per unit width).
BinghamDeposit bingham_deposit_2d(double area, double yield_stress, double density, double gravity);

/// h(x) of the plane deposit ending at `runout` (0 beyond it).
double bingham_deposit_height_2d(double x, double runout, double yield_stress, double density,
                                 double gravity);

/// The deposit in a channel of width `width` (no-slip side walls); an infinite width is the
/// plane deposit.
BinghamDeposit bingham_deposit_channel(double area, double yield_stress, double density,
                                       double gravity,
                                       double width = std::numeric_limits<double>::infinity());

/// x_f - x where the channel deposit is `height` high: the first integral above.
double bingham_channel_distance_from_front(double height, double yield_stress, double density,
                                           double gravity, double width);

}  // namespace freshflow
