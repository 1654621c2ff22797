#pragma once
// The wall slip laws as types (`wall.slip`): each carries its name, the law the solvers apply
// (WallSlip::Law) and its parameter schema; WallSlip is what the solvers consume. Murata's
// boundary slippage resistance (3.20) and the tribological slip layer (5.1) share the form
// tau = k V + tau_0 and so their keys; "none" is the no-slip wall, "free" the frictionless one.
// A new slip law is one alternative added to `SlipLaws` (docs/extending.md).

#include <string>
#include <variant>
#include <vector>

#include "io/parameter_schema.hpp"
#include "models/walls/wall_slip.hpp"

namespace freshflow {

/// k (`wall.viscous_constant`, Pa s/m), tau_0 (`wall.slip_yield_stress`, Pa) and V_reg
/// (`wall.slip_regularization_velocity`, m/s, default 1e-4).
inline io::Schema sliding_wall_schema() {
  return {{"wall.viscous_constant", "Pa s/m", io::Limits::non_negative()},
          {"wall.slip_yield_stress", "Pa", io::Limits::non_negative()},
          {"wall.slip_regularization_velocity", "m/s", io::Limits::positive(),
           WallSlip{}.regularization_velocity}};
}

/// A law of the form tau = k V + tau_0, with its name and WallSlip::Law.
template <WallSlip::Law kLaw>
struct SlidingWallLaw {
  static constexpr WallSlip::Law law = kLaw;
  static io::Schema schema() { return sliding_wall_schema(); }
  static WallSlip from_values(const std::vector<double>& v) {
    return {kLaw, v.at(0), v.at(1), v.at(2)};
  }
  static std::vector<double> values(const WallSlip& w) {
    return {w.viscous_constant, w.yield_stress, w.regularization_velocity};
  }
};

/// No slip: the wall's velocity is the fluid's at the wall; no keys.
struct NoSlip {
  static constexpr const char* name = "none";
  static constexpr WallSlip::Law law = WallSlip::Law::None;
  static io::Schema schema() { return {}; }
  static WallSlip from_values(const std::vector<double>&) { return {}; }
  static std::vector<double> values(const WallSlip&) { return {}; }
};

/// The frictionless wall: no tangential stress at all (k = tau_0 = 0); no keys.
struct FreeSlip {
  static constexpr const char* name = "free";
  static constexpr WallSlip::Law law = WallSlip::Law::Free;
  static io::Schema schema() { return {}; }
  static WallSlip from_values(const std::vector<double>&) { return {WallSlip::Law::Free}; }
  static std::vector<double> values(const WallSlip&) { return {}; }
};

/// Murata's boundary slippage resistance tau = alpha V + A (3.20), mortar in the L-box.
struct MurataSlip : SlidingWallLaw<WallSlip::Law::Murata> {
  static constexpr const char* name = "murata";
};

/// The tribological slip layer tau = eta_L V + tau_L0 (5.1), concrete in a pipe.
struct TribologicalSlip : SlidingWallLaw<WallSlip::Law::Tribological> {
  static constexpr const char* name = "tribological";
};

using SlipLaws = std::variant<NoSlip, FreeSlip, MurataSlip, TribologicalSlip>;

/// Calls f(Law{}) for every slip law, in the variant's order.
template <class F>
void for_each_slip_law(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (f(std::variant_alternative_t<I, SlipLaws>{}), ...);
  }
  (std::make_index_sequence<std::variant_size_v<SlipLaws>>{});
}

/// The name of `law` in the case file.
inline std::string slip_law_name(WallSlip::Law law) {
  std::string name;
  for_each_slip_law([&](auto l) {
    if (decltype(l)::law == law) name = decltype(l)::name;
  });
  return name;
}

/// Reads `wall.slip` (default "none") and the chosen law's keys; the other laws' keys are set
/// aside with a warning where `wall.slip` is given, and an error where it is not (constants
/// without a law are a forgotten law).
WallSlip read_wall_slip(io::CaseReader& reader);

}  // namespace freshflow
