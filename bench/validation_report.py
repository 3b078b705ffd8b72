#!/usr/bin/python3
"""The validation report, one command (bash bench/run.sh report): runs the Heller & Hager sweep (V7)
and the dilatancy study (V10, which also gives the V8 and V9 snapshots and gauge traces) under the
interface and the seepage couplings, the fast slide as Drucker-Prager, Bingham and rigid slides, and
the coupled hard cases H1 and H5, then writes docs/validation/README.md with its PNG figures and
report.json.
Speed against error also takes in the water, soil and coupled benchmarks' committed results
(bench/results/*.json), so every benchmarked case sits on one figure.

  --quick    coarser runs (a smoke check of the report itself; its numbers are not the report's)
  --reuse    keep runs already in the work directory whose scene is unchanged
  --fine     also run both paper cases to their end at dx = 1 cm (about 30 minutes more); their
             figures are kept in docs/validation/fine_runs.json and shown by later reports too
  --fine-v7 seepage[,interface]
             also run the V7 sweep at dx = 1 cm under those couplings (about 70 minutes each); kept
             in docs/validation/fine_v7.json, one entry per coupling, and shown by later reports too
  --keep v7,v7_seepage,v10_seepage,hard_cases
             take those sections' rows from the committed report.json instead of rerunning them, for a
             change that leaves them alone (the report names the day each ran)
  --keep-seepage
             the same as --keep v7_seepage,v10_seepage (about a third of the time: 22 minutes)
  --text     only rewrite README.md from the committed report.json and the fine runs' files (after a
             change to the text, or a benchmark rerun: speed against error is redrawn from
             bench/results/); with --fine, run the fine cases first (the rest is not rerun)
"""
import argparse
import datetime
import json
import os
import shutil

import h5py
import numpy as np
import yaml

import report_figures as figs
import report_text
import water_scores
import v7_sweep
import v10_dilatancy
from bench_results import RESULTS, ROOT, cpu_model, run_scene
from coupled_bench import water_inside_slide

OUT = os.path.join(ROOT, "docs", "validation")
KEEPABLE = ("v7", "v7_seepage", "v10_seepage", "hard_cases")


def h1_scene(dx):
    """H1: the fast slide launched at 7 m/s (it meets the water at about 8 m/s), to t = 1.6 s."""
    with open(f"{ROOT}/scenes/fast_slide_subaerial.yaml") as f:
        h1 = yaml.safe_load(f)
    h1["resolution"]["dx"] = dx
    h1["slides"][0]["initial_velocity"] = {"x": 4.95, "y": -4.95}
    h1["run"].update({"end_time": 1.6, "output_interval": 1.6})
    return h1


def kept_date(report, section):
    """The day a section of a committed report ran (a report that kept it names that day)."""
    return report.get("kept", {}).get(section, report["date"])


def run_date(result_file):
    """The day a run's result was written (a reused run keeps the day it ran)."""
    return datetime.datetime.utcfromtimestamp(os.path.getmtime(result_file)).strftime("%Y-%m-%d")


def hard_cases(solver, work, dx, reuse):
    """H1 (the fast slide launched at 7 m/s) and H5 (6 cm of water over a slumping heap): the run's
    status, the water inside the slide and the energy budget."""
    h1 = h1_scene(dx)
    with open(f"{ROOT}/tests/scenes/submerged_heap.yaml") as f:
        h5 = yaml.safe_load(f)
    h5["water"]["regions"][0]["box"]["max"]["y"] = 0.26
    h5["water"]["level"] = 0.26
    h5["slides"][0]["drucker_prager"]["friction_deg"] = 10
    h5["run"]["output_interval"] = 1.0
    rows = []
    for name, scene in (("H1", h1), ("H5", h5)):
        s = run_scene(solver, scene, 2, work, f"hard_{name}_{scene['resolution']['dx']}", reuse)
        with h5py.File(s["result_file"], "r") as f:
            total = f["probes/energy/value"][:, 2]  # columns kinetic, potential, total
            front = f["probes/front/value"][:]
        rows.append({"case": name, "dx": scene["resolution"]["dx"], "status": s["status"],
                     "water": s["particles"]["water"], "lost": s["particles"].get("lost", 0),
                     "water_inside": water_inside_slide(s["result_file"]),
                     "max_front_speed": float(np.nanmax(front[:, 1])),
                     "energy_max_over_initial": float(np.max(total) / total[0]), "wall_seconds": s["wall_seconds"],
                     "water_drained": s.get("water_drained", 0)})
        r = rows[-1]
        print(f"{name}: {r['status']}, {r['water_inside']} water inside the slide, E_max/E_0 "
              f"{r['energy_max_over_initial']:.3f}", flush=True)
    return rows


