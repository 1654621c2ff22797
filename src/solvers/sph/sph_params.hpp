#pragma once
// Parameters of the WCSPH method (case-file section `sph`; docs/wcsph.md lists every key).

namespace freshflow {

struct SphParams {
  /// h in spacings (`sph.smoothing_length`, 1.0-2.0); the kernel reaches 2h. 1.2: at 1.3 the
  /// lattice neighbour sits at q = 0.77, close to the kernel gradient's peak at q = 2/3, and the
  /// compressed bottom row of a column pairs up (docs/wcsph.md).
  double smoothing_length = 1.2;
  /// Tait exponent gamma of (3.9) (`sph.gamma`, > 1).
  double gamma = 7.0;
  /// c0 (m/s, `sph.sound_speed`); 0: thesis (3.31), sqrt(200 g L) with the case's L.
  double sound_speed = 0.0;
  /// C_cfl of (3.26) (`sph.cfl`).
  double cfl = 0.1;
  /// C_v of the viscous limit dt <= C_v h^2 rho / mu (`sph.viscous_number`).
  double viscous_number = 0.125;
  /// Steps between Shepard density filters (`sph.shepard_interval`; 0: never).
  int shepard_interval = 30;
  /// How no-slip walls act (`sph.walls`; "auto", the default, is chosen in case_config.cpp):
  /// "repulsive", one layer of Monaghan's particles (the thesis's), or "extrapolated", wall
  /// layers through the kernel's reach whose pressure (never below 0) and velocity are the
  /// fluid's carried to them (Adami, Hu & Adams 2012), in the continuity equation, the pressure
  /// gradient and the viscous term, with the repulsion kept on the first layer.
  bool extrapolated_walls = false;
  /// grad W divided by its lattice moment (`sph.gradient_normalisation`: "lattice", or "none",
  /// the thesis's kernel; "auto" takes it with extrapolated walls): cubic_spline.hpp.
  bool lattice_normalised_gradient = false;
  /// Monaghan's repulsive wall: D (m2/s2, `sph.wall_strength`; 0: c0^2 / 40, i.e. 5 g L with
  /// (3.31)'s c0), r0 in spacings (`sph.wall_cutoff`), exponents p1, p2
  /// (`sph.wall_exponent_near`, `sph.wall_exponent_far`).
  double wall_strength = 0.0;
  double wall_cutoff = 1.0;
  double wall_p1 = 12.0;
  double wall_p2 = 4.0;
  /// Largest effective viscosity (Pa s, `sph.viscosity_cap`; 0: no cap). It caps only the
  /// regularized yield part: a particle's viscosity is min(mu_eff, max(cap, mu_plastic)).
  double viscosity_cap = 0.0;
  /// The viscous term (3.6) explicit, as the thesis's step (3.26)-(3.28) plus the viscous limit,
  /// or implicit, with no viscous limit (`sph.viscous_integration`; implicit_viscous_step.hpp).
  bool implicit_viscosity = false;
};

}  // namespace freshflow
