#!/usr/bin/env python3
"""Writes cases/thesis/pipe_no{1,2,3}_dpmp.toml, the vertical pipe of each concrete as two phases
(DPMP, thesis Sections 5.2.4 and 5.3.3), from its single-phase case file and the thesis's tables
as transcribed in data/thesis.toml.

The concrete's coarse aggregate (CA) is its gravel: volume fraction phi = gravel unit mass / CA
density (Table 5.1, 2630 kg/m3), of Table 5.4's grading. The mortar takes the rest, at the density
that makes the mixture's mean density the concrete's bulk density (rho g L is most of the piston's
pressure): rho_m = (rho_bulk - phi rho_CA) / (1 - phi). Both phases keep the bulk concrete's
Bingham constants, as the thesis's DPMP runs do ("the same Bingham constants of bulk concrete for
a given concrete", Section 5.3.3). docs/pipe.md has the numbers against Table 5.4.

    tools/make_pipe_dpmp_cases.py [data/thesis.toml]
"""

import pathlib
import re
import sys
import tomllib

root = pathlib.Path(__file__).resolve().parent.parent
source = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else root / "data/thesis.toml"
pipe = tomllib.loads(source.read_text())["pipe"]
ca = pipe["coarse_aggregate"]
grading = ca["size_class_volume_fractions"]

AGGREGATE = """
[aggregate]               # the gravel as rigid clusters (Sections 5.2.4, 5.3.3)
density = {ca_density}          # kg/m3 (Section 5.3.1)
plastic_viscosity = {mu}   # Pa s: the bulk concrete's (Table 5.2), as the thesis's DPMP runs
yield_stress = {tau}        # Pa: the same
volume_fraction = {phi:.4f}   # gravel {gravel} kg/m3 / {ca_density} kg/m3 (Table 5.1)
size_classes_m = [[0.005, 0.010], [0.010, 0.015], [0.015, 0.020]]
class_fractions = [{f1}, {f2}, {f3}]   # Table 5.4's grading (fineness modulus 6.72)
shape = "random"              # Section 5.3.3: random shapes
"""

for number, concrete in pipe["concretes"].items():
    spmp = (root / f"cases/thesis/pipe_no{number}.toml").read_text()
    phi = concrete["unit_mass"]["gravel"] / ca["density"]
    mortar = (concrete["bulk_density"] - phi * ca["density"]) / (1.0 - phi)
    header, sep, body = spmp.partition("\n\n")
    header = (f"# Vertical pipe flow of concrete No.{number} as two phases (DPMP): mortar and "
              "coarse-aggregate\n# clusters, written by tools/make_pipe_dpmp_cases.py from "
              f"cases/thesis/pipe_no{number}.toml\n# and data/thesis.toml. The mortar's density "
              f"{mortar:.1f} kg/m3 makes the mixture's mean the\n# concrete's "
              f"{concrete['bulk_density']} kg/m3 (Table 5.4 prints "
              f"{concrete['two_phase']['mortar_density']}; docs/pipe.md).")
    body = re.sub(r"^density = [0-9.]+ .*$",
                  f"density = {mortar:.1f}          # kg/m3, the mortar's (above)",
                  body, count=1, flags=re.M)
    text = header + sep + body.rstrip("\n") + "\n" + AGGREGATE.format(
        ca_density=ca["density"], mu=concrete["plastic_viscosity"],
        tau=concrete["yield_stress"], phi=phi, gravel=concrete["unit_mass"]["gravel"],
        f1=grading["5-10mm"], f2=grading["10-15mm"], f3=grading["15-20mm"])
    path = root / f"cases/thesis/pipe_no{number}_dpmp.toml"
    path.write_text(text)
    print(path.relative_to(root))