def slide_models(solver, work, reuse, elasto_plastic):
    """The paper's comparison of slide models on the fast slide, beside the Drucker-Prager run
    (V10's psi = 0): the granulate as a regularised Bingham fluid whose yield stress is its
    Coulomb strength at the slide's mid-depth on the ramp, tau_y = rho g (s/2) cos(45) tan(43)
    ~ 800 Pa (mu_B = 1 Pa s, m = 0.1 s), and as a rigid block of the same shape and density
    sliding freely on the same 24-degree bed."""
    case = v10_dilatancy.CASES["fast"]
    rows = [{"model": "Drucker–Prager (φ 43°, ψ 0)", "status": elasto_plastic.get("status"),
             **{k: elasto_plastic[k] for k in ("t", "front", "runout", "deposit_thickness", "max_crest", "min_trough",
                                               "volumetric_strain")}, "result_file": elasto_plastic["result_file"]}]
    for key, model, material in (
            ("bingham", "Bingham (τ_y 800 Pa, μ_B 1 Pa s, m 0.1 s)",
             lambda rho: {"bingham": {"density": rho, "yield_stress": 800.0, "plastic_viscosity": 1.0,
                                      "regularisation": 0.1}}),
            ("rigid", "rigid block, sliding freely (δ 24°)",
             lambda rho: {"rigid": {"density": rho, "free_sliding": {}}})):
        scene = case.scene(0.0, "PLASTIC_POTENTIAL_ALPHA_PSI")
        scene["name"] = f"{key}_fast_slide"
        slide = scene["slides"][0]
        density = slide.pop("drucker_prager")["density"]
        slide.update(material(density))
        s = run_scene(solver, scene, 2, work, f"{key}_fast_{case.dx}", reuse)
        rows.append({"model": model, "status": s["status"], **v10_dilatancy.measure(case, s["result_file"], density),
                     "result_file": s["result_file"]})
        r = rows[-1]
        print(f"{model} fast slide: run-out {r['runout']:.3f} m, deposit {r['deposit_thickness']:.3f} m, crest "
              f"{r['max_crest']:.3f} m", flush=True)
    return rows


def fine_runs(solver, work, reuse):
    """V8 and V9 as bundled (dx = 1 cm) to their end times, and H1 at the same dx: do they run
    stably, at what cost."""
    rows = []
    for key, scene_path, gauges in (("V8 slow", "scenes/slow_slide_submerged.yaml", None),
                                    ("V9 fast", "scenes/fast_slide_subaerial.yaml", ["g2", "g3", "g4"]),
                                    ("H1 fast at 7 m/s", None, None)):
        if scene_path is None:
            scene = h1_scene(0.01)
        else:
            with open(f"{ROOT}/{scene_path}") as f:
                scene = yaml.safe_load(f)
        s = run_scene(solver, scene, 2, work, f"fine_{key.split()[0]}", reuse)
        row = {"case": key, "scene": scene_path or "scenes/fast_slide_subaerial.yaml, launched at 7 m/s",
               "dx": scene["resolution"]["dx"], "end_time": scene["run"]["end_time"],
               "status": s["status"], "particles": s["particles"]["total"], "lost": s["particles"].get("lost", 0),
               "steps": s["steps"],
               "wall_seconds": s["wall_seconds"], "particle_steps_per_second": s["particle_steps_per_second"],
               "water_inside": water_inside_slide(s["result_file"]),
               "water_drained": s.get("water_drained", 0), "date": run_date(s["result_file"])}
        with h5py.File(s["result_file"], "r") as f:
            if "probes/energy" in f:
                total = f["probes/energy/value"][:, 2]  # columns kinetic, potential, total
                row["energy_max_over_initial"] = float(np.max(total) / total[0])
        if gauges:
            import heller_hager
            row["a_m"] = heller_hager.max_crest(s["result_file"], gauges)[0]
        rows.append(row)
        print(f"fine {key}: {row['status']}, {row['steps']} steps, {row['wall_seconds']:.0f} s, {row['water_inside']} "
              f"inside, {row['water_drained']} drained", flush=True)
    with open(os.path.join(OUT, "fine_runs.json"), "w") as f:
        json.dump(rows, f, indent=1)
    return rows


