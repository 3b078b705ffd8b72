#!/usr/bin/python3
"""Water-solver benchmarks (issue 3): speed vs error, throughput, scaling, memory.

Every figure is measured by running landslide-solve on a bundled scene with --set
overrides; particle-steps count every particle the step updates, walls included.
"""
import json
import os

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bench_results import RESULTS, ROOT, run_solver, start  # noqa: E402
A = 0.05715  # Martin & Moyce column width


def front_error(result_file):
    ref = np.loadtxt(os.path.join(ROOT, "tests", "data", "martin_moyce_1952_surge_front.csv"), delimiter=",",
                     comments="#", skiprows=3)
    with h5py.File(result_file, "r") as f:
        t = f["probes/front/t"][:]
        x = f["probes/front/value"][:]
    z = np.interp(ref[:, 0], t * np.sqrt(2 * 9.81 / A), x / A)
    err = np.abs(z - ref[:, 1]) / ref[:, 1]
    return float(err.mean()), float(err.max())


def p1_metrics(result_file, probe):
    """V3 at one of the Buchner scene's sensors: impact time, first peak, plateau (p / ρgH)."""
    ref = np.loadtxt(os.path.join(ROOT, "tests", "data", "buchner_2002_pressure_P1.csv"), delimiter=",", comments="#",
                     skiprows=4)
    h = 0.6
    with h5py.File(result_file, "r") as f:
        t = f[f"probes/{probe}/t"][:] * np.sqrt(9.81 / h)
        p = f[f"probes/{probe}/value"][:] / (1000 * 9.81 * h)
    in_plateau = (t >= 3.2) & (t <= 5.3)
    ref_plateau = float(ref[(ref[:, 0] >= 3.2) & (ref[:, 0] <= 5.3), 1].mean())
    # The first peak through a moving mean over 0.05 in t·sqrt(g/H) (12 ms): the weakly
    # compressible water rings acoustically at impact (±0.4 ρgH at H/Δx = 60), where the
    # experiment's transducer face reads a smooth rise.
    n = max(1, int(round(0.05 / (t[1] - t[0]))))
    smooth = np.convolve(p, np.ones(n) / n, "same")
    early = (t > 2.3) & (t < 3.2)
    return {"impact": float(t[np.argmax(p > 0.05)]), "first_peak": float(smooth[early].max()),
            "first_peak_reference": float(ref[ref[:, 0] < 3.2, 1].max()),
            "plateau": float(p[in_plateau].mean()), "plateau_reference": ref_plateau}


def hydrostatic_metrics(result_file, depth=0.5):
    """V1 from the tank's snapshots: the L2 pressure error below the top 2h (of ρ0 g H) and the
    largest water speed (of sqrt(gH)), at the end and at worst after settling (t >= 5 sqrt(H/g))."""
    rho_g, u = 1000 * 9.81, np.sqrt(9.81 * depth)
    with h5py.File(result_file, "r") as f:
        h = float(f.attrs["smoothing_length"])
        snaps = [f["snapshots"][k] for k in sorted(f["snapshots"].keys(), key=int)]  # every 0.1 s from t = 0
        rows = []
        for g in snaps:
            water = g["phase"][:] == 0
            x, p, v = g["position"][:][water], g["pressure"][:][water], g["velocity"][:][water]
            below = x[:, 1] < depth - 2 * h
            err = p[below] - rho_g * (depth - x[below, 1])
            rows.append((float(np.sqrt((err ** 2).mean()) / (rho_g * depth)), float(np.sqrt((v ** 2).sum(1)).max() / u)))
    return rows


