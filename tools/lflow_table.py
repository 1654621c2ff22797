#!/usr/bin/env python3
"""Runs L-flow cases (cases/thesis/lflow_s*_h*.toml) in a matrix of variants and prints a
Markdown table of final flow distance, stop time and the error (3.29) against the experiment,
beside the thesis's own numerical result (Table 3.5), read from data/thesis.toml.

    tools/lflow_table.py --out runs/lflow [--dimension 2] [--methods imps,wcsph]
                         [--slips murata,none] [--rheologies bingham] [--series 1,2,3]
                         [--heights 25] [--threads 1] [--set KEY=VALUE ...] [--reuse]

Every run lands in OUT/<variant>/ with its summary.json; --reuse skips runs whose summary.json
says "finished". A table row per run; the table goes to stdout and OUT/table.md.
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tomllib

root = pathlib.Path(__file__).resolve().parent.parent
ap = argparse.ArgumentParser()
ap.add_argument("--out", required=True)
ap.add_argument("--freshflow", default=str(root / "build/freshflow"))
ap.add_argument("--thesis", default=str(root / "data/thesis.toml"))
ap.add_argument("--dimension", default="3")
ap.add_argument("--methods", default="imps")
ap.add_argument("--slips", default="murata")
ap.add_argument("--rheologies", default="bingham")
ap.add_argument("--series", default="1,2,3")
ap.add_argument("--heights", default="25")
ap.add_argument("--threads", default="1")
ap.add_argument("--set", action="append", default=[], dest="sets")
ap.add_argument("--reuse", action="store_true")
args = ap.parse_args()

out = pathlib.Path(args.out)
out.mkdir(parents=True, exist_ok=True)
thesis = tomllib.loads(pathlib.Path(args.thesis).read_text())["lflow"]["series"]

# The thesis's runs "without BSR" ("0" in Table 3.5) are compared with our frictionless walls
# (`free`), not with no-slip walls (docs/lflow.md, "Slip").
THESIS_KEY = {("wcsph", "free"): "wcsph_no_bsr", ("wcsph", "murata"): "wcsph_bsr",
              ("imps", "free"): "imps_no_bsr", ("imps", "murata"): "imps_bsr"}
rows = []
for series in args.series.split(","):
    for height in args.heights.split(","):
        for method in args.methods.split(","):
            for slip in args.slips.split(","):
                for rheology in args.rheologies.split(","):
                    name = f"s{series}_h{height}_{args.dimension}d_{method}_{slip}_{rheology}"
                    run_dir = out / name
                    summary_path = run_dir / "summary.json"
                    done = summary_path.exists() and \
                        json.loads(summary_path.read_text()).get("status") == "finished"
                    if not (args.reuse and done):
                        cmd = [args.freshflow, "run", str(root / f"cases/thesis/lflow_s{series}_h{height}.toml"),
                               "--out", str(run_dir), "--overwrite", "--threads", args.threads,
                               "--set", f"run.dimension={args.dimension}", "--set", f"run.method={method}",
                               "--set", f"wall.slip={slip}", "--set", f"material.rheology={rheology}"]
                        for s in args.sets:
                            cmd += ["--set", s]
                        print(" ".join(cmd), file=sys.stderr, flush=True)
                        # A failed run (exit 3) keeps its last good summary: its row says so.
                        subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL)
                    s = json.loads(summary_path.read_text())
                    failed = s.get("status") != "finished"
                    ref = thesis.get(series, {})
                    exp = ref.get("exp_final_distance_m_h25") if height == "25" else None
                    th = ref.get("thesis_numerical_final_distance_m_h25", {}).get(THESIS_KEY.get((method, slip))) \
                        if height == "25" and rheology == "bingham" else None
                    d = s["final_flow_distance_m"]
                    err = f"{abs(d - exp) / exp * 100:.0f} %" if exp else ""
                    th_err = f"{abs(th - exp) / exp * 100:.0f} %" if exp and th is not None else ""
                    stop = s.get("stop_time_s")
                    if failed:
                        d_text = f"failed at {s['simulated_time_s']:.3f} s"
                        err = ""
                    else:
                        d_text = f"{d:.3f}"
                    rows.append([f"{series}", f"{height}", method, slip, rheology, d_text,
                                 "-" if stop is None else f"{stop:.2f}",
                                 "yes" if s.get("reached_end") else "no",
                                 f"{exp:.3f}" if exp else "", err,
                                 f"{th:.3f}" if th is not None else "", th_err,
                                 f"{s['density_ratio_min']:.3f}-{s['density_ratio_max']:.3f}",
                                 f"{s['bottom_pressure_detrended_std_pa']:.0f}",
                                 f"{s['simulated_time_s']:.2f}", f"{s['wall_time_s']:.0f}"])

header = ["series", "H cm", "method", "slip", "rheology", "final m", "stop s", "end",
          "exp m", "error", "thesis m", "thesis error", "density ratio", "p_b std Pa",
          "sim s", "wall s"]
lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
lines += ["| " + " | ".join(r) + " |" for r in rows]
text = "\n".join(lines) + "\n"
(out / "table.md").write_text(text)
print(text)
