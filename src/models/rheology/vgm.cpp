#include "models/rheology/vgm.hpp"

#include <fmt/format.h>

#include <numbers>

#include "core/errors.hpp"

namespace freshflow {

io::Schema Vgm::schema() {
  using io::Limits;
  const auto angle = Limits::between(0.0, std::numbers::pi / 2);
  return {{"material.vgm.mu0", "Pa s", Limits::positive()},
          {"material.vgm.gamma_dot_f", "1/s", Limits::positive()},
          {"material.vgm.kappa", "", Limits::non_negative()},
          {"material.vgm.theta_f", "rad", angle},
          {"material.vgm.phi", "rad", angle},
          {"material.vgm.c_w1", "Pa", Limits::non_negative()},
          {"material.vgm.pressure_dependence", "", Limits::any(), 1.0, true}};
}

Vgm Vgm::read(io::CaseReader& reader) {
  const Vgm law = from_values(io::read_schema(reader, schema()));
  if (law.p.theta_f + law.p.phi >= std::numbers::pi / 2)
    throw InputError("material.vgm.phi",
                     fmt::format("theta_f + phi = {:g} rad must stay below pi/2 (tan(theta + phi) "
                                 "of (3.19) is infinite there)",
                                 law.p.theta_f + law.p.phi));
  return law;
}

}  // namespace freshflow