def main():
    args, previous, work, report = start("water_bench.json")

    # (0) V1 still water, to t = 10 sqrt(H/g), snapshots every 0.1 s, at H/dx = 25 and 50.
    v1 = []
    for dx in ([0.02] if args.quick else [0.02, 0.01]):
        s = run_solver(args.solver, "scenes/hydrostatic_tank.yaml", [f"resolution.dx={dx}", "run.output_interval=0.1"], 2,
                       work, f"v1_{dx}")
        rows = hydrostatic_metrics(s["result_file"])
        settled = rows[int(np.ceil(5 * np.sqrt(0.5 / 9.81) / 0.1)):]  # snapshots from t = 5 sqrt(H/g) on
        v1.append({"dx": dx, "h_over_dx": round(0.5 / dx), "particles": s["particles"]["total"],
                   "wall_seconds": s["wall_seconds"], "particle_steps_per_second": s["particle_steps_per_second"],
                   "l2_end": rows[-1][0], "max_speed_end": rows[-1][1],
                   "l2_worst_settled": max(r[0] for r in settled), "max_speed_worst_settled": max(r[1] for r in settled)})
        m = v1[-1]
        print(f"V1 dx={dx}: L2 {100 * m['l2_end']:.2f} % (worst {100 * m['l2_worst_settled']:.2f} %), max speed "
              f"{m['max_speed_end']:.1e} (worst {m['max_speed_worst_settled']:.1e}) sqrt(gH)")
    report["hydrostatic"] = v1

    # (a) Speed vs error: V2 at three resolutions, 2 threads.
    spacings = [0.004, 0.002] if args.quick else [0.004, 0.002, 0.001]
    rows = []
    for dx in spacings:
        s = run_solver(args.solver, "scenes/dam_break_martin_moyce.yaml", [f"resolution.dx={dx}", "run.output_interval=0"], 2,
                work, f"v2_{dx}")
        mean, worst = front_error(s["result_file"])
        rows.append({"dx": dx, "two_a_over_dx": round(2 * A / dx, 1), "particles": s["particles"]["total"],
                     "steps": s["steps"], "wall_seconds": s["wall_seconds"],
                     "particle_steps_per_second": s["particle_steps_per_second"],
                     "wall_seconds_per_simulated_second": s["wall_seconds_per_simulated_second"],
                     "front_error_mean": mean, "front_error_max": worst})
        print(f"V2 dx={dx}: {s['particles']['total']} particles, {s['wall_seconds']:.1f} s, "
              f"{s['particle_steps_per_second'] / 1e6:.2f} M p-steps/s, error mean {100 * mean:.1f} % max {100 * worst:.1f} %")
    report["speed_vs_error"] = rows

    # (a') V3 Buchner wall pressure at three resolutions, 2 threads: P1 as the published
    # simulations read it (the scene's sensor face) and at the sensor's nominal centre.
    v3 = []
    for dx in ([0.02, 0.01] if args.quick else [0.02, 0.01, 0.005]):
        s = run_solver(args.solver, "scenes/dam_break_buchner.yaml",
                       [f"resolution.dx={dx}", "run.output_interval=0", "run.end_time=1.5"], 2, work, f"v3_{dx}")
        v3.append({"dx": dx, "h_over_dx": round(0.6 / dx), "particles": s["particles"]["total"], "steps": s["steps"],
                   "wall_seconds": s["wall_seconds"], "particle_steps_per_second": s["particle_steps_per_second"],
                   "wall_seconds_per_simulated_second": s["wall_seconds_per_simulated_second"],
                   "P1": p1_metrics(s["result_file"], "P1"), "P1_centre": p1_metrics(s["result_file"], "P1_centre")})
        m = v3[-1]["P1"]
        print(f"V3 dx={dx}: impact {m['impact']:.2f}, first peak {m['first_peak']:.2f}, plateau {m['plateau']:.3f} "
              f"({100 * (m['plateau'] / m['plateau_reference'] - 1):+.1f} %)")
    report["buchner"] = v3

    # (b) Throughput on the reference case (to t = 1.5 s) with 2 threads, and the 1 -> 2 thread
    # scaling on its first 0.3 s (the single-thread full run alone would take ~12 minutes).
    through = {}
    cases = [("2", 2, ["run.end_time=0.3"] if args.quick else []), ("1 (t <= 0.3 s)", 1, ["run.end_time=0.3"]),
             ("2 (t <= 0.3 s)", 2, ["run.end_time=0.3"])]
    for label, threads, over in cases[:1] if args.quick else cases:
        s = run_solver(args.solver, "bench/scenes/dam_break_reference.yaml", over, threads, work, f"ref_{threads}_{len(over)}")
        through[label] = {"threads": threads, "particles": s["particles"]["total"], "steps": s["steps"],
                          "simulated_time": s["simulated_time"], "wall_seconds": s["wall_seconds"],
                          "particle_steps_per_second": s["particle_steps_per_second"],
                          "wall_seconds_per_simulated_second": s["wall_seconds_per_simulated_second"],
                          "max_rss_kb": s["max_rss_kb"]}
        print(f"reference case, {label} thread(s): {s['particle_steps_per_second'] / 1e6:.2f} M particle-steps/s, "
              f"{s['wall_seconds']:.1f} s wall for {s['simulated_time']:.2f} s simulated")
    report["throughput"] = through

    # (c) Cost vs particle count: the reference case at 4 spacings, short runs.
    sizes = []
    for dx in ([0.04, 0.02] if args.quick else [0.04, 0.02, 0.014, 0.01]):
        s = run_solver(args.solver, "bench/scenes/dam_break_reference.yaml", [f"resolution.dx={dx}", "run.end_time=0.1"], 2,
                work, f"size_{dx}")
        sizes.append({"dx": dx, "particles": s["particles"]["total"], "water": s["particles"]["water"],
                      "particle_steps_per_second": s["particle_steps_per_second"], "max_rss_kb": s["max_rss_kb"]})
    report["sizes"] = sizes

    # (d) Memory: the slope of peak RSS against the particle count, from runs large enough that
    # the particles dominate the fixed cost (libraries, threads), with a snapshot written at
    # t = 0 and at the end so that output buffers count too.
    memory_runs = []
    for dx in ([0.01, 0.005] if args.quick else [0.005, 0.0035, 0.0025]):
        s = run_solver(args.solver, "bench/scenes/dam_break_reference.yaml",
                       [f"resolution.dx={dx}", "run.end_time=0.001", "run.output_interval=0.001"], 2, work, f"memory_{dx}")
        memory_runs.append({"dx": dx, "particles": s["particles"]["total"], "water": s["particles"]["water"],
                            "max_rss_kb": s["max_rss_kb"]})
    rss = np.array([r["max_rss_kb"] * 1024.0 for r in memory_runs])
    per_particle, baseline = np.polyfit(np.array([r["particles"] for r in memory_runs], float), rss, 1)
    per_water, _ = np.polyfit(np.array([r["water"] for r in memory_runs], float), rss, 1)
    ref = sizes[-1]
    report["memory"] = {"runs": memory_runs, "bytes_per_particle_measured": float(per_particle),
                        "bytes_per_water_particle_measured": float(per_water), "baseline_bytes": float(baseline),
                        # In the reference case's own proportions (its walls are 15 % of its particles).
                        "reference_dx": ref["dx"],
                        "reference_case_bytes_per_water_particle": float(per_particle) * ref["particles"] / ref["water"]}

    with open(os.path.join(RESULTS, "water_bench.json"), "w") as f:
        json.dump(report, f, indent=2)
    write_markdown(report, previous)
    plot(report)
    print("results in bench/results/")


