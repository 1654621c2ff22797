#include "mixture/bounded_settling.hpp"

#include <cmath>

namespace freshflow::mixture {

double faxen_cylinder_mobility(double radius, double wall_distance) {
  const double k = radius / wall_distance;
  const double k2 = k * k;
  return std::log(1.0 / k) - 0.9157 + k2 * (1.7244 + k2 * (-1.7302 + k2 * (2.4056 - 4.5913 * k2)));
}

double cylinder_between_walls_speed(double density_difference, double radius, double wall_distance,
                                    double viscosity, double gravity) {
  // drho g pi a^2 = 4 pi mu U / bracket  ->  U = drho g a^2 bracket / (4 mu)
  return density_difference * gravity * radius * radius *
         faxen_cylinder_mobility(radius, wall_distance) / (4.0 * viscosity);
}

double haberman_sayre_factor(double radius, double tube_radius) {
  const double l = radius / tube_radius;
  const double l3 = l * l * l, l5 = l3 * l * l, l6 = l5 * l;
  return (1.0 - 0.75857 * l5) / (1.0 - 2.1050 * l + 2.0865 * l3 - 1.7068 * l5 + 0.72603 * l6);
}

double sphere_in_tube_speed(double density_difference, double radius, double tube_radius,
                            double viscosity, double gravity) {
  // drho g 4/3 pi a^3 = 6 pi mu a U K
  return 2.0 * density_difference * gravity * radius * radius /
         (9.0 * viscosity * haberman_sayre_factor(radius, tube_radius));
}

}  // namespace freshflow::mixture
