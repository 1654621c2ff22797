#!/usr/bin/env python3
"""The speed targets of docs/performance.md, one subcommand each, run on whole cases through the
program as a user runs it. Each run is repeated (--repeat, default 3) and the median reported,
with the answers the target requires beside the time, so that a faster run that changed an
answer shows it.

    bench/targets.py p1 [--freshflow build/freshflow] [--repeat 3]   # thesis pipe No.1, 2 threads
    bench/targets.py p2 ...                                          # 2D L-flow s2: I-MPS vs WCSPH
    bench/targets.py p3 ...                                          # viscous collapse, 2 mm vs 4 mm
    bench/targets.py p4 [--sizes 1e4,1e5] [--steps 3] [--plot docs/img/scaling_3d.png]  # 1e6: ~20 GB
    bench/targets.py p6 [--size 1e5]                                 # 1 against 2 threads, 3D
    bench/targets.py lbox --repeat 1                                 # the thesis L-box cases (2 h)
    bench/targets.py steps --before OLD/freshflow                    # step cost, two builds

Each prints a Markdown table (the rows of docs/performance.md) and writes the summaries it read
to --out (default /tmp/freshflow_targets). Wall time is the program's, start to exit; peak memory
is the child's maximum resident set (wait4). Not a test: the machines are noisy.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def run(freshflow, case, sets, out, threads=2):
    """One run of the program: (wall seconds, peak KiB, summary dict)."""
    cmd = [freshflow, "run", str(ROOT / case), "--threads", str(threads), "--out", str(out),
           "--overwrite"]
    for s in sets:
        cmd += ["--set", s]
    start = time.perf_counter()
    child = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    err = child.stderr.read().decode()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{err[-2000:]}")
    return wall, usage.ru_maxrss, json.loads((Path(out) / "summary.json").read_text())


def repeated(args, name, case, sets, threads=2):
    """The median wall time of args.repeat runs, the last run's summary and the peak memory."""
    walls, peak, summary = [], 0, None
    for k in range(args.repeat):
        wall, kib, summary = run(args.freshflow, case, sets, Path(args.out) / name, threads)
        walls.append(wall)
        peak = max(peak, kib)
    return statistics.median(walls), walls, peak, summary


def iterations(s):
    return (f"{s['viscosity_iterations_mean']:.1f} / {s.get('viscosity_iterations_max', '-')}",
            f"{s['pressure_iterations_mean']:.1f} / {s['pressure_iterations_max']}")


def split_ms(s):
    steps = max(1, s["steps"])
    t = s["time_split_s"]
    return " / ".join(f"{1e3 * t[k] / steps:.1f}" for k in
                      ("neighbor_search", "viscosity_solve", "pressure_solve", "other"))


def p1(args):
    med, walls, _, s = repeated(args, "p1", "cases/thesis/pipe_no1.toml", [])
    visc, press = iterations(s)
    print("| target | median wall s | runs | tau_w Pa | V_s m/s | piston Pa | it. visc | it. press "
          "| ms/step: search / visc / press / rest |")
    print("|---|---|---|---|---|---|---|---|---|")
    print(f"| P1 (<= 60 s) | {med:.1f} | {', '.join(f'{w:.1f}' for w in walls)} "
          f"| {s['wall_shear_stress_pa']:.1f} | {s['slip_velocity_m_s']:.4f} "
          f"| {s['piston_pressure_pa']:.0f} | {visc} | {press} | {split_ms(s)} |")


def p2(args):
    sets = ["run.dimension=2"]
    rows = []
    for method in ("imps", "wcsph"):
        med, walls, _, s = repeated(args, f"p2_{method}", "cases/thesis/lflow_s2_h25.toml",
                                    sets + [f"run.method={method}"])
        rows.append((method, med, walls, s))
    print("| method | median wall s | runs | final m | stop s | steps |")
    print("|---|---|---|---|---|---|")
    for method, med, walls, s in rows:
        stop = f"{s['stop_time_s']:.2f}" if s.get("stop_time_s") else "-"
        print(f"| {method} | {med:.1f} | {', '.join(f'{w:.1f}' for w in walls)} "
              f"| {s.get('final_flow_distance_m', float('nan')):.3f} | {stop} | {s['steps']} |")
    print(f"\nP2 (>= 10): WCSPH / I-MPS = {rows[1][1] / rows[0][1]:.1f}")