def fmt(v, scale=1.0, digits=2):
    return "—" if v is None else f"{v / scale:.{digits}f}"


def write_markdown(r, prev):
    def prev_row(key, idx, field):
        try:
            return prev[key][idx][field]
        except (TypeError, KeyError, IndexError):
            return None

    lines = [f"# Water solver benchmarks ({r['date']}, {r['cpus']} CPUs{', quick' if r['quick'] else ''})", "",
             "Produced by `bash bench/run.sh water`. Particle-steps count every particle a step updates, walls included.",
             f"Machine: {r.get('cpu_model', 'unknown')}. Previous figures (from the committed JSON before this run) in "
             "brackets; speeds compare only between runs on the same machine.", "",
             "## V1: still water in a tank (H = 0.5 m, to t = 10 sqrt(H/g) = 2.26 s)", "",
             "Targets: L2 pressure error below the top 2h under 0.5 % of ρ0gH; max speed under 1e-3 sqrt(gH). "
             "Worst: over the snapshots (every 0.1 s) from t = 5 sqrt(H/g) on.", "",
             "| H/dx | particles | wall (s) | L2 error, end | worst | max speed / sqrt(gH), end | worst |",
             "|---|---|---|---|---|---|---|"]
    for row in r.get("hydrostatic", []):
        lines.append(f"| {row['h_over_dx']} | {row['particles']} | {row['wall_seconds']:.1f} | "
                     f"{100 * row['l2_end']:.2f} % | {100 * row['l2_worst_settled']:.2f} % | "
                     f"{row['max_speed_end']:.1e} | {row['max_speed_worst_settled']:.1e} |")
    lines += ["", "## Speed vs error: V2 Martin & Moyce surge front", "",
             "| dx (m) | 2a/dx | particles | steps | wall (s) | M particle-steps/s | wall s per sim s | front error mean | max |",
             "|---|---|---|---|---|---|---|---|---|"]
    for i, row in enumerate(r["speed_vs_error"]):
        lines.append(f"| {row['dx']} | {row['two_a_over_dx']} | {row['particles']} | {row['steps']} | "
                     f"{row['wall_seconds']:.1f} | {row['particle_steps_per_second'] / 1e6:.2f} "
                     f"[{fmt(prev_row('speed_vs_error', i, 'particle_steps_per_second'), 1e6)}] | "
                     f"{row['wall_seconds_per_simulated_second']:.1f} | {100 * row['front_error_mean']:.1f} % "
                     f"[{fmt(prev_row('speed_vs_error', i, 'front_error_mean'), 0.01, 1)} %] | "
                     f"{100 * row['front_error_max']:.1f} % |")
    if r.get("buchner"):
        ref = r["buchner"][0]["P1"]
        lines += ["", "## Speed vs error: V3 Buchner wall pressure", "",
                  f"P1 is the scene's sensor face, 0.07–0.16 m (its top at the experimental sensor's centre, as Greco 2001 "
                  f"and Adami et al. 2012 shift the sensor; the 0.09 m length from one version of TrixiParticles' "
                  f"validation, whose earlier versions use 9 mm); P1_centre the point at the sensor's centre, 0.16 m, "
                  f"where `bash bench/run.sh peers` compares it with De Courcy et al.'s (2024) δ-SPH. Experiment: "
                  f"impact 2.45, first peak {ref['first_peak_reference']:.2f}, plateau over t·sqrt(g/H) = 3.2–5.3 "
                  f"{ref['plateau_reference']:.3f} ρgH (targets: 0.1, 15 %, 10 %). The first peak is the maximum "
                  "of a moving mean over 0.05 in t·sqrt(g/H).", "",
                  "| H/dx | particles | wall (s) | M particle-steps/s | impact | first peak | plateau | error | "
                  "P1_centre plateau |", "|---|---|---|---|---|---|---|---|---|"]
        for i, row in enumerate(r["buchner"]):
            m, c = row["P1"], row["P1_centre"]
            lines.append(f"| {row['h_over_dx']} | {row['particles']} | {row['wall_seconds']:.1f} | "
                         f"{row['particle_steps_per_second'] / 1e6:.2f} | {m['impact']:.2f} | {m['first_peak']:.2f} | "
                         f"{m['plateau']:.3f} | {100 * (m['plateau'] / m['plateau_reference'] - 1):+.1f} % | "
                         f"{c['plateau']:.3f} |")
    lines += ["", "## Throughput: reference dam break (1 m x 2 m column, 4 m tank, dx = 0.01 m, t = 1.5 s)", "",
              "| threads | particles | steps | wall (s) | M particle-steps/s | wall s per sim s | max RSS (MiB) |",
              "|---|---|---|---|---|---|---|"]
    for threads, t in r["throughput"].items():
        p = None
        try:
            p = prev["throughput"][threads]["particle_steps_per_second"]
        except (TypeError, KeyError):
            pass
        lines.append(f"| {threads} | {t['particles']} | {t['steps']} | {t['wall_seconds']:.1f} | "
                     f"{t['particle_steps_per_second'] / 1e6:.2f} [{fmt(p, 1e6)}] | "
                     f"{t['wall_seconds_per_simulated_second']:.1f} | {t['max_rss_kb'] / 1024:.1f} |")
    one, two = r["throughput"].get("1 (t <= 0.3 s)"), r["throughput"].get("2 (t <= 0.3 s)")
    if one and two:
        sp = two["particle_steps_per_second"] / one["particle_steps_per_second"]
        lines += ["", f"Scaling 1 -> 2 threads (reference case, t <= 0.3 s): {sp:.2f}x."]
    lines += ["", "## Cost vs particle count (reference case, t = 0.1 s, 2 threads)", "",
              "| dx (m) | particles | M particle-steps/s | max RSS (MiB) |", "|---|---|---|---|"]
    for s in r["sizes"]:
        lines.append(f"| {s['dx']} | {s['particles']} | {s['particle_steps_per_second'] / 1e6:.2f} | "
                     f"{s['max_rss_kb'] / 1024:.1f} |")
    if "memory" in r:
        m = r["memory"]
        prev_m = (prev or {}).get("memory", {})
        lines += ["", "## Memory (reference case, peak RSS, a snapshot written at t = 0 and at the end)", "",
                  "| dx (m) | particles | water | max RSS (MiB) |", "|---|---|---|---|"]
        for run in m.get("runs", []):
            lines.append(f"| {run['dx']} | {run['particles']} | {run['water']} | {run['max_rss_kb'] / 1024:.1f} |")
        lines += ["", f"Slope of peak RSS: {m['bytes_per_particle_measured']:.0f} bytes per particle "
                      f"[{fmt(prev_m.get('bytes_per_particle_measured'), 1, 0)}], "
                      f"{fmt(m.get('bytes_per_water_particle_measured'), 1, 0)} bytes per water particle."]
        if m.get("reference_case_bytes_per_water_particle"):
            lines.append(f"In the reference case's proportions (dx = {m['reference_dx']} m, walls included): "
                         f"{m['reference_case_bytes_per_water_particle']:.0f} bytes per water particle (target 150).")
    with open(os.path.join(RESULTS, "water_bench.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def plot(r):
    rows = r["speed_vs_error"]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot([x["wall_seconds"] for x in rows], [100 * x["front_error_mean"] for x in rows], "o-", label="mean")
    ax.plot([x["wall_seconds"] for x in rows], [100 * x["front_error_max"] for x in rows], "s--", label="max")
    for x in rows:
        ax.annotate(f"2a/dx={x['two_a_over_dx']}", (x["wall_seconds"], 100 * x["front_error_mean"]), fontsize=8)
    ax.set_xscale("log")
    ax.set_xlabel("wall time (s), 2 threads")
    ax.set_ylabel("surge-front error vs Martin & Moyce (%)")
    ax.set_title("V2 dam break: error vs cost")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(RESULTS, "speed_vs_error.png"), dpi=120)


if __name__ == "__main__":
    main()
