#!/usr/bin/env python3
"""Writes cases/thesis/lbox_no{1,2}.toml (two phases, DPMP) and lbox_no{1,2}_spmp.toml (one
phase with the concrete's constants) from the thesis's tables as transcribed in data/thesis.toml
([lbox_concrete]: Tables 4.2-4.4, Section 4.4's aggregate and 5 mm, Section 4.5.1's results),
so that no number is typed twice.

    tools/make_lbox_cases.py [THESIS_TOML] [OUT_DIR]
"""
import pathlib
import sys
import tomllib

root = pathlib.Path(__file__).resolve().parent.parent
source = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else root / "data/thesis.toml"
out_dir = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else root / "cases/thesis"
lbox = tomllib.loads(source.read_text())["lbox_concrete"]
ca = lbox["coarse_aggregate"]

HEADER = """\
# Concrete L-box, No.{series} (w/b {w_b}, slump flow {slump_flow} mm),
# {model}
# (thesis Sections 4.4-4.5, Tables 4.2-4.4; docs/lbox.md). Written by
# tools/make_lbox_cases.py from data/thesis.toml.
#
# The thesis ran it in 3D at 5 mm (21 850 particles); this is the vertical mid-plane (2D).
#   3D:                    --set run.dimension=3   (150 900 particles, 9 s a step: days here)
#   static segregation:    --set lbox.standing_time=10   (Fig. 4.23: 10 s behind the gate)
# Experiment: flow distance {exp_d} m, stop {exp_t} s. The thesis's runs: {thesis}.
# The run ends when the flow stops (stop_time_s, docs/lflow.md) or at run.end_time.

[run]
method = "imps"
dimension = 2
spacing = {spacing}           # m, Section 4.4.3
time_step = 0.001         # s, the thesis's I-MPS step
end_time = 120.0          # s; the experiments stop at 60 and 80 s
output_interval = 1.0     # s

[mps]
no_slip_ghosts = "implicit"  # the verified no-slip wall for a stiff viscous solve (docs/dam_break.md)
pressure_predictor = false   # the verified choice for a yield-stress flow stopping on a floor:
                             # the Bingham collapse's run-out within 5 % (docs/dam_break.md)
viscous_stress = "laplacian"  # the thesis's viscous term (3.8) and (4.3), as it ran the L-box
{dpmp_settings}
[solver.pressure]
# Two-level (Jacobi and an exact solve on aggregates of about 9 particles), its coarse space kept
# 20 steps: 42 BiCGSTAB iterations a step for No.1 as two phases where hypre's multigrid takes
# 19 and Jacobi about 120, at half the step (7.3 against 14.1 ms; docs/performance.md)
preconditioner = "two_level"
amg_setup_interval = 20

[wall]
slip = "none"             # the thesis's runs: no slip at the L-box's walls (Section 4.5.2)
"""

# The settings the L-box's two-phase results (docs/lbox.md) were measured with; the two-phase
# defaults (the corrected gradient and one projection) are not yet measured on the L-box.
DPMP_SETTINGS = """\
pressure_gradient = "standard"  # docs/lbox.md's results; the two-phase default is "corrected"
rigid_projections = 2           # docs/lbox.md's results; the default is 1 (docs/dpmp.md)
"""

MATERIAL = """
[material]                # {what}
density = {density}          # kg/m3, {density_source}
rheology = "bingham"
plastic_viscosity = {mu}  # Pa s, Table 4.3
yield_stress = {tau}      # Pa, Table 4.3
# material.regularization: the default (docs/imps.md), the same for every case
"""

AGGREGATE = """
[aggregate]               # the coarse aggregate (Section 4.4.1, Tables 4.2-4.4)
density = {density}          # kg/m3
max_packing_fraction = {phi_m}  # phi_m
system_volume_fraction = {phi_prime}  # phi' as the thesis rounds it (Table 4.3's constants)
intrinsic_viscosity = {mu_star}
intrinsic_yield_stress = {tau_star}
volume_fraction = {phi}       # the concrete's CA volume (Table 4.2)
size_classes_m = [[0.005, 0.010], [0.010, 0.015], [0.015, 0.020]]
class_fractions = [{fractions}]   # Section 4.4.3 (Table 4.4 prints 32/36/32 %)
shape = "random"              # Table 4.4: random shapes
"""

GEOMETRY = """
[geometry]
kind = "lbox"
"""

fractions = ", ".join(str(ca["size_class_volume_fractions"][k])
                      for k in ("5-10mm", "10-15mm", "15-20mm"))
for number, s in lbox["series"].items():
    for dpmp in (True, False):
        run = s["thesis_numerical_two_phase" if dpmp else "thesis_numerical_single_phase"]
        text = HEADER.format(
            series=number, w_b=s["w_b"], slump_flow=s["slump_flow_mm"],
            model="as two phases (DPMP): mortar and coarse-aggregate clusters" if dpmp
            else "as one phase (SPMP) with the concrete's constants",
            exp_d=s["exp"]["flow_distance_m"], exp_t=s["exp"]["stop_time_s"],
            thesis=f"{run['flow_distance_m']} m / {run['stop_time_s']} s "
                   f"({'DPMP' if dpmp else 'one phase'})",
            spacing=lbox["particle_spacing_m"], dpmp_settings=DPMP_SETTINGS if dpmp else "")
        if dpmp:
            text += MATERIAL.format(what="the mortar", density=s["mortar"]["density"],
                                    density_source="Table 4.4",
                                    mu=s["mortar"]["plastic_viscosity"],
                                    tau=s["mortar"]["yield_stress"])
            text += AGGREGATE.format(density=ca["density"], phi_m=ca["max_packing_fraction"],
                                     phi_prime=ca["phi_prime"], mu_star=ca["intrinsic_viscosity"],
                                     tau_star=ca["intrinsic_yield_stress"],
                                     phi=s["ca_volume_fraction"], fractions=fractions)
        else:
            text += MATERIAL.format(what="the concrete", density=s["bulk_density"],
                                    density_source="Table 4.2's bulk density",
                                    mu=s["concrete"]["plastic_viscosity"],
                                    tau=s["concrete"]["yield_stress"])
        text += GEOMETRY
        path = out_dir / f"lbox_no{number}{'' if dpmp else '_spmp'}.toml"
        path.write_text(text)
        print(path.relative_to(root))
