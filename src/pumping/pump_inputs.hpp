#pragma once
// The inputs of `freshflow pump`, with the flag that sets each one, and their validation.

#include <optional>
#include <string>

#include "pumping/pipe_flow.hpp"

namespace freshflow::pumping {

/// Flag names: error messages name the flag.
namespace flags {
inline constexpr const char* kDensity = "--density";
inline constexpr const char* kPlasticViscosity = "--plastic-viscosity";
inline constexpr const char* kYieldStress = "--yield-stress";
inline constexpr const char* kViscousConstant = "--viscous-constant";
inline constexpr const char* kSlipYieldStress = "--slip-yield-stress";
inline constexpr const char* kDiameter = "--diameter";
inline constexpr const char* kLength = "--length";
inline constexpr const char* kRise = "--rise";
inline constexpr const char* kFlowRate = "--flow-rate";
inline constexpr const char* kLayerViscosity = "--layer-viscosity";
inline constexpr const char* kLayerYieldStress = "--layer-yield-stress";
inline constexpr const char* kLayerThickness = "--layer-thickness";
}  // namespace flags

/// One pumping question, SI units throughout.
struct PumpInputs {
  double density = 0.0;                      ///< rho, kg/m3
  double plastic_viscosity = 0.0;            ///< mu_b, Pa s
  double yield_stress = 0.0;                 ///< tau_b, Pa
  double viscous_constant = 0.0;             ///< eta_L, Pa s/m (slip layer, (5.1))
  double slip_yield_stress = 0.0;            ///< tau_L0, Pa (slip layer, (5.1))
  double diameter = 0.0;                     ///< D, m (inner)
  double length = 0.0;                       ///< L, m: friction acts over all of it
  double rise = 0.0;                         ///< H, m: height gain, adds rho g H
  double flow_rate = 0.0;                    ///< Q, m3/s
  std::optional<double> layer_viscosity;     ///< mu_ll, Pa s (Kwon)
  std::optional<double> layer_yield_stress;  ///< tau_ll, Pa (Kwon)
  std::optional<double> layer_thickness;     ///< delta / t, m ((5.5) and Kwon)

  double radius() const { return 0.5 * diameter; }
  Line line() const { return Line{radius(), length, rise, density}; }
  /// Kwon's model is listed only when both lubrication-layer constants are given.
  bool has_lubrication_layer() const {
    return layer_viscosity.has_value() && layer_yield_stress.has_value();
  }
};

/// Throws freshflow::InputError naming the flag: a non-finite value, a zero or negative density,
/// viscosity, viscous constant, diameter, length or flow rate, a negative yield stress, a layer
/// thickness outside [0, R), or one lubrication-layer constant without the others. `check_flow`
/// false skips the flow rate (a sweep gives its own).
void validate(const PumpInputs& inputs, bool check_flow = true);

}  // namespace freshflow::pumping
