#pragma once
// Slip laws the wall tests share.

#include "models/walls/wall_slip.hpp"

namespace freshflow::testing {

/// The tribological slip layer of concrete No.1 (Table 5.3, 0 mm): 893 Pa s/m, 251 Pa.
inline WallSlip concrete_no1_slip_layer() {
  WallSlip s;
  s.law = WallSlip::Law::Tribological;
  s.viscous_constant = 893.0;
  s.yield_stress = 251.0;
  return s;
}

}  // namespace freshflow::testing