def p3(args):
    collapse = ["dam_break.column_width=0.1", "dam_break.column_height=0.2",
                "dam_break.tank_length=0.6", "dam_break.tank_height=0.3", "run.end_time=1.0"]
    print("| spacing | step s | median wall s | wall s per simulated s | front at 1 s m | runs |")
    print("|---|---|---|---|---|---|")
    fronts = {}
    for spacing, dt in ((0.004, 0.001), (0.002, 0.0005)):
        med, walls, _, s = repeated(
            args, f"p3_{spacing}", "cases/verification/dam_break_viscous.toml",
            collapse + [f"run.spacing={spacing}", f"run.time_step={dt}"])
        fronts[spacing] = s["front_position_m"]
        print(f"| {spacing} | {dt} | {med:.1f} | {med / s['simulated_time_s']:.1f} "
              f"| {s['front_position_m']:.4f} | {', '.join(f'{w:.1f}' for w in walls)} |")
    print(f"\nP3: front 2 mm / 4 mm - 1 = {fronts[0.002] / fronts[0.004] - 1:+.1%} (within 5 %)")


def column_3d(size, steps):
    """A 3D column of about `size` fluid particles at 10 mm, 0.8 as wide and deep as tall."""
    cells = round((size / 0.64) ** (1 / 3))
    side = round(0.8 * cells)
    return ["run.dimension=3", "run.spacing=0.01", f"column.width={side / 100}",
            f"column.depth={side / 100}", f"column.height={cells / 100}",
            f"run.end_time={0.002 * steps}", "run.output_interval=1000"]


def p4(args):
    sizes = [int(float(x)) for x in args.sizes.split(",")]
    print("| fluid particles | particles | wall s a step | us per fluid particle step "
          "| peak KiB per fluid particle | it. visc | it. press |")
    print("|---|---|---|---|---|---|---|")
    points = []
    for n in sizes:
        med, _, peak, s = repeated(args, f"p4_{n}", "cases/verification/hydrostatic_column.toml",
                                   column_3d(n, args.steps))
        per_step = sum(s["time_split_s"].values()) / s["steps"]
        fluid = s["fluid_particles"]
        visc, press = iterations(s)
        points.append((fluid, per_step, s["pressure_iterations_mean"]))
        print(f"| {fluid} | {s['particles']} | {per_step:.2f} | {1e6 * per_step / fluid:.1f} "
              f"| {peak / fluid:.2f} | {visc} | {press} |")
    if args.plot:
        plot_scaling(points, Path(args.plot))


def plot_scaling(points, png):
    data = png.with_suffix(".dat")
    data.write_text("".join(f"{n} {t} {it}\n" for n, t, it in points))
    script = f"""set terminal pngcairo size 900,560 font 'sans,11'
set output '{png}'
set logscale xy
set grid
set xrange [{points[0][0] / 1.5}:{points[-1][0] * 1.5}]
set xlabel 'fluid particles N'
set ylabel 'wall time a step (s), 2 threads'
set y2label 'pressure iterations a step'
set y2tics
set logscale y2
set key top left
plot '{data}' using 1:2 with linespoints lw 2 pt 7 title 'time a step', \\
     '{data}' using 1:($1/{points[0][0]}*{points[0][1]}) with lines dt 2 title 'proportional to N', \\
     '{data}' using 1:3 axes x1y2 with linespoints lw 2 pt 5 title 'pressure iterations'
"""
    subprocess.run(["gnuplot"], input=script.encode(), check=True)
    data.unlink()
    print(f"\nplot: {png}")


def p6(args):
    n = int(float(args.size))
    times = {}
    for threads in (1, 2):
        med, _, _, s = repeated(args, f"p6_{threads}", "cases/verification/hydrostatic_column.toml",
                                column_3d(n, args.steps), threads=threads)
        times[threads] = sum(s["time_split_s"].values()) / s["steps"]
    print("| fluid particles | 1 thread s a step | 2 threads s a step | speed-up |")
    print("|---|---|---|---|")
    print(f"| {s['fluid_particles']} | {times[1]:.2f} | {times[2]:.2f} "
          f"| {times[1] / times[2]:.2f} (target >= 1.8) |")


