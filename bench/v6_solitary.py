#!/usr/bin/python3
"""V6: the bundled solitary wave (scenes/solitary_wave.yaml, A/h = 0.2 on h = 0.5 m, 20h of travel)
at several h/dx: the crest's loss from g1 to g5 and from g2 to g5, and the celerity between g2 and
g5 against c = sqrt(g (h + A)). Targets (shared/validation/CASES.md): loss < 5 %, celerity within 3 %.

  /usr/bin/python3 bench/v6_solitary.py --solver build/release/solver/landslide-solve [--quick]
"""
import json
import os

import h5py
import numpy as np

from bench_results import RESULTS, fmt, prev_value, run_solver, start

SCENE = "scenes/solitary_wave.yaml"
DEPTH, AMPLITUDE = 0.5, 0.1
GAUGE_X = {"g1": 5.0, "g2": 7.5, "g3": 10.0, "g4": 12.5, "g5": 15.0}


def crests(result_file):
    """Each gauge's highest reading and its time."""
    out = {}
    with h5py.File(result_file, "r") as f:
        for name in GAUGE_X:
            t, eta = f["gauges"][name]["t"][:], f["gauges"][name]["eta"][:]
            k = int(np.nanargmax(eta))
            out[name] = (float(eta[k]), float(t[k]))
    return out


def main():
    args, previous, work, report = start("v6_solitary.json")
    c = float(np.sqrt(9.81 * (DEPTH + AMPLITUDE)))
    rows = []
    for ratio in ([13] if args.quick else [13, 25]):
        dx = DEPTH / ratio
        s = run_solver(args.solver, SCENE, [f"resolution.dx={dx!r}", "run.output_interval=0"], 2, work, f"v6_{ratio}")
        cr = crests(s["result_file"])
        celerity = (GAUGE_X["g5"] - GAUGE_X["g2"]) / (cr["g5"][1] - cr["g2"][1])
        rows.append({"h_over_dx": ratio, "dx": dx, "particles": s["particles"]["total"],
                     "wall_seconds": s["wall_seconds"], "crest": {k: v[0] for k, v in cr.items()},
                     "loss_g1_g5": 1.0 - cr["g5"][0] / cr["g1"][0], "loss_g2_g5": 1.0 - cr["g5"][0] / cr["g2"][0],
                     "celerity_error": celerity / c - 1.0})
        r = rows[-1]
        print(f"V6 h/dx={ratio}: crest g1 {cr['g1'][0]:.4f} m, g5 {cr['g5'][0]:.4f} m, loss g1->g5 "
              f"{100 * r['loss_g1_g5']:.1f} %, g2->g5 {100 * r['loss_g2_g5']:.1f} %, celerity "
              f"{100 * r['celerity_error']:+.1f} % ({s['wall_seconds']:.0f} s)", flush=True)
    report["runs"] = rows
    with open(os.path.join(RESULTS, "v6_solitary.json"), "w") as f:
        json.dump(report, f, indent=2)
    lines = [f"# V6: solitary wave, A/h = 0.2, 20h of travel ({report['date']})", "",
             "Produced by `bash bench/run.sh v6`: `scenes/solitary_wave.yaml` (Wendland C2, h = 2 dx; the wave laid "
             "with u = c eta/(h + eta)) at each h/dx, 2 threads. Loss: 1 - crest at g5 / crest at g1 (and g2); "
             "celerity between the crests at g2 and g5 against sqrt(g (h + A)). Targets: loss < 5 %, celerity "
             "within 3 %. Previous figures in brackets.", "",
             "| h/dx | particles | wall (s) | crest g1 (m) | crest g5 (m) | loss g1 → g5 | loss g2 → g5 | celerity |",
             "|---|---|---|---|---|---|---|---|"]
    for i, r in enumerate(rows):
        lines.append(f"| {r['h_over_dx']} | {r['particles']} | {r['wall_seconds']:.0f} | {r['crest']['g1']:.4f} | "
                     f"{r['crest']['g5']:.4f} | {100 * r['loss_g1_g5']:.1f} % "
                     f"[{fmt(prev_value(previous, 'runs', i, 'loss_g1_g5'), 0.01, 1, ' %')}] | "
                     f"{100 * r['loss_g2_g5']:.1f} % | {100 * r['celerity_error']:+.1f} % |")
    with open(os.path.join(RESULTS, "v6_solitary.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
