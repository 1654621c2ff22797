#pragma once
// Wall slip laws (the laws as types, with their names and keys: slip_laws.hpp): Murata's boundary
// slippage resistance (3.20) for mortar in the L-box and the tribological slip-layer law (5.1) for
// pipes are one law,
//
//   tau = k V + tau_0   while the driving stress exceeds tau_0, V = 0 below it,
//
// with k = alpha (Murata) or eta_L (tribological), tau_0 = A or tau_L0 (`wall.viscous_constant`,
// `wall.slip_yield_stress`). The threshold is regularised like the Bingham law (3.17): the
// traction is tau = k_eff V with k_eff = k + tau_0 / max(V, V_reg), which is k V + tau_0 for a
// sliding wall (V >= V_reg) and a stiff linear drag tau_0 / V_reg that holds the material
// practically at rest below it (`wall.slip_regularization_velocity`, V_reg).
//
// `free` is the frictionless wall (k = tau_0 = 0): it transmits no tangential stress at all,
// which is what the thesis's L-flow runs "without BSR" amount to (docs/lflow.md).

#include <algorithm>

namespace freshflow {

struct WallSlip {
  enum class Law { None, Murata, Tribological, Free };
  Law law = Law::None;
  double viscous_constant = 0.0;  ///< k: alpha (3.20) or eta_L (5.1), Pa s/m
  double yield_stress = 0.0;      ///< tau_0: A (3.20) or tau_L0 (5.1), Pa
  /// V_reg (m/s). Default 1e-4 m/s: a tenth of the slowest speed a probe of ours resolves (the
  /// stop threshold dt_ref tau_b / (rho l0) of the flow tests is 1e-3 m/s and more).
  double regularization_velocity = 1e-4;

  bool active() const { return law != Law::None; }
  bool operator==(const WallSlip&) const = default;

  /// k_eff (Pa s/m): the traction divided by the sliding speed V = |u_t| >= 0.
  double traction_coefficient(double sliding_speed) const {
    return viscous_constant + yield_stress / std::max(sliding_speed, regularization_velocity);
  }

  /// The traction (Pa) at sliding speed V.
  double traction(double sliding_speed) const {
    return traction_coefficient(sliding_speed) * sliding_speed;
  }
};

}  // namespace freshflow
