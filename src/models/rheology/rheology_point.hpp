#pragma once
// What a rheology law may depend on at a particle.

namespace freshflow {

/// The state a law's viscosity is evaluated at: the shear rate (3.16), the pressure (VGM's
/// normal stress) and how long the particle has been in shear failure (VGM's t - t_f).
struct RheologyPoint {
  double shear_rate = 0.0;     ///< 1/s
  double pressure = 0.0;       ///< Pa
  double shearing_time = 0.0;  ///< s
};

}  // namespace freshflow