def has_drainage(result_file):
    """Whether the run's physics plan held the drainage of trapped water (numerics.interface_drainage,
    opt-in since 2026-12-24)."""
    with h5py.File(result_file, "r") as f:
        return "drainage of trapped water" in str(f.attrs.get("physics", ""))


def has_separation(result_file):
    """Whether the run's physics plan held the interface coupling's unlike-pair separation (the
    default since 2026-12-23; runs before it went without)."""
    with h5py.File(result_file, "r") as f:
        return "unlike-pair separation" in str(f.attrs.get("physics", ""))


def fine_v7(solver, work, reuse, couplings):
    """The V7 sweep at v7_sweep.FINE_DX under each named coupling, merged into fine_v7.json so that
    a coupling run on another day keeps its entry."""
    path = os.path.join(OUT, "fine_v7.json")
    kept = json.load(open(path)) if os.path.exists(path) else {}
    for coupling in couplings:
        rows = v7_sweep.run(solver, work, v7_sweep.FINE_DX, reuse, seepage=coupling == "seepage")
        kept[coupling] = {"rows": rows, "trend_slope": v7_sweep.trend_slope(rows),
                          "date": max(run_date(r["result_file"]) for r in rows),
                          "separation": all(has_separation(r["result_file"]) for r in rows)}
        for r in rows:
            r.pop("result_file", None)
    with open(path, "w") as f:
        json.dump(kept, f, indent=1)


def speed_error_points(v7_rows, v7_seepage_rows, v7_fine):
    """Every benchmarked case's (wall seconds per simulated second, error) from bench/results/, and
    the V7 sweep's runs, coarse and fine."""
    points = []

    def load(name):
        path = os.path.join(RESULTS, name)
        return json.load(open(path)) if os.path.exists(path) else {}

    for r in load("water_bench.json").get("speed_vs_error", []):
        points.append({"case": "V2 dam-break front (mean)", "label": f"dx {r['dx']}",
                       "wall_per_sim_s": r["wall_seconds_per_simulated_second"], "error": r["front_error_mean"]})
    for r in load("water_bench.json").get("buchner", []):
        m = r["P1"]
        points.append({"case": "V3 wall-pressure plateau (P1)", "label": f"dx {r['dx']}",
                       "wall_per_sim_s": r["wall_seconds_per_simulated_second"],
                       "error": m["plateau"] / m["plateau_reference"] - 1.0})
    for r in load("soil_bench.json").get("v4", []):
        points.append({"case": "V4 column run-out (Lube)", "label": f"dx {r['dx']}",
                       "wall_per_sim_s": r["wall_seconds_per_simulated_second"], "error": r["runout_error"]})
        if "deposit_edge_error" in r:
            points.append({"case": "V4 column deposit edge (Lube)", "label": f"dx {r['dx']}",
                           "wall_per_sim_s": r["wall_seconds_per_simulated_second"], "error": r["deposit_edge_error"]})
    for r in load("coupled_bench.json").get("fast_slide", []):
        points.append({"case": "V9 fast slide a_M", "label": f"dx {r['dx']}",
                       "wall_per_sim_s": r["wall_seconds_per_simulated_second"], "error": r["a_m_error"]})
    groups = [("interface", v7_rows), ("seepage", v7_seepage_rows)] + [(c, f["rows"]) for c, f in v7_fine.items()]
    for coupling, rows in groups:
        for r in rows:
            points.append({"case": f"V7 sweep a_M ({coupling}, Δx {r['dx']})", "label": r["run"],
                           "wall_per_sim_s": r["wall_seconds"] / v7_sweep.END, "error": r["a_m_error"]})
    return points


