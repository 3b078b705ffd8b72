#!/usr/bin/python3
"""Soil-water coupling benchmarks (issue 7): the fast subaerial slide (V9, scenes/fast_slide_subaerial.yaml)
at three resolutions against Heller & Hager (2010), the submerged stable heap, and the coupled throughput
next to the water-only reference case on the same machine in the same run.

a_M is the largest crest over the gauges g2-g4 (1.7-3.7 m past the toe; g1, 0.7 m past it, stands
in the slide's splash) after the V7 sweep's 25 ms running median (heller_hager.max_crest; the raw
maximum is kept too). The formula's inputs are the scene's slide, which is the V7 sweep's base
slide: V_s = 4.83 m/s (Heller & Hager's centroid estimate from the drop height with the bed's 24
degrees), s = 0.15 m, 0.8 m x 0.15 m of 1620 kg/m3 granulate per metre of width, h = 0.3 m, 45
degrees; Heller & Hager report a +-30 % scatter about it. "Inside" counts water particles more than dx inside the slide
at the end (the soil's share of the kernel sum around them above 0.9; walls count as not soil).
"""
import json
import math
import os

import h5py
import numpy as np

import heller_hager as hh
from bench_results import RESULTS, fmt, prev_value, run_solver, start

SCENE = "scenes/fast_slide_subaerial.yaml"
HEAP = "tests/scenes/submerged_heap.yaml"
REFERENCE = "bench/scenes/dam_break_reference.yaml"
END = 1.6


# The bundled scene's slide: the same parallelogram, launch and granulate as the sweep's base run.
SLIDE = hh.Slide("base", launch=4.0, thickness=0.15, length=0.8)


def heller_hager_amplitude():
    numbers = hh.impulse_product(SLIDE.kinematic_impact_speed(), SLIDE.thickness, SLIDE.mass_per_width(), SLIDE.depth)
    return hh.max_amplitude(numbers["P"], SLIDE.depth), numbers["P"]


def water_inside_slide(result_file):
    """Water particles more than dx inside the slide at the end of the run, as the scene's
    WATER_IN_SLIDE probe read it last (solver/probes/water_in_slide.hpp; the bundled coupled
    scenes carry one)."""
    with h5py.File(result_file, "r") as f:
        for name, probe in f["probes"].items():
            if probe.attrs.get("columns") == "water_inside":
                return int(probe["value"][-1])
    raise KeyError(f"{result_file}: no WATER_IN_SLIDE probe (rerun the scene with one)")


def main():
    args, previous, work, report = start("coupled_bench.json")
    a_formula, p = heller_hager_amplitude()
    rows = []
    for dx in ([0.03, 0.02] if args.quick else [0.03, 0.02, 0.015]):
        s = run_solver(args.solver, SCENE, [f"resolution.dx={dx}", f"run.end_time={END}", f"run.output_interval={END}"],
                       2, work, f"fast_{dx}")
        a_m, a_m_raw = hh.max_crest(s["result_file"], ["g2", "g3", "g4"])
        inside = water_inside_slide(s["result_file"])
        rows.append({"dx": dx, "depth_over_dx": round(0.3 / dx, 1), "particles": s["particles"]["total"],
                     "water": s["particles"]["water"], "soil": s["particles"]["soil"], "steps": s["steps"],
                     "wall_seconds": s["wall_seconds"], "particle_steps_per_second": s["particle_steps_per_second"],
                     "wall_seconds_per_simulated_second": s["wall_seconds_per_simulated_second"],
                     "a_m": a_m, "a_m_raw": a_m_raw, "a_m_formula": a_formula, "a_m_error": a_m / a_formula - 1.0,
                     "water_inside": inside})
        print(f"V9 dx={dx}: a_M {a_m:.3f} m (Heller & Hager {a_formula:.3f} m, {100 * (a_m / a_formula - 1):+.0f} %), "
              f"{inside} water inside the slide, {s['wall_seconds']:.1f} s, "
              f"{s['particle_steps_per_second'] / 1e6:.2f} M p-steps/s")
    report["impulse_product"] = p
    report["fast_slide"] = rows

    s = run_solver(args.solver, HEAP, [], 2, work, "heap")
    with h5py.File(s["result_file"], "r") as f:
        ke = float(np.max(f["probes/soil_energy/value"][:]))
        eta = max(float(np.nanmax(np.abs(f[f"gauges/{g}/eta"][:]))) for g in ["above_heap", "beside_heap"])
    soil_mass = s["particles"]["soil"] * 1950.0 * 0.02 ** 2
    report["heap"] = {"max_rms_speed": math.sqrt(2 * ke / soil_mass), "max_abs_eta": eta,
                      "wall_seconds": s["wall_seconds"]}
    print(f"submerged heap: max rms speed {report['heap']['max_rms_speed']:.2g} m/s, max |eta| {eta:.2g} m")

    ref = run_solver(args.solver, REFERENCE, ["run.end_time=0.3", "run.output_interval=0"], 2, work, "reference")
    report["water_reference_particle_steps_per_second"] = ref["particle_steps_per_second"]
    print(f"water-only reference case (to t = 0.3 s): {ref['particle_steps_per_second'] / 1e6:.2f} M p-steps/s")

    with open(os.path.join(RESULTS, "coupled_bench.json"), "w") as f:
        json.dump(report, f, indent=2)
    write_markdown(report, previous)
    print("results in bench/results/")


