#!/usr/bin/env python3
"""Checks the layer order of src/ and app/ (docs/architecture.md) from their #include lines.

    tools/check_layers.py [--root DIR] [--expect PATH:LINE ...]

A file may include files of its own folder and of the folders of lower rank. Folders of one
rank are siblings and include nothing of each other (solvers/mps and solvers/sph; models,
mixture and aggregate). A geometry (cases/) serves both methods, so it includes nothing of
either method's own folder. Every folder under src/ must have a rank: a new one is added here and in
docs/architecture.md. Exit 0 when every include keeps the order, else 1 with one line per
wrong include (file:line, what it includes, and why that is wrong). With --expect (the check's
own test, on a tree of deliberately wrong includes), exit 0 exactly when the wrong includes
found are the expected ones, each named by the end of its path and its line.
"""
import argparse
import pathlib
import re
import sys

# Rank by folder, low to high; a file's folder is the longest of these its path starts with.
RANKS = [
    ["core"],                   # particles, vectors, neighbour search, errors, parallel loop
    ["io"],                     # file formats: strict case reader, VTK, atomic files, bytes
    ["models", "mixture", "aggregate"],  # rheology, slip laws, kernels, wall motions; mixture
                                         # laws; the coarse-aggregate generator
    ["pumping"],                # analytical pumping models
    ["linalg"],                 # sparse solvers
    ["solvers"],                # what both methods share: stepper, stages, state, operators
    ["solvers/mps", "solvers/sph"],  # each method's own step
    ["analysis"],               # probes and exact solutions
    ["cases"],                  # geometries: reader, builder, probe, theory; their registry
    ["config"],                 # the typed case read from a case file
    ["driver"],                 # `freshflow run`: case -> stepper -> run directory
    ["report"],                 # `freshflow report`: a run directory -> an HTML page
    ["app"],                    # the command line
]
RANK = {folder: k for k, folders in enumerate(RANKS) for folder in folders}
# Each method's own folder, and the folders that serve both methods and so may not include it.
METHOD_OWN = {"solvers/mps": {"cases"}, "solvers/sph": {"cases"}}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def folder_of(relative):
    """The ranked folder of a path relative to src/ (or 'app'), or None."""
    parts = relative.split("/")
    for n in (2, 1):
        candidate = "/".join(parts[:n])
        if len(parts) > n and candidate in RANK:
            return candidate
    return None


def check(root):
    problems = []
    sources = [(p, p.relative_to(root / "src").as_posix()) for p in (root / "src").rglob("*")
               if p.suffix in (".hpp", ".cpp")]
    sources += [(p, "app/" + p.relative_to(root / "app").as_posix())
                for p in (root / "app").rglob("*") if p.suffix in (".hpp", ".cpp")] \
        if (root / "app").exists() else []
    for path, relative in sorted(sources):
        here = folder_of(relative)
        if here is None:
            problems.append(f"{path}: folder has no rank in tools/check_layers.py")
            continue
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            target = folder_of(m.group(1))
            if target is None or target == here:
                continue  # a local include ("commands.hpp") or the same folder
            where = f"{path}:{number}: includes \"{m.group(1)}\""
            if RANK[target] > RANK[here]:
                problems.append(f"{where}: {target} lies above {here} (upward include)")
            elif RANK[target] == RANK[here]:
                problems.append(f"{where}: {target} and {here} are siblings")
            elif here in METHOD_OWN.get(target, ()):
                problems.append(f"{where}: {target} is its method's own; {here} serves both "
                                f"methods (use what solvers/ shares)")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", default=str(pathlib.Path(__file__).resolve().parent.parent))
    ap.add_argument("--expect", action="append", default=[])
    args = ap.parse_args()
    problems = check(pathlib.Path(args.root))
    for p in problems:
        print(p)
    if args.expect:
        found = [p.split(": ")[0] for p in problems]
        unmatched = [e for e in args.expect if not any(f.endswith(e) for f in found)]
        extra = [f for f in found if not any(f.endswith(e) for e in args.expect)]
        for e in unmatched:
            print(f"check_layers: expected a wrong include at {e}, found none")
        for f in extra:
            print(f"check_layers: did not expect {f}")
        return 1 if unmatched or extra else 0
    if problems:
        print(f"check_layers: {len(problems)} include(s) break the layer order "
              f"(docs/architecture.md)")
        return 1
    print("check_layers: every include keeps the layer order")
    return 0


if __name__ == "__main__":
    sys.exit(main())
