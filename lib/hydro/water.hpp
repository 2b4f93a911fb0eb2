// ridgedem/hydro/water.hpp — parameters of the still water body (MODEL.md §5).
// Flat, still water occupying z <= level; gravity is assumed to act along −e_z (checked by the integrator).
#pragma once

namespace ridgedem::hydro {

struct WaterParams {
  bool enabled = false;           ///< false: no buoyancy, no drag
  double rho_w = 1000.0;          ///< water density [kg m^-3] (paper Table 2)
  double level = 0.0;             ///< still-water level z_w [m]
  double drag_coefficient = 1.0;  ///< C_d [-] of the face-based quadratic drag (paper Table 2)
  /// The drag is evaluated every this many steps (on steps n with n mod interval = 0) and held in between
  /// (MODEL.md §5: a zero-order hold; 1 = every step, the paper's model).
  int drag_interval = 1;
};

}  // namespace ridgedem::hydro
