#!/usr/bin/env python3
"""Where a run's pressure swings with a period of two steps, the sign of a step's own
instability (docs/imps.md, "Known limits"). Run the case with a snapshot every step
(`--set run.output_interval=DT`, DT the time step), then:

    tools/period2.py RUN_DIR [FIRST LAST]

For each snapshot n between FIRST and LAST (default: all but the first and the last) it prints
the rms over the fluid particles off the free surface of P^n - (P^(n-1) + P^(n+1)) / 2, the
largest of them and where that particle stands. A swing that grows step after step at one place
is the feedback; scattered small values are the flow's own change.
"""
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from vtu_fields import arrays  # noqa: E402


def snapshot(path):
    fields = {name: values for name, _, values in arrays(path)}
    return fields["points"], fields["pressure"], fields["type"], fields["free_surface"]


def main():
    run = pathlib.Path(sys.argv[1])
    files = sorted((run / "vtk").glob("particles_*.vtu"))
    first = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    last = int(sys.argv[3]) if len(sys.argv) > 3 else len(files) - 2
    if not 1 <= first <= last <= len(files) - 2:
        sys.exit(f"period2.py: snapshots 1 to {len(files) - 2} of {len(files)} can be judged")
    window = {k: snapshot(files[k]) for k in range(first - 1, first + 1)}
    print("snapshot,rms_pa,largest_pa,x_m,y_m,z_m")
    for k in range(first, last + 1):
        window[k + 1] = snapshot(files[k + 1])
        points, p, kind, surface = window[k]
        before, after = window[k - 1][1], window[k + 1][1]
        total, count, largest, at = 0.0, 0, 0.0, (math.nan,) * 3
        for i in range(len(kind)):
            if kind[i] != 0 or surface[i] or i >= len(before) or i >= len(after):
                continue  # fluid only (type 0), off the surface
            swing = p[i] - 0.5 * (before[i] + after[i])
            total += swing * swing
            count += 1
            if abs(swing) > largest:
                largest, at = abs(swing), tuple(points[3 * i:3 * i + 3])
        rms = math.sqrt(total / count) if count else 0.0
        print(f"{k},{rms:.4g},{largest:.4g},{at[0]:.4g},{at[1]:.4g},{at[2]:.4g}")
        del window[k - 1]


if __name__ == "__main__":
    main()
