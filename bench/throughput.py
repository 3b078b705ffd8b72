#!/usr/bin/python3
"""Solver throughput (issue 38): the figures the solver core is held to, for the portable build and,
when given, the release-native build side by side, with the previous run's figures in brackets.

  * the reference dam break (bench/scenes/dam_break_reference.yaml, 22,716 particles) over its first
    0.3 s on 2 threads and on 1, and the ratio to DualSPHysics 5.4's CPU build on the same machine kind
    and its own dam break of the same size (2.66 M particle-steps/s over the first 0.3 s, 2 threads);
  * the fast slide as the README main job runs it (dx = 1 cm, seepage coupling) and under the interface
    coupling, over its first 0.3 s (impact included);
  * the README main job's simulation (the same slide to t = 1.6 s), wall time;
  * cost against particle count (the reference case from 10 k to 1 M particles, a fixed number of
    steps each) and bytes per particle (slope of peak RSS);
  * with --baseline, a previous build and this one run in turn on the reference case and the seepage
    slide: these machines' speed drifts by up to a third between hours, so a speed-up is read so.

  /usr/bin/python3 bench/throughput.py --solver build/release/solver/landslide-solve
      [--native build/release-native/solver/landslide-solve] [--baseline OLD/landslide-solve] [--quick]
"""
import argparse
import datetime
import json
import os
import tempfile

import numpy as np

from bench_results import RESULTS, cpu_model, fmt, load_previous, run_solver

REFERENCE = "bench/scenes/dam_break_reference.yaml"
SLIDE = "scenes/fast_slide_subaerial.yaml"
# The main job's slide (deploy/main-job.sh): the granulate permeable under the seepage coupling.
SEEPAGE = ["numerics.coupling=COUPLING_SEEPAGE", "slides[0].drucker_prager.porosity=0.39",
           "slides[0].drucker_prager.grain_diameter=0.004"]
INTERFACE = ["numerics.coupling=COUPLING_INTERFACE"]
DUALSPHYSICS_MPS = 2.66e6  # DualSPHysics 5.4 CPU, 2 threads, its 2D dam break (21,001 particles), t <= 0.3 s
# Reference-case spacings from about 10 k to 1 M particles.
SIZES = [0.014, 0.01, 0.005, 0.0025, 0.0015]


def case(solver, scene, overrides, threads, work, tag):
    s = run_solver(solver, scene, overrides, threads, work, tag)
    return {"particles": s["particles"]["total"], "steps": s["steps"], "wall_seconds": s["wall_seconds"],
            "simulated_time": s["simulated_time"], "particle_steps_per_second": s["particle_steps_per_second"],
            "max_rss_kb": s["max_rss_kb"]}


def measure(solver, quick, work, tag):
    """Every figure for one build."""
    short = ["run.end_time=0.05" if quick else "run.end_time=0.3", "run.output_interval=0"]
    r = {"reference_2": case(solver, REFERENCE, short, 2, work, f"{tag}_ref2"),
         "reference_1": case(solver, REFERENCE, short, 1, work, f"{tag}_ref1")}
    slide_end = ["run.end_time=0.1" if quick else "run.end_time=0.3", "run.output_interval=0"]
    r["slide_seepage"] = case(solver, SLIDE, SEEPAGE + slide_end, 2, work, f"{tag}_seep")
    r["slide_interface"] = case(solver, SLIDE, INTERFACE + slide_end, 2, work, f"{tag}_iface")
    if not quick:
        r["main_job"] = case(solver, SLIDE, SEEPAGE + ["run.end_time=1.6", "run.output_interval=1.6"], 2, work,
                             f"{tag}_main")
    sizes = []
    for dx in SIZES[:3] if quick else SIZES:
        # About 760 steps at every size (the step shrinks with dx).
        end = (0.005 if quick else 0.02) * dx / 0.01
        sizes.append(dict(case(solver, REFERENCE, [f"resolution.dx={dx}", f"run.end_time={end:.6g}",
                                                   "run.output_interval=0"], 2, work, f"{tag}_size_{dx}"), dx=dx))
    r["sizes"] = sizes
    big = [s for s in sizes if s["particles"] >= 80000]
    if len(big) >= 2:
        slope, _ = np.polyfit([s["particles"] for s in big], [s["max_rss_kb"] * 1024.0 for s in big], 1)
        r["bytes_per_particle"] = float(slope)
    rates = [s["particle_steps_per_second"] for s in sizes]
    r["size_spread"] = float(max(rates) / min(rates) - 1.0)
    for key in ("reference_2", "reference_1", "slide_seepage", "slide_interface", "main_job"):
        if key in r:
            print(f"{tag} {key}: {r[key]['particle_steps_per_second'] / 1e6:.2f} M particle-steps/s, "
                  f"{r[key]['wall_seconds']:.1f} s", flush=True)
    return r


