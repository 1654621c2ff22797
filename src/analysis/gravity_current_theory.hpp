#pragma once
// The viscous gravity current of constant area on a rigid horizontal floor (Huppert 1982).
//
// H. E. Huppert, "The propagation of two-dimensional and axisymmetric viscous gravity currents
// over a rigid horizontal surface", J. Fluid Mech. 121, 43-58 (1982). A long, thin layer of a
// Newtonian fluid of kinematic viscosity nu spreads under gravity g over a no-slip floor by the
// lubrication equation h_t = (g / (3 nu)) (h^3 h_x)_x. With its area A (per unit width) held
// between a symmetry plane x = 0 (here the tank's back wall) and the front x_N, the similarity
// solution is
//   x_N(t) = eta_N (g A^3 t / (3 nu))^(1/5),
//   h(x, t) = eta_N^(2/3) (3 nu A^2 / (g t))^(1/5) (3/10)^(1/3) (1 - x^2 / x_N^2)^(1/3),
// where eta_N follows from the area: eta_N^(5/3) (3/10)^(1/3) int_0^1 (1 - y^2)^(1/3) dy = 1,
// i.e. eta_N = 1.411. It holds once the current is long and thin (its aspect ratio, height
// over length, below about 0.15) and slow (the Reynolds number of the layer small); the early
// collapse of a column is not described by it.

namespace freshflow {

/// eta_N of Huppert's 2D solution, from the area integral (1.4113).
double huppert_front_constant();

/// The similarity solution at one time.
struct ViscousCurrent {
  double front_m = 0.0;        ///< x_N
  double back_height_m = 0.0;  ///< h(0, t), at the symmetry plane (the back wall)
};

/// Huppert's current of area `area` (m^2 per unit width), kinematic viscosity `nu` (m^2/s),
/// gravity `gravity` (m/s^2) at time `time` (s, > 0; at t = 0 the front is 0 and the height
/// infinite, the similarity solution's singular start).
ViscousCurrent huppert_current_2d(double area, double nu, double gravity, double time);

}  // namespace freshflow
