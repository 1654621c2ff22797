#include "models/rheology/regularized_bingham.hpp"

namespace freshflow {

io::Schema RegularizedBingham::schema() {
  const Params defaults;
  return {{"material.plastic_viscosity", "Pa s", io::Limits::positive()},
          {"material.yield_stress", "Pa", io::Limits::non_negative()},
          {"material.regularization", "s", io::Limits::positive(), defaults.regularization}};
}

}  // namespace freshflow