def in_turn(baseline, solver, quick, work):
    """The reference dam break and the seepage slide, a previous build and this one run in turn, twice
    each: a speed-up read within minutes, which a table against last time's figures cannot give on
    machines whose speed drifts between hours."""
    end = "run.end_time=0.05" if quick else "run.end_time=0.3"
    cases = {"reference_2": (REFERENCE, [end, "run.output_interval=0"]),
             "slide_seepage": (SLIDE, SEEPAGE + ["run.end_time=0.1" if quick else "run.end_time=0.3",
                                                 "run.output_interval=0"])}
    out = {}
    for key, (scene, overrides) in cases.items():
        rates = {"baseline": [], "this": []}
        for rep in range(2):
            for which, binary in (("baseline", baseline), ("this", solver)):
                s = run_solver(binary, scene, overrides, 2, work, f"turn_{key}_{which}_{rep}")
                rates[which].append(s["particle_steps_per_second"])
        out[key] = rates
        print(f"in turn {key}: baseline {[f'{x / 1e6:.2f}' for x in rates['baseline']]}, this build "
              f"{[f'{x / 1e6:.2f}' for x in rates['this']]} M particle-steps/s", flush=True)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--solver", required=True, help="the portable (release preset) landslide-solve")
    ap.add_argument("--native", help="the release-native preset's landslide-solve")
    ap.add_argument("--baseline", help="a previous build's portable landslide-solve, run in turn with --solver")
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    previous = load_previous("throughput.json")
    work = tempfile.mkdtemp(prefix="landslide_throughput_")
    report = {"date": datetime.datetime.utcnow().strftime("%Y-%m-%dT%H:%M:%SZ"), "cpu_model": cpu_model(),
              "cpus": os.cpu_count(), "quick": args.quick, "builds": {}}
    report["builds"]["portable"] = measure(args.solver, args.quick, work, "portable")
    if args.native:
        report["builds"]["native"] = measure(args.native, args.quick, work, "native")
    if args.baseline:
        report["in_turn"] = in_turn(args.baseline, args.solver, args.quick, work)
    os.makedirs(RESULTS, exist_ok=True)
    if not args.quick:
        with open(os.path.join(RESULTS, "throughput.json"), "w") as f:
            json.dump(report, f, indent=2)
    text = markdown(report, previous)
    if not args.quick:
        with open(os.path.join(RESULTS, "throughput.md"), "w") as f:
            f.write(text)
    print(text)


