#!/usr/bin/env python3
"""P-Q sweep of a pipe case (thesis Figs. 5.11-5.12): runs `freshflow run CASE` once per flow rate
and writes DIR/pq.csv and, with gnuplot, DIR/pq.png (simulated piston pressure beside the exact
theory of the simulated geometry and the thesis's relation (5.10)).

  tools/pipe_pq_sweep.py cases/thesis/pipe_no1.toml --out runs/pq_no1 \
      --flow-rates 500 1000 1500 2000 2500 [--dpmp] [--set run.spacing=0.005 ...] [--threads 2]

Flow rates in cm3/s. Every run keeps its own directory DIR/q<flow rate>/. A run that fails is
left out of the table and named at the end (exit status 1); the others are kept. With --dpmp the
two-phase case beside the single-phase one (CASE_dpmp.toml: the same concrete as mortar plus
coarse-aggregate clusters, docs/pipe.md) runs at every flow rate too, in DIR/q<flow rate>_dpmp/,
and the table and the plot hold both (column `phases`: 1 or 2). With --keep a run directory that
already holds a summary.json is read instead of run again."""
import argparse, json, os, subprocess, sys

COLUMNS = [("piston_pressure_pa", True), ("friction_pressure_pa", True),
           ("wall_shear_stress_pa", True), ("slip_velocity_m_s", True),
           ("bulk_shear_velocity_m_s", False), ("plug_radius_m", False)]


def two_phase_case(case):
    root, ext = os.path.splitext(case)
    path = root + "_dpmp" + ext
    if not os.path.exists(path):
        sys.exit("--dpmp: no two-phase case %s beside %s" % (path, case))
    return path


def run_one(a, case, q, run_dir):
    summary = os.path.join(run_dir, "summary.json")
    if a.keep and os.path.exists(summary):
        print("keeping", run_dir, flush=True)
        return json.load(open(summary))
    cmd = [a.freshflow, "run", case, "--out", run_dir, "--overwrite",
           "--set", "pipe.flow_rate=%.9g" % (q * 1e-6)]
    for s in a.set:
        cmd += ["--set", s]
    if a.threads:
        cmd += ["--threads", str(a.threads)]
    print("running", " ".join(cmd), flush=True)
    if subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode != 0:
        print("freshflow failed for Q = %g cm3/s (see %s/log.txt); the sweep goes on" % (q, run_dir),
              file=sys.stderr, flush=True)
        return None
    return json.load(open(os.path.join(run_dir, "summary.json")))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case")
    ap.add_argument("--out", required=True)
    ap.add_argument("--flow-rates", nargs="+", type=float, default=[500, 1000, 1500, 2000, 2500])
    ap.add_argument("--dpmp", action="store_true",
                    help="also run the two-phase case CASE_dpmp.toml at every flow rate")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--keep", action="store_true",
                    help="read a run directory that already holds a summary.json instead of "
                         "running it again (a sweep stopped or extended goes on; the kept runs' "
                         "settings are their own case.toml's)")
    ap.add_argument("--freshflow", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                        "freshflow"))
    a = ap.parse_args()
    models = [(1, a.case, "")] + ([(2, two_phase_case(a.case), "_dpmp")] if a.dpmp else [])
    os.makedirs(a.out, exist_ok=True)
    header = ["flow_rate_cm3_s", "phases"]
    for name, thesis in COLUMNS:
        header += [name, "theory_" + name] + (["thesis_" + name] if thesis else [])
    header += ["steady", "wall_time_s"]
    rows, failed = [], []
    for q in a.flow_rates:
        for phases, case, suffix in models:
            s = run_one(a, case, q, os.path.join(a.out, "q%g%s" % (q, suffix)))
            if s is None:
                failed.append("%g cm3/s (%s)" % (q, os.path.basename(case)))
                continue
            row = [q, phases]
            for name, thesis in COLUMNS:
                row += [s[name], s["theory"][name]]
                if thesis:
                    row.append(s["theory"].get("thesis", {}).get(name, float("nan")))
            row += [int(s["steady"]), s["wall_time_s"]]
            rows.append(row)
    csv = os.path.join(a.out, "pq.csv")
    rows.sort(key=lambda r: (r[1], r[0]))  # by model, then flow rate: each plotted line unbroken
    with open(csv, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join("%.9g" % v for v in r) + "\n")
    print("wrote", csv)
    plot_pq(a.out, csv, [m[0] for m in models])
    if failed:
        sys.exit("these runs failed and are not in the table: " + ", ".join(failed))


def plot_pq(out, csv, phases):
    png = os.path.join(out, "pq.png")
    label = {1: "freshflow, one phase (I-MPS)", 2: "freshflow, mortar + aggregate (DPMP)"}
    point = {1: 7, 2: 9}
    sims = ["'%s' skip 1 using 1:($2 == %d ? $3/1000 : 1/0) with points pt %d ps 1.5 title '%s'"
            % (csv, k, point[k], label[k]) for k in phases]
    # The theory and the thesis's relation are the same for both models (the mixture's density).
    refs = ["'%s' skip 1 using 1:($2 == 1 ? $4/1000 : 1/0) with linespoints pt 6 "
            "title 'exact, simulated geometry'" % csv,
            "'%s' skip 1 using 1:($2 == 1 ? $5/1000 : 1/0) with linespoints dt 2 pt 4 "
            "title 'thesis (5.10)'" % csv]
    script = """if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) { set terminal pngcairo size 800,560 } else { set terminal png size 800,560 }
set output '%s'
set datafile separator ','
set key bottom right
set xlabel 'flow rate Q (cm^3/s)'
set ylabel 'piston pressure (kPa)'
set grid
plot %s
""" % (png, ", \\\n     ".join(sims + refs))
    try:
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
        print("wrote", png)
    except (OSError, subprocess.CalledProcessError):
        print("gnuplot not available: pq.png not drawn", file=sys.stderr)


if __name__ == "__main__":
    main()
