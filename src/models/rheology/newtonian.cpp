#include "models/rheology/newtonian.hpp"

namespace freshflow {

io::Schema Newtonian::schema() {
  return {{"material.plastic_viscosity", "Pa s", io::Limits::positive()}};
}

}  // namespace freshflow
