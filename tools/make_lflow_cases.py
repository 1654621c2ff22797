#!/usr/bin/env python3
"""Writes cases/thesis/lflow_s{1,2,3}_h{25,50,75}.toml from the thesis's tables as transcribed in
data/thesis.toml ([lflow]: Table 3.3's Bingham, VGM and Murata constants, Section 3.5.2's box,
Table 3.4's 10 mm and 1 ms), so that no number is typed twice.

    tools/make_lflow_cases.py [THESIS_TOML] [OUT_DIR]
"""
import pathlib
import sys
import tomllib

root = pathlib.Path(__file__).resolve().parent.parent
source = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else root / "data/thesis.toml"
out_dir = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else root / "cases/thesis"
lflow = tomllib.loads(source.read_text())["lflow"]
VGM_KEYS = ("mu0", "gamma_dot_f", "kappa", "theta_f", "phi", "c_w1")

TEMPLATE = """\
# Mortar L-flow test, series {series} (w/c {w_c}, flow table {flow_table} mm), filled {height_cm} cm
# (thesis Sections 3.5-3.6, Tables 3.3-3.5; docs/lflow.md). Written by tools/make_lflow_cases.py
# from data/thesis.toml.
#
# As the thesis ran it: 3D, 10 mm, I-MPS at 1 ms, regularized Bingham, Murata's slip (3.20).
#   WCSPH:            --set run.method=wcsph
#   VGM (3.18-3.19):  --set material.rheology=vgm   (its constants are below)
#   without slip:     --set wall.slip=none
#   2D mid-plane:     --set run.dimension=2
# Experiment at 25 cm: final distance {exp_distance}, stop {exp_stop}.
# The run ends when the flow stops (stop_time_s, docs/lflow.md) or at run.end_time.

[run]
method = "imps"
dimension = 3
spacing = {spacing}           # m, Table 3.4
time_step = {time_step}         # s, {time_step_note}; WCSPH's adaptive step stays below it
end_time = 15.0           # s; the experiments stop within 3.0-6.5 s, 3D series 2 by the rule at 9.75 s
output_interval = 0.1     # s

[material]
density = {density}          # kg/m3, Table 3.2
rheology = "bingham"
plastic_viscosity = {mu_b}  # Pa s, Table 3.3
yield_stress = {tau_b}      # Pa, Table 3.3
# material.regularization: the default (docs/imps.md), the same for every case

[material.vgm]            # Table 3.3, used with material.rheology = "vgm"
mu0 = {mu0}
gamma_dot_f = {gamma_dot_f}
kappa = {kappa}
theta_f = {theta_f}
phi = {phi}
c_w1 = {c_w1}

[mps]
viscous_stress = "laplacian"  # the thesis's viscous term (3.8), as it ran these cases; the default
                              # for a yield-stress law is the projected form (docs/imps.md)

[wall]                    # Murata's boundary slippage resistance tau = alpha V + A (3.20)
slip = "murata"
viscous_constant = {alpha}  # alpha, Pa s/m, Table 3.3
slip_yield_stress = {A}     # A, Pa, Table 3.3

[sph]                     # read with run.method = "wcsph"
viscous_integration = "implicit"  # the thesis's CFL step (3.26)-(3.28); "explicit" adds the
                          # viscous limit, 40x shorter on the Bingham plateau (docs/wcsph.md)

[geometry]
kind = "lflow"

[lflow]
fill_height = {fill}      # m
"""

def step_divisor(series, height_cm):
    """How much finer than the thesis's 1 ms a case steps (docs/lflow.md, Known limits): at 75 cm
    the fast layer sliding over Murata's walls at the vertical room's foot loses a particle
    through the floor at 1 ms (2D: 0.11-0.17 s, with or without the pressure predictor), and
    series 3, the most fluid, splashes against the end wall at 0.77 s at 0.5 ms with the
    predictor; 0.5 and 0.25 ms run."""
    if height_cm < 75:
        return 1
    return 4 if series == "3" else 2


def step_note(series, height_cm):
    divisor = step_divisor(series, height_cm)
    if divisor == 1:
        return "I-MPS (Table 3.4)"
    return f"I-MPS, 1/{divisor} of Table 3.4's 1 ms (docs/lflow.md, Known limits)"


for number, s in lflow["series"].items():
    for fill in lflow["fill_heights_m"]:
        height_cm = round(fill * 100)
        if "exp_stop_time_s_h25" in s:
            exp_stop = f"{s['exp_stop_time_s_h25']} s"
        else:
            exp_stop = f"none (reaches the room's end at {s['exp_reaches_end_time_s_h25']} s)"
        text = TEMPLATE.format(
            series=number, w_c=s["w_c"], flow_table=s["flow_table_mm"], height_cm=height_cm,
            exp_distance=f"{s['exp_final_distance_m_h25']} m", exp_stop=exp_stop,
            spacing=lflow["particle_spacing_m"],
            time_step=lflow["imps_time_step_s"] / step_divisor(number, height_cm),
            time_step_note=step_note(number, height_cm),
            density=s["density"], mu_b=s["bingham"]["plastic_viscosity"],
            tau_b=s["bingham"]["yield_stress"], alpha=s["murata_bsr"]["alpha_pa_s_per_m"],
            A=s["murata_bsr"]["A_pa"], fill=fill, **{k: s["vgm"][k] for k in VGM_KEYS})
        path = out_dir / f"lflow_s{number}_h{height_cm}.toml"
        path.write_text(text)
        print(path.relative_to(root))
