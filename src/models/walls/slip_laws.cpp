#include "models/walls/slip_laws.hpp"

#include <fmt/format.h>

#include <map>

#include "core/errors.hpp"

namespace freshflow {

WallSlip read_wall_slip(io::CaseReader& reader) {
  std::vector<std::string> names;
  for_each_slip_law([&](auto law) { names.emplace_back(decltype(law)::name); });
  const bool law_given = reader.has("wall.slip");
  const auto name = reader.choice("wall.slip", "none", names);
  WallSlip wall;
  io::Schema own;
  for_each_slip_law([&](auto law) {
    using Law = decltype(law);
    if (name != Law::name) return;
    own = Law::schema();
    wall = Law::from_values(io::read_schema(reader, own));
  });
  std::map<std::string, std::vector<std::string>> owners;  // other laws' keys, with their laws
  for_each_slip_law([&](auto law) {
    using Law = decltype(law);
    if (name == Law::name) return;
    for (const auto& parameter : Law::schema())
      if (!io::in_schema(own, parameter.key)) owners[parameter.key].emplace_back(Law::name);
  });
  for (const auto& [key, laws] : owners) {
    if (reader.has(key) && !law_given)
      throw InputError(key, "is set but wall.slip is not: say which slip law it is for");
    reader.set_aside(key, fmt::format("the slip law{} \"{}\", not the chosen \"{}\"",
                                      laws.size() > 1 ? "s" : "", fmt::join(laws, "\", \""), name));
  }
  if (wall.active() && wall.law != WallSlip::Law::Free && wall.viscous_constant == 0.0 &&
      wall.yield_stress == 0.0)
    throw InputError("wall.viscous_constant",
                     "and wall.slip_yield_stress are both 0: for a frictionless wall say "
                     "wall.slip = \"free\"");
  return wall;
}

}  // namespace freshflow