def markdown(r, prev):
    builds = list(r["builds"])

    def cell(build, key, field="particle_steps_per_second", scale=1e6, digits=2):
        now = r["builds"][build].get(key)
        if now is None:
            return "—"
        try:
            before = prev["builds"][build][key][field]
        except (TypeError, KeyError):
            before = None
        return f"{now[field] / scale:.{digits}f} [{fmt(before, scale, digits)}]"

    rows = [("reference dam break, 2 threads, t ≤ 0.3 s (M particle-steps/s; target ≥ 10)", "reference_2"),
            ("reference dam break, 1 thread, t ≤ 0.3 s", "reference_1"),
            ("fast slide, dx = 1 cm, seepage, t ≤ 0.3 s (target ≥ 8)", "slide_seepage"),
            ("fast slide, dx = 1 cm, interface, t ≤ 0.3 s (target ≥ 8)", "slide_interface")]
    lines = [f"# Solver throughput ({r['date']}, {r['cpus']} CPUs, {r['cpu_model']}{', quick' if r['quick'] else ''})",
             "", "Produced by `bash bench/run.sh`. Particle-steps count every particle a step updates, walls included. "
             "Previous figures in brackets; speeds compare only between runs on the same machine. `portable` is the "
             "release preset (any x86-64), `native` the release-native preset (-march=native).", "",
             "| figure | " + " | ".join(builds) + " |", "|---|" + "---|" * len(builds)]
    for label, key in rows:
        lines.append(f"| {label} | " + " | ".join(cell(b, key) for b in builds) + " |")
    lines.append("| ratio to DualSPHysics 5.4 CPU (2.66 M, 2 threads, t ≤ 0.3 s; target ≥ 4) | " + " | ".join(
        f"{r['builds'][b]['reference_2']['particle_steps_per_second'] / DUALSPHYSICS_MPS:.2f}" for b in builds) + " |")
    lines.append("| 1 → 2 thread speed-up (target ≥ 1.85) | " + " | ".join(
        f"{r['builds'][b]['reference_2']['particle_steps_per_second'] / r['builds'][b]['reference_1']['particle_steps_per_second']:.2f}"
        for b in builds) + " |")
    if all("main_job" in r["builds"][b] for b in builds):
        lines.append("| README main job's simulation, wall s (seepage, t = 1.6 s; target ≤ 180) | " +
                     " | ".join(cell(b, "main_job", "wall_seconds", 1, 0) for b in builds) + " |")
    lines.append("| bytes per particle (slope of peak RSS, ≥ 80 k particles) | " + " | ".join(
        fmt(r["builds"][b].get("bytes_per_particle"), 1, 0) for b in builds) + " |")
    lines.append("| cost against particle count: spread of the rate, 10 k–1 M (target ≤ 10 %) | " + " | ".join(
        f"{100 * r['builds'][b]['size_spread']:.0f} %" for b in builds) + " |")
    lines += ["", "Cost against particle count (reference case, about 760 steps each, 2 threads):", "",
              "| dx (m) | particles | " + " | ".join(f"{b} M particle-steps/s" for b in builds) + " | peak RSS (MiB) |",
              "|---|---|" + "---|" * len(builds) + "---|"]
    first = r["builds"][builds[0]]["sizes"]
    for k, s in enumerate(first):
        rates = " | ".join(f"{r['builds'][b]['sizes'][k]['particle_steps_per_second'] / 1e6:.2f}" for b in builds)
        lines.append(f"| {s['dx']} | {s['particles']} | {rates} | {s['max_rss_kb'] / 1024:.0f} |")
    if r.get("in_turn"):
        lines += ["", "A previous build (`--baseline`, portable) and this one run in turn, twice each (M particle-steps/s, "
                  "2 threads): the speed-up this build brings, read within minutes.", "",
                  "| case | baseline | this build | speed-up (means) |", "|---|---|---|---|"]
        for key, label in (("reference_2", "reference dam break, t ≤ 0.3 s"), ("slide_seepage", "fast slide, seepage, t ≤ 0.3 s")):
            t = r["in_turn"][key]
            mean = {k: sum(v) / len(v) for k, v in t.items()}
            lines.append(f"| {label} | {', '.join(f'{x / 1e6:.2f}' for x in t['baseline'])} | "
                         f"{', '.join(f'{x / 1e6:.2f}' for x in t['this'])} | {mean['this'] / mean['baseline']:.2f} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