def write_markdown(r, prev):
    lines = [f"# Coupled benchmarks ({r['date']}, {r['cpus']} CPUs{', quick' if r['quick'] else ''})", "",
             "Produced by `bash bench/run.sh coupled`. Particle-steps count every particle a step updates, walls "
             f"included. Machine: {r.get('cpu_model', 'unknown')}. Previous figures (from the committed JSON before "
             "this run) in brackets; speeds compare only between runs on the same machine.", "",
             f"## V9: fast subaerial slide to t = {END} s (2 threads)", "",
             f"Heller & Hager (2010): P = {r['impulse_product']:.2f}, a_M = (4/9) P^(4/5) h = "
             f"{r['fast_slide'][0]['a_m_formula']:.3f} m (V_s = {SLIDE.kinematic_impact_speed():.2f} m/s, the "
             "centroid's speed at the still-water level from the drop height), published scatter ±30 %. a_M here: the "
             "largest crest at g2–g4 after a 25 ms running median (raw maximum beside it). Inside: water particles "
             "more than Δx inside the slide at the end (target 0).", "",
             "| dx (m) | h/dx | particles (water, soil) | steps | wall (s) | M particle-steps/s | wall s per sim s | "
             "a_M (m) | raw (m) | error | inside |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for i, row in enumerate(r["fast_slide"]):
        lines.append(
            f"| {row['dx']} | {row['depth_over_dx']} | {row['particles']} ({row['water']}, {row['soil']}) | "
            f"{row['steps']} | {row['wall_seconds']:.1f} | {row['particle_steps_per_second'] / 1e6:.2f} "
            f"[{fmt(prev_value(prev, 'fast_slide', i, 'particle_steps_per_second'), 1e6)}] | "
            f"{row['wall_seconds_per_simulated_second']:.1f} | {row['a_m']:.3f} | {row['a_m_raw']:.3f} | "
            f"{100 * row['a_m_error']:+.0f} % "
            f"[{fmt(prev_value(prev, 'fast_slide', i, 'a_m_error'), 0.01, 0, ' %')}] | {row['water_inside']} |")
    heap = r["heap"]
    lines += ["", "## Submerged stable heap (`tests/scenes/submerged_heap.yaml`, 1 s)", "",
              f"Max rms soil speed {heap['max_rms_speed']:.2g} m/s, max |η| {heap['max_abs_eta']:.2g} m "
              f"({heap['wall_seconds']:.1f} s wall).", "",
              "## Throughput next to water only", "",
              f"Water-only reference dam break (`{REFERENCE}`, to t = 0.3 s, 2 threads) in the same run: "
              f"{r['water_reference_particle_steps_per_second'] / 1e6:.2f} M particle-steps/s.", ""]
    with open(os.path.join(RESULTS, "coupled_bench.md"), "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
