// The exact pipe flow with wall slip (analysis/pipe_theory.hpp) against the thesis's concrete
// No.1 at 1500 cm3/s, the definition of the mean velocity, and the pumping models it shares.

#include "analysis/pipe_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pumping/tribological_slip.hpp"

namespace freshflow {
namespace {

PipeCell no1(int dimension) {
  PipeCell c;
  c.dimension = dimension;
  c.radius = 0.05;
  c.fill_length = 0.3;
  c.density = 2354.0;
  c.gravity = 9.81;
  c.piston_speed = 1.5e-3 / (std::numbers::pi * 0.05 * 0.05);
  c.plastic_viscosity = 397.0;
  c.yield_stress = 190.0;
  c.viscous_constant = 893.0;
  c.slip_yield_stress = 251.0;
  return c;
}

/// The section mean of the theory's profile by the midpoint rule (2D: over |y|; 3D: r dr).
double section_mean(const PipeTheory& t) {
  const int n = 20000;
  const double r = t.cell().radius;
  double sum = 0.0, weight = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = (k + 0.5) * r / n;
    const double w = t.cell().dimension == 2 ? 1.0 : x;
    sum += w * t.velocity(x), weight += w;
  }
  return sum / weight;
}

TEST(PipeTheory, PlaneChannelNo1) {
  const PipeTheory t(no1(2));
  const auto& e = t.exact();
  // data/thesis.toml, pipe.theory_no1_q1500: exact 2D solution 415.9 Pa, 0.1847 m/s, 22.8 mm.
  EXPECT_NEAR(e.wall_shear_stress_pa, 415.9, 0.05);
  EXPECT_NEAR(e.slip_velocity_m_s, 0.18466, 5e-5);
  EXPECT_NEAR(e.plug_radius_m, 0.02284, 5e-5);
  EXPECT_NEAR(e.piston_pressure_pa, 2354.0 * 9.81 * 0.3 + 415.9 * 0.3 / 0.05, 0.5);
  EXPECT_NEAR(t.cell().piston_speed - e.slip_velocity_m_s, 0.0063, 5e-5);  // the bulk's share
  EXPECT_NEAR(section_mean(t), t.cell().piston_speed, 1e-7);
  EXPECT_NEAR(t.velocity(t.cell().radius), e.slip_velocity_m_s, 1e-12);
  EXPECT_NEAR(t.pressure(0.3), 0.0, 1e-9);
  EXPECT_NEAR(t.pressure(0.0), e.piston_pressure_pa, 1e-9);
}

TEST(PipeTheory, CircularPipeIsBuckinghamReinerWithSlip) {
  const PipeTheory t(no1(3));
  pumping::TribologicalSlip::Params p;
  p.plastic_viscosity = 397.0, p.yield_stress = 190.0, p.viscous_constant = 893.0;
  p.slip_yield_stress = 251.0, p.radius = 0.05;
  const auto w = pumping::TribologicalSlip{p}.solve(1.5e-3);
  EXPECT_NEAR(t.exact().wall_shear_stress_pa, w.wall_shear_stress_pa, 1e-6);
  EXPECT_NEAR(t.exact().slip_velocity_m_s, *w.slip_velocity_m_s, 1e-9);
  EXPECT_NEAR(section_mean(t), t.cell().piston_speed, 1e-7);
  EXPECT_NEAR(t.exact().piston_pressure_pa,
              2354.0 * 9.81 * 0.3 + 2.0 * w.wall_shear_stress_pa * 0.3 / 0.05, 1e-6);
}

TEST(PipeTheory, NoSlipPutsAllFlowInTheBulk) {
  PipeCell c = no1(2);
  c.slips = false;
  const PipeTheory t(c);
  EXPECT_EQ(t.exact().slip_velocity_m_s, 0.0);
  EXPECT_NEAR(section_mean(t), c.piston_speed, 1e-7);
  EXPECT_NEAR(t.velocity(c.radius), 0.0, 1e-12);
}

TEST(PipeTheory, ThesisPlaneRelationAsPrinted) {
  // (5.10) with r0 = 2 tau_b L / P gives 9.41 kPa (the thesis prints 9.40 kPa) and (5.11)
  // V_L = 0.182 m/s (it prints 0.186: the two printed numbers disagree, data/thesis.toml).
  const auto s = PipeTheory::thesis_plane(no1(2), 0.05, 0.0);
  EXPECT_NEAR(s.piston_pressure_pa, 9409.8, 1.0);
  EXPECT_NEAR(s.slip_velocity_m_s, 0.1822, 2e-4);
  EXPECT_NEAR(s.plug_radius_m, 0.0121, 1e-4);
}

TEST(PipeTheory, PlugMeasureMatchesTheProfile) {
  const PipeTheory t(no1(2));
  const double r = t.plug_radius_within(0.01);
  EXPECT_GT(r, t.exact().plug_radius_m);  // the 1 % zone reaches into the sheared annulus
  EXPECT_NEAR(t.velocity(r), 0.99 * t.velocity(0.0), 1e-9);
}

}  // namespace
}  // namespace freshflow
