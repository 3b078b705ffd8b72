#!/usr/bin/python3
"""How close to yield the Bui (2008) column's deposit rests (V4): runs scenes/column_collapse_bui2008.yaml
to rest and reads its last snapshot. Per band of x it prints the soil's mean yield ratio
√J2 / (α_φ(−I1) + k_c) (1 on the Drucker–Prager surface, plane-strain fit), the friction angle
the in-plane stress mobilises (asin of the largest shear over the in-plane mean stress) and σzz
over the in-plane mean. A band at yield holds its slope by its strength; one below yield
stopped there with strength to spare.

    /usr/bin/python3 bench/deposit_stress_state.py --solver build/release/solver/landslide-solve [--dx 0.005]
"""
import argparse
import math
import os
import tempfile

import h5py
import numpy as np
import yaml

from bench_results import ROOT, run_solver

SCENE = "scenes/column_collapse_bui2008.yaml"
END = 0.8  # s: the column is at rest (bench/results/soil_bench.md)
BANDS = [(0.0, 0.08), (0.08, 0.15), (0.15, 0.22), (0.22, 0.28), (0.28, 0.34), (0.34, 0.40)]
SOIL_PHASE = 1  # scene::Phase::Soil as written to snapshots


def yield_constants(friction_deg, cohesion):
    """α_φ and k_c of the plane-strain Drucker–Prager fit to Mohr–Coulomb (docs/physics.md §1.3)."""
    t = math.tan(math.radians(friction_deg))
    root = math.sqrt(9.0 + 12.0 * t * t)
    return t / root, 3.0 * cohesion / root


def band_table(result_file, alpha, k):
    """The bands' figures from the run's last snapshot."""
    with h5py.File(result_file, "r") as f:
        snaps = f["snapshots"]
        g = snaps[max(snaps.keys(), key=int)]
        soil = g["phase"][:] == SOIL_PHASE
        x = g["position"][:][soil]
        sxx, syy, sxy, szz = (g["stress"][:][soil][:, c] for c in range(4))
    i1 = sxx + syy + szz
    mean = i1 / 3.0
    j2 = 0.5 * ((sxx - mean) ** 2 + (syy - mean) ** 2 + (szz - mean) ** 2) + sxy ** 2
    ratio = np.sqrt(j2) / np.maximum(-alpha * i1 + k, 1e-12)
    inplane = 0.5 * (sxx + syy)
    shear = np.sqrt((0.5 * (sxx - syy)) ** 2 + sxy ** 2)
    mobilised = np.degrees(np.arcsin(np.clip(shear / np.maximum(-inplane, 1e-12), 0.0, 1.0)))
    rows = []
    for lo, hi in BANDS:
        sel = (x[:, 0] >= lo) & (x[:, 0] < hi) & (inplane < 0.0)
        if sel.any():
            rows.append({"x": (lo, hi), "particles": int(sel.sum()), "top": float(x[sel, 1].max()),
                         "yield_ratio": float(ratio[sel].mean()), "mobilised_deg": float(mobilised[sel].mean()),
                         "szz_over_inplane": float(np.mean(szz[sel] / inplane[sel]))})
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--solver", required=True)
    ap.add_argument("--dx", type=float, default=0.005)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args()
    with open(os.path.join(ROOT, SCENE)) as f:
        dp = yaml.safe_load(f)["slides"][0]["drucker_prager"]
    alpha, k = yield_constants(dp["friction_deg"], dp.get("cohesion", 0.0))
    with tempfile.TemporaryDirectory() as work:
        s = run_solver(args.solver, SCENE, [f"resolution.dx={args.dx}", f"run.end_time={END}",
                                            f"run.output_interval={END}"], args.threads, work, "column")
        rows = band_table(s["result_file"], alpha, k)
    print(f"Bui column at dx = {args.dx} m, t = {END} s, phi = {dp['friction_deg']} deg (alpha_phi = {alpha:.4f})")
    print("x band (m)   particles  top (m)  yield ratio  mobilised (deg)  szz / in-plane mean")
    for r in rows:
        print(f"{r['x'][0]:.2f}-{r['x'][1]:.2f}   {r['particles']:9d}  {r['top']:.3f}    {r['yield_ratio']:.2f}"
              f"         {r['mobilised_deg']:5.1f}            {r['szz_over_inplane']:.2f}")


if __name__ == "__main__":
    main()
