#!/usr/bin/env python3
"""Before/after equality of two solver builds on every bundled scene.

Runs each scene of scenes/ (and the test scenes named below) with both solvers to the same
short end time, then compares every gauge and probe sample: bit for bit, or else the largest
difference relative to the series' range. A refactor that keeps the arithmetic must show
"identical"; one that reorders sums (a different pair order, another vector width) shows
rounding that grows with time in a chaotic flow, and the table says how much.

  /usr/bin/python3 bench/equivalence.py --old OLD/landslide-solve --new NEW/landslide-solve
      [--end-time 0.2] [--scenes scenes/*.yaml] [--threads 2] [--bound 1e-3]

Exit status 1 when a series differs by more than --bound (relative to its range).
"""
import argparse
import glob
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "client", "python"))
from landslide_client.results import read_result  # noqa: E402

import numpy as np  # noqa: E402

EXTRA_SCENES = ["tests/scenes/piston_bore.yaml", "tests/scenes/submerged_heap.yaml",
                "tests/scenes/rigid_block_incline.yaml", "tests/scenes/bingham_slump.yaml"]


def run(solver, scene, end_time, threads, out):
    cmd = [solver, scene, "--set", f"run.end_time={end_time}", "--threads", str(threads), "--out", out, "-q"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{done.stdout}{done.stderr}")
    return read_result(out)


def compare(a, b):
    """Yields (kind, name, verdict, relative difference) for every series of two results."""
    for kind in ("gauges", "probes"):
        for name in sorted(set(a[kind]) | set(b[kind])):
            if name not in a[kind] or name not in b[kind]:
                yield kind, name, "missing", float("inf")
                continue
            (ta, va, _), (tb, vb, _) = a[kind][name], b[kind][name]
            va, vb = np.asarray(va, dtype=float), np.asarray(vb, dtype=float)
            # The sample times are step times: a rounding in the time step moves them by ulps, or
            # by a whole step where a crossing of the sampling time moved; up to 1 % of the
            # interval the samples are the same ones.
            ta, tb = np.asarray(ta, dtype=float), np.asarray(tb, dtype=float)
            interval = np.median(np.diff(ta)) if ta.size > 1 else 1.0
            if va.shape != vb.shape or ta.shape != tb.shape or np.max(np.abs(ta - tb), initial=0.0) > 0.01 * interval:
                yield kind, name, f"different sampling ({ta.size} and {tb.size} samples)", float("inf")
                continue
            if np.array_equal(va, vb, equal_nan=True):
                yield kind, name, "identical", 0.0
                continue
            finite = np.isfinite(va) & np.isfinite(vb)
            span = np.ptp(va[finite]) if finite.any() else 0.0
            diff = np.max(np.abs(va[finite] - vb[finite])) if finite.any() else float("inf")
            yield kind, name, "rounding", diff / span if span > 0 else float("inf")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--old", required=True)
    ap.add_argument("--new", required=True)
    ap.add_argument("--end-time", type=float, default=0.2)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--bound", type=float, default=1e-3)
    ap.add_argument("--scenes", nargs="*", default=sorted(glob.glob("scenes/*.yaml")) + EXTRA_SCENES)
    args = ap.parse_args()
    worst = 0.0
    print(f"| scene | series | verdict | max diff / range (t <= {args.end_time} s) |")
    print("|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        for scene in args.scenes:
            tag = os.path.splitext(os.path.basename(scene))[0]
            a = run(args.old, scene, args.end_time, args.threads, os.path.join(work, tag + "_old.h5"))
            b = run(args.new, scene, args.end_time, args.threads, os.path.join(work, tag + "_new.h5"))
            for kind, name, verdict, rel in compare(a, b):
                worst = max(worst, rel)
                print(f"| {tag} | {kind[:-1]} {name} | {verdict} | {rel:.2e} |", flush=True)
    print(f"\nlargest relative difference: {worst:.2e} (bound {args.bound:g})")
    return 0 if worst <= args.bound else 1


if __name__ == "__main__":
    sys.exit(main())
