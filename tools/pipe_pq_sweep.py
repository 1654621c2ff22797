#!/usr/bin/env python3
"""P-Q sweep of a pipe case (thesis Fig. 5.11): runs `freshflow run CASE` once per flow rate and
writes DIR/pq.csv and, with gnuplot, DIR/pq.png (simulated piston pressure beside the exact
theory of the simulated geometry and the thesis's relation (5.10)).

  tools/pipe_pq_sweep.py cases/thesis/pipe_no1.toml --out runs/pq_no1 \
      --flow-rates 500 1000 1500 2000 2500 [--set run.spacing=0.005 ...] [--threads 2]

Flow rates in cm3/s. Every run keeps its own directory DIR/q<flow rate>/."""
import argparse, json, os, subprocess, sys

COLUMNS = [("piston_pressure_pa", True), ("friction_pressure_pa", True),
           ("wall_shear_stress_pa", True), ("slip_velocity_m_s", True),
           ("bulk_shear_velocity_m_s", False), ("plug_radius_m", False)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case")
    ap.add_argument("--out", required=True)
    ap.add_argument("--flow-rates", nargs="+", type=float, default=[500, 1000, 1500, 2000, 2500])
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--freshflow", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                        "freshflow"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    header = ["flow_rate_cm3_s"]
    for name, thesis in COLUMNS:
        header += [name, "theory_" + name] + (["thesis_" + name] if thesis else [])
    header += ["steady", "wall_time_s"]
    rows = []
    for q in a.flow_rates:
        run_dir = os.path.join(a.out, "q%g" % q)
        cmd = [a.freshflow, "run", a.case, "--out", run_dir, "--overwrite",
               "--set", "pipe.flow_rate=%.9g" % (q * 1e-6)]
        for s in a.set:
            cmd += ["--set", s]
        if a.threads:
            cmd += ["--threads", str(a.threads)]
        print("running", " ".join(cmd), flush=True)
        if subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode != 0:
            sys.exit("freshflow failed for Q = %g cm3/s (see %s/log.txt)" % (q, run_dir))
        s = json.load(open(os.path.join(run_dir, "summary.json")))
        row = [q]
        for name, thesis in COLUMNS:
            row += [s[name], s["theory"][name]]
            if thesis:
                row.append(s["theory"].get("thesis", {}).get(name, float("nan")))
        row += [int(s["steady"]), s["wall_time_s"]]
        rows.append(row)
    csv = os.path.join(a.out, "pq.csv")
    with open(csv, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join("%.9g" % v for v in r) + "\n")
    print("wrote", csv)
    plot = """if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) { set terminal pngcairo size 800,560 } else { set terminal png size 800,560 }
set output '%s'
set datafile separator ','
set key top left
set xlabel 'flow rate Q (cm^3/s)'
set ylabel 'piston pressure (kPa)'
set grid
plot '%s' skip 1 using 1:($2/1000) with points pt 7 ps 1.5 title 'freshflow (I-MPS)', \\
     '' skip 1 using 1:($3/1000) with linespoints pt 6 title 'exact, simulated geometry', \\
     '' skip 1 using 1:($4/1000) with linespoints dt 2 pt 4 title 'thesis (5.10)'
""" % (os.path.join(a.out, "pq.png"), csv)
    try:
        subprocess.run(["gnuplot"], input=plot, text=True, check=True)
        print("wrote", os.path.join(a.out, "pq.png"))
    except (OSError, subprocess.CalledProcessError):
        print("gnuplot not available: pq.png not drawn", file=sys.stderr)


if __name__ == "__main__":
    main()