def water_cases():
    """The water cases' scores from bench/results/, and V11's figure beside the report."""
    figure = os.path.join(RESULTS, "v11_lobovsky.png")
    if os.path.exists(figure):
        shutil.copy(figure, os.path.join(OUT, "v11_lobovsky.png"))
    return water_scores.gather()


def rewrite_text():
    """README.md from the committed report.json, with the fine runs' sections read afresh from their
    own files (fine_runs.json, fine_v7.json), which later runs may have replaced, and speed against
    error (its table and figure) afresh from the benchmarks' committed results."""
    with open(os.path.join(OUT, "report.json")) as f:
        report = json.load(f)
    for key, name in (("fine", "fine_runs.json"), ("v7_fine", "fine_v7.json")):
        path = os.path.join(OUT, name)
        if os.path.exists(path):
            with open(path) as f:
                report[key] = json.load(f)
    report["speed_vs_error"] = speed_error_points(report["v7"]["rows"], report["v7_seepage"]["rows"],
                                                  report.get("v7_fine", {}))
    report["water"] = water_cases()
    figs.speed_vs_error(report["speed_vs_error"], os.path.join(OUT, "speed_vs_error.png"))
    with open(os.path.join(OUT, "README.md"), "w") as f:
        f.write(report_text.markdown(report))
    with open(os.path.join(OUT, "report.json"), "w") as f:
        json.dump(report, f, indent=1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--solver")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--fine", action="store_true")
    ap.add_argument("--fine-v7", default="", help="couplings, comma-separated: seepage, interface")
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "validation_runs"))
    ap.add_argument("--text", action="store_true")
    ap.add_argument("--keep", default="", help="sections, comma-separated: " + ", ".join(KEEPABLE))
    ap.add_argument("--keep-seepage", action="store_true")
    args = ap.parse_args()
    if args.text:
        if args.fine:
            if not args.solver:
                ap.error("--fine --text runs the fine cases: give --solver")
            os.makedirs(args.work, exist_ok=True)
            fine_runs(args.solver, args.work, args.reuse)
        rewrite_text()
        return
    if not args.solver:
        ap.error("--solver is required (except with --text alone)")
    fine_couplings = [c for c in args.fine_v7.split(",") if c]
    if any(c not in ("seepage", "interface") for c in fine_couplings):
        ap.error(f"--fine-v7: unknown coupling in {args.fine_v7!r} (seepage, interface)")
    os.makedirs(args.work, exist_ok=True)
    os.makedirs(OUT, exist_ok=True)
    if args.quick:
        for key, case in v10_dilatancy.CASES.items():
            case.dx = 0.05 if key.startswith("slow") else 0.03
    v7_dx = 0.03 if args.quick else 0.02
    report = {"date": datetime.datetime.utcnow().strftime("%Y-%m-%dT%H:%M:%SZ"), "cpu_model": cpu_model(),
              "cpus": os.cpu_count(), "quick": args.quick}

    keep = {k for k in args.keep.split(",") if k} | ({"v7_seepage", "v10_seepage"} if args.keep_seepage else set())
    if keep - set(KEEPABLE):
        ap.error(f"--keep: unknown section in {args.keep!r} ({', '.join(KEEPABLE)})")
    kept = None
    if keep:
        with open(os.path.join(OUT, "report.json")) as f:
            kept = json.load(f)
        if kept["quick"] != args.quick:
            ap.error("--keep: the committed report.json is not of the same --quick kind")
        # The day each kept section ran: from the report it was kept in, if it was kept there too.
        report["kept"] = {k: kept_date(kept, k) for k in sorted(keep)}
    v7_rows = kept["v7"]["rows"] if "v7" in keep else v7_sweep.run(args.solver, args.work, v7_dx, args.reuse)
    v7a_rows = kept["v7_seepage"]["rows"] if "v7_seepage" in keep else v7_sweep.run(args.solver, args.work, v7_dx,
                                                                                    args.reuse, seepage=True)
    v7_sweep.plot([(v7_rows, "interface coupling (B)"), (v7a_rows, "seepage coupling (A)")],
                  os.path.join(OUT, "v7_sweep.png"), f"V7 sweep, Δx = {v7_dx} m")
    report["v7"] = {"rows": v7_rows, "trend_slope": v7_sweep.trend_slope(v7_rows)}
    report["v7_seepage"] = {"rows": v7a_rows, "trend_slope": v7_sweep.trend_slope(v7a_rows),
                            "material": v7_sweep.SEEPAGE}

    kept_v10 = {k: rows for k, rows in kept["v10"].items() if k.endswith("_seepage")} if "v10_seepage" in keep else {}
    ran = v10_dilatancy.run(args.solver, args.work, args.reuse,
                            cases=[k for k in v10_dilatancy.CASES if k not in kept_v10])
    v10 = {k: kept_v10[k] if k in kept_v10 else ran[k] for k in v10_dilatancy.CASES}
    for key, rows in v10.items():
        v10_dilatancy.plot(key, rows, os.path.join(OUT, f"v10_{key}.png"))
    report["v10"] = v10

    base = {key: next(r for r in rows if r["psi_deg"] == 0.0 and "failed" not in r) for key, rows in v10.items()}
    report["interface_separation"] = has_separation(base["slow"]["result_file"])
    report["interface_drainage"] = has_drainage(base["slow"]["result_file"])
    figs.snapshot_panels(base["slow"]["result_file"], [0.0, 0.4, 0.8, 2.0], os.path.join(OUT, "v8_snapshots.png"),
                         "V8 slow submerged slide (ψ = 0)", xlim=(0.0, 4.0), ylim=(0.0, 2.0))
    figs.gauge_traces(base["slow"]["result_file"], v10_dilatancy.CASES["slow"].gauges,
                      os.path.join(OUT, "v8_gauges.png"), "V8 slow submerged slide: free surface at the gauges")
    figs.snapshot_panels(base["fast"]["result_file"], [0.0, 0.2, 0.4, 0.8, 1.6], os.path.join(OUT, "v9_snapshots.png"),
                         "V9 fast subaerial slide (ψ = 0)", xlim=(0.0, 6.0), ylim=(0.0, 1.4))
    figs.gauge_traces(base["fast"]["result_file"], ["g1", "g2", "g3", "g4"], os.path.join(OUT, "v9_gauges.png"),
                      "V9 fast subaerial slide: free surface at the gauges")

    report["slide_models"] = slide_models(args.solver, args.work, args.reuse, base["fast"])
    figs.slide_comparison(report["slide_models"], os.path.join(OUT, "slide_models.png"))

    report["hard_cases"] = (kept["hard_cases"] if "hard_cases" in keep
                            else hard_cases(args.solver, args.work, 0.03 if args.quick else 0.02, args.reuse))
    if args.fine:
        fine_runs(args.solver, args.work, args.reuse)
    fine_path = os.path.join(OUT, "fine_runs.json")
    report["fine"] = json.load(open(fine_path)) if os.path.exists(fine_path) else []
    if fine_couplings:
        fine_v7(args.solver, args.work, args.reuse, fine_couplings)
    fine_v7_path = os.path.join(OUT, "fine_v7.json")
    report["v7_fine"] = json.load(open(fine_v7_path)) if os.path.exists(fine_v7_path) else {}
    if report["v7_fine"]:
        v7_sweep.plot([(f["rows"], f"{c} coupling, Δx = {f['rows'][0]['dx']} m") for c, f in report["v7_fine"].items()]
                      + [(v7a_rows, f"seepage coupling, Δx = {v7_dx} m")],
                      os.path.join(OUT, "v7_sweep_fine.png"), "V7 sweep: fine against coarse")
    points = speed_error_points(v7_rows, v7a_rows, report["v7_fine"])
    figs.speed_vs_error(points, os.path.join(OUT, "speed_vs_error.png"))
    report["speed_vs_error"] = points
    report["water"] = water_cases()

    with open(os.path.join(OUT, "README.md"), "w") as f:
        f.write(report_text.markdown(report))
    for rows in [report["v7"]["rows"], report["v7_seepage"]["rows"], *report["v10"].values(), report["hard_cases"],
                 report["slide_models"]]:
        for r in rows:
            r.pop("result_file", None)
    with open(os.path.join(OUT, "report.json"), "w") as f:
        json.dump(report, f, indent=1)
    print(f"report in {os.path.relpath(OUT, ROOT)}/")


if __name__ == "__main__":
    main()
