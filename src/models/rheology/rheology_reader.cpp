#include "models/rheology/rheology_reader.hpp"

#include <fmt/format.h>

#include <map>
#include <utility>

namespace freshflow {
namespace {

template <class Law>
Law read_law(io::CaseReader& reader) {
  if constexpr (requires { Law::read(reader); })
    return Law::read(reader);
  else
    return Law::from_values(io::read_schema(reader, Law::schema()));
}

/// Calls f(Law{}) for every alternative of the variant, in order.
template <class F, std::size_t... I>
void for_each_law(F&& f, std::index_sequence<I...>) {
  (f(std::variant_alternative_t<I, Rheology>{}), ...);
}
template <class F>
void for_each_law(F&& f) {
  for_each_law(f, std::make_index_sequence<std::variant_size_v<Rheology>>{});
}

}  // namespace

std::vector<std::string> rheology_names() {
  std::vector<std::string> names;
  for_each_law([&](auto law) { names.emplace_back(decltype(law)::name); });
  return names;
}

Rheology read_rheology_law(io::CaseReader& reader, const std::string& name) {
  Rheology chosen;
  bool found = false;
  for_each_law([&](auto law) {
    using Law = decltype(law);
    if (!found && name == Law::name) chosen = read_law<Law>(reader), found = true;
  });
  return chosen;
}

Rheology read_rheology(io::CaseReader& reader) {
  const auto name = reader.choice("material.rheology", "newtonian", rheology_names());
  Rheology chosen = read_rheology_law(reader, name);
  const io::Schema own = std::visit([](const auto& l) { return l.schema(); }, chosen);
  // The other laws' keys (that the chosen law does not read), each with the laws it belongs to.
  std::map<std::string, std::vector<std::string>> owners;
  for_each_law([&](auto law) {
    using Law = decltype(law);
    if (name == Law::name) return;
    for (const auto& parameter : Law::schema())
      if (!io::in_schema(own, parameter.key)) owners[parameter.key].emplace_back(Law::name);
  });
  for (const auto& [key, laws] : owners)
    reader.set_aside(key, fmt::format("the rheology law{} \"{}\", not the chosen \"{}\"",
                                      laws.size() > 1 ? "s" : "", fmt::join(laws, "\", \""), name));
  return chosen;
}

}  // namespace freshflow