STEP_CASES = {
    "pipe_no1 0.25 s (2D)": ("cases/thesis/pipe_no1.toml", ["run.end_time=0.25"]),
    "lflow s2 1 s (2D)": ("cases/thesis/lflow_s2_h25.toml", ["run.dimension=2", "run.end_time=1"]),
    "column 1e4 (3D), 10 steps": ("cases/verification/hydrostatic_column.toml",
                                  column_3d(1e4, 10)),
    "column 1e5 (3D), 3 steps": ("cases/verification/hydrostatic_column.toml", column_3d(1e5, 3)),
}


LBOX_EXPERIMENT = {"1": (0.695, 80.0), "2": (0.630, 60.0)}  # Section 4.5.1: m, s


def lbox(args):
    """The four thesis L-box cases to their stop (or end), 2D, and what the two-phase step costs:
    the generator (a run of one step) and the further rigid projection (2 s runs with
    mps.rigid_projections = 1 and 2)."""
    print("| case | wall s | simulated s | final m | stop s | experiment m / s | ms a step: "
          "search / visc / press / rest |")
    print("|---|---|---|---|---|---|---|")
    for series in ("1", "2"):
        for model in ("", "_spmp"):
            case = f"cases/thesis/lbox_no{series}{model}.toml"
            med, walls, _, s = repeated(args, f"lbox_no{series}{model}", case, [])
            stop = f"{s['stop_time_s']:.1f}" if s.get("stop_time_s") else "-"
            d, t = LBOX_EXPERIMENT[series]
            print(f"| lbox_no{series}{model} | {med:.0f} | {s['simulated_time_s']:.1f} "
                  f"| {s['final_flow_distance_m']:.3f} | {stop} | {d} / {t} | {split_ms(s)} |")
    case = "cases/thesis/lbox_no1.toml"
    setup, _, _, _ = repeated(args, "lbox_setup", case, ["run.end_time=0.001"])
    one, _, _, s1 = repeated(args, "lbox_p1", case, ["run.end_time=2", "mps.rigid_projections=1"])
    two, _, _, s2 = repeated(args, "lbox_p2", case, ["run.end_time=2"])
    print(f"\nlbox_no1: set-up with the generator and one step {setup:.2f} s; 2 s of flow "
          f"{one:.1f} s with one projection, {two:.1f} s with two (the further projection "
          f"{(two - one) / two:.0%} of the two-phase step)")


def steps(args):
    """The step's cost on a few cases for two builds, run alternately (--before, --freshflow)."""
    builds = {"before": args.before, "after": args.freshflow}
    print("| case | build | particles | median wall s (runs) | ms a step: search / visc / press / "
          "rest | it. visc | it. press |")
    print("|---|---|---|---|---|---|---|")
    for name, (case, sets) in STEP_CASES.items():
        runs = {tag: [] for tag in builds}
        for _ in range(1 if "1e5" in name else args.repeat):
            for tag, binary in builds.items():
                runs[tag].append(run(binary, case, sets, Path(args.out) / f"steps_{tag}"))
        for tag, rows in runs.items():
            s = rows[-1][2]
            walls = [r[0] for r in rows]
            print(f"| {name} | {tag} | {s['particles']} | {statistics.median(walls):.2f} "
                  f"({', '.join(f'{w:.2f}' for w in walls)}) | {split_ms(s)} "
                  f"| {s['viscosity_iterations_mean']:.1f} | {s['pressure_iterations_mean']:.1f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("target", choices=["p1", "p2", "p3", "p4", "p6", "lbox", "steps"])
    parser.add_argument("--before", default="", help="steps: the other build's program")
    parser.add_argument("--freshflow", default=str(ROOT / "build" / "freshflow"))
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--out", default="/tmp/freshflow_targets")
    parser.add_argument("--sizes", default="1e4,1e5")
    parser.add_argument("--size", default="1e5")
    parser.add_argument("--steps", type=int, default=3)
    parser.add_argument("--plot", default="")
    args = parser.parse_args()
    {"p1": p1, "p2": p2, "p3": p3, "p4": p4, "p6": p6, "lbox": lbox,
     "steps": steps}[args.target](args)


if __name__ == "__main__":
    main()
