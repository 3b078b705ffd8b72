"""The validation report's Markdown, from the numbers validation_report.py gathered."""
import json
import os

import v7_sweep
import v10_dilatancy
from bench_results import ROOT
from v10_dilatancy import FORMS, psi_label


def _pct(x):
    return f"{100 * x:+.0f} %"


def _cut(r):
    """A mark on an a_M whose run ended before a crest at a far gauge had passed."""
    return "†" if r.get("crest_cut_off_at") else ""


def _cut_note(rows):
    cut = [f"{r['run']} ({', '.join(r['crest_cut_off_at'])})" for r in rows if r.get("crest_cut_off_at")]
    if not cut:
        return []
    return [f"† The run ended at t = {v7_sweep.END} s before a crest above half its a_M had passed a far gauge: "
            f"{'; '.join(cut)}. A longer run could only raise that a_M.", ""]


def _v7(v7):
    rows = v7["rows"]
    within = sum(abs(r["a_m_error"]) <= 0.3 for r in rows)
    out = [
        "## V7: Heller & Hager sweep", "",
        f"Eight slides down the 45° ramp of `scenes/fast_slide_subaerial.yaml`, Δx = {rows[0]['dx']} m, to "
        f"t = {v7_sweep.END} s, varying one thing at a time about the base case. a_M is the largest crest at g2–g4 "
        "(x/h ≈ 7–13 past the shoreline; g1 stands in the splash). The formula's V_s is Heller & Hager's: "
        "the centroid's speed on reaching the still-water level, from the drop height with the bed's 24° "
        "friction. \"Front V\" is the speed the simulated slide has when its front meets the water, and the "
        "last column the error if that speed is used in P instead. Target: each run within ±30 % (the "
        "formula's published scatter), and a_M rising with P.", "",
        "| run | launch (m/s) | s (m) | length (m) | h (m) | V_s (m/s) | front V (m/s) | F | S | M | P | "
        "a_M (m) | formula (m) | error | error with front V |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        flag = f" (outside: {', '.join(r['outside_validity'])})" if r["outside_validity"] else ""
        out.append(f"| {r['run']}{flag} | {r['launch']} | {r['thickness']} | {r['length']} | {r['depth']} | "
                   f"{r['impact_speed']:.2f} | {r['front_contact_speed']:.2f} | {r['F']:.2f} | {r['S']:.2f} | "
                   f"{r['M']:.2f} | {r['P']:.2f} | {r['a_m']:.3f}{_cut(r)} | {r['a_m_formula']:.3f} | "
                   f"{_pct(r['a_m_error'])} | {_pct(r['a_m_error_front_contact'])} |")
    out += [""] + _cut_note(rows)
    out += [f"Within ±30 %: {within} of {len(rows)}. The slope of log(a_M/h) against log P over the sweep is "
            f"{v7['trend_slope']:.2f} (the formula's is 0.80).", "", "![V7 sweep](v7_sweep.png)", ""]
    return out


def _v7_seepage(v7, v7a):
    rows, by_run = v7a["rows"], {r["run"]: r for r in v7["rows"]}
    within = sum(abs(r["a_m_error"]) <= 0.3 for r in rows)
    m = v7a["material"]
    out = ["### The same sweep under the seepage coupling (A)", "",
           "The granulate as Fritz's PP-BaSO4, permeable: `numerics.coupling: SEEPAGE`, porosity "
           f"{m['porosity']}, grain diameter {1000 * m['grain_diameter']:.0f} mm (Ergun's drag); everything else as "
           "above. Water flows into the slide's pores instead of being pushed by an impermeable piston.", "",
           "| run | P | a_M interface (m) | error | a_M seepage (m) | error | raw a_M seepage (m) |",
           "|---|---|---|---|---|---|---|"]
    for r in rows:
        b = by_run[r["run"]]
        out.append(f"| {r['run']} | {r['P']:.2f} | {b['a_m']:.3f}{_cut(b)} | {_pct(b['a_m_error'])} | "
                   f"{r['a_m']:.3f}{_cut(r)} | {_pct(r['a_m_error'])} | {r['a_m_raw']:.3f} |")
    out += [""] + _cut_note(rows)
    out += [f"Within ±30 %: {within} of {len(rows)} (interface: "
            f"{sum(abs(r['a_m_error']) <= 0.3 for r in v7['rows'])}). Log–log slope {v7a['trend_slope']:.2f}. "
            "Mean error over the sweep: "
            f"{_pct(sum(r['a_m_error'] for r in v7['rows']) / len(v7['rows']))} interface, "
            f"{_pct(sum(r['a_m_error'] for r in rows) / len(rows))} seepage.", ""]
    out += _v7_spread()
    return out


def _v7_fine(fine, v7, v7a):
    """The sweep at fine resolution beside the coarse runs of the same coupling."""
    if not fine:
        return ["### The sweep at Δx = 1 cm", "", "Not run yet: `bash bench/run.sh report --fine-v7 seepage,interface`.",
                ""]
    coarse = {"interface": {r["run"]: r for r in v7["rows"]}, "seepage": {r["run"]: r for r in v7a["rows"]}}
    couplings = list(fine)
    first = fine[couplings[0]]["rows"]
    out = ["### The sweep at Δx = 1 cm", "",
           f"The same eight slides at Δx = {first[0]['dx']} m (30 particles over the depth, 15 over the base slide's "
           "thickness), run by `bash bench/run.sh report --fine-v7 " + ",".join(couplings) + "` (kept in "
           "`fine_v7.json` with the day they ran), beside the coarse runs above.", "",
           "| run | P | formula (m) | " + " | ".join(f"{c} Δx {coarse[c][first[0]['run']]['dx']} m | {c} Δx "
                                                  f"{first[0]['dx']} m" for c in couplings) + " |",
           "|---|---|---|" + "---|---|" * len(couplings)]
    for r in first:
        cells = []
        for c in couplings:
            fr = next(x for x in fine[c]["rows"] if x["run"] == r["run"])
            cr = coarse[c][r["run"]]
            cells.append(f"{cr['a_m']:.3f}{_cut(cr)} ({_pct(cr['a_m_error'])}) | "
                         f"{fr['a_m']:.3f}{_cut(fr)} ({_pct(fr['a_m_error'])})")
        out.append(f"| {r['run']} | {r['P']:.2f} | {r['a_m_formula']:.3f} | " + " | ".join(cells) + " |")
    out.append("")
    for c in couplings:
        out += _cut_note([dict(r, run=f"{r['run']} at Δx {r['dx']} m") for r in fine[c]["rows"]])
    for c in couplings:
        rows = fine[c]["rows"]
        within = sum(abs(r["a_m_error"]) <= 0.3 for r in rows)
        mean = sum(r["a_m_error"] for r in rows) / len(rows)
        mean_coarse = sum(r["a_m_error"] for r in coarse[c].values()) / len(coarse[c])
        rate = sum(r["particle_steps_per_second"] for r in rows) / len(rows)
        without = ", without the interface separation: run before it became the default" \
            if c == "interface" and not fine[c].get("separation", False) else ""
        out.append(f"- {c} coupling at Δx = {rows[0]['dx']} m (run {fine[c]['date']}{without}): within ±30 %: {within} of "
                   f"{len(rows)}; mean error {_pct(mean)} (coarse {_pct(mean_coarse)}); errors "
                   f"{_pct(min(r['a_m_error'] for r in rows))} to {_pct(max(r['a_m_error'] for r in rows))}; "
                   f"log–log slope {fine[c]['trend_slope']:.2f}; {sum(r['wall_seconds'] for r in rows) / 60:.0f} "
                   f"minutes for the eight runs, {rate / 1e6:.2f} M particle-steps/s on average.")
    return out + ["", "![V7 sweep, fine against coarse](v7_sweep_fine.png)", ""]


def _v7_spread():
    """The chance in one run's a_M, from bench/v7_spread.py's results where they exist."""
    lines = []
    for tag, coupling in (("", "interface"), ("_seepage", "seepage")):
        path = os.path.join(ROOT, "bench", "results", f"v7_spread_base{tag}.json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            s = json.load(f)
        lines.append(f"- {coupling} coupling, base slide, launch nudged by 0–{len(s['rows']) - 1} µm/s "
                     f"({len(s['rows'])} runs, Δx = {s['dx']} m): a_M {s['mean']:.3f} m on average "
                     f"({_pct(s['mean'] / s['formula'] - 1)}), standard deviation {s['std']:.3f} m "
                     f"({100 * s['std'] / s['mean']:.0f} %), range {s['min']:.3f}–{s['max']:.3f} m.")
    if not lines:
        return []
    return ["How much of one run's error is chance (`bench/v7_spread.py`): the largest crest comes from a "
            "breaking wave, and the same slide launched a few micrometres per second faster or slower gives",
            ""] + lines + [""]


def _v10(v10):
    out = ["## V10: dilatancy study", "",
           "Both paper cases at ψ = 0, φ/3, φ/2 and φ under both plastic-potential forms (docs/physics.md §1.3); "
           "ψ = 0 is one run for both. Run-out: the travel of the slide's leading edge on its bed, the third "
           "particle from the front among the soil within 3Δx of the bed (measured vertically), so that grains "
           "riding the wave or thrown into the air do not count, nor one or two strays on the bed (since "
           "2026-12-24; before, the third particle of all the soil). Deposit: the thickest column of soil above the bed at the end (2Δx "
           "columns). ε_v: the soil's mean volumetric strain ln(ρ₀/ρ) at the end, positive for dilation; the "
           "continuity density also falls wherever grains move apart, so a slide that spreads into a thin "
           "sheet or throws grains shows some at ψ = 0 too: compare the rows with each other, not with zero. "
           "The paper's finding to reproduce: the associated rule (ψ = φ) dilates unphysically. Each case "
           "is run under both couplings (docs/physics.md §1.4: the interface coupling's impermeable slide, the seepage "
           "coupling's permeable skeleton with water particles in its pores). A run the solver stopped shows "
           "the guard's diagnostic in its row instead of numbers.", ""]
    for key, rows in v10.items():
        case = v10_dilatancy.CASES[key]
        coupling = ("seepage coupling: " + ", ".join(f"{k} {v}" for k, v in case.seepage.items())
                    if case.seepage else "interface coupling")
        out += [f"### {key.split('_')[0]} slide, {coupling} (`{case.scene_path}`, φ = {case.friction_deg}°, "
                f"Δx = {rows[0]['dx']} m, to t = {case.end_time} s)", "",
                "| ψ | form | run-out (m) | deposit (m) | max crest (m) | min trough (m) | ε_v |",
                "|---|---|---|---|---|---|---|"]
        for r in rows:
            label = f"{psi_label(r['psi_deg'], case.friction_deg)} ({r['psi_deg']:.1f}°)"
            form = "both" if r["psi_deg"] == 0 else FORMS[r["form"]]
            if "failed" in r:
                out.append(f"| {label} | {form} | failed: {r['failed']} | | | | |")
                continue
            out.append(f"| {label} | {form} | {r['runout']:.3f} | {r['deposit_thickness']:.3f} | "
                       f"{r['max_crest']:.3f} | {r['min_trough']:.3f} | {100 * r['volumetric_strain']:+.1f} % |")
        out += ["", f"![V10 {key}](v10_{key}.png)", ""]
    return out


def _slide_models(rows):
    out = ["## Slide models compared: Drucker–Prager, Bingham, rigid block", "",
           "The fast slide (V9) with its granulate as an elasto-plastic Drucker–Prager soil, as a regularised "
           "Bingham fluid (`slides[].bingham`), whose yield stress is the granulate's Coulomb strength at the "
           "slide's mid-depth on the ramp, ρ g (s/2) cos 45° tan 43° ≈ 800 Pa, and as a rigid block of the same "
           "shape and density sliding freely (`slides[].rigid.free_sliding`) on the same 24° bed. The block "
           "translates without rotating, so it meets the channel floor in a plastic impact at the ramp's toe "
           "and slides on along it. Same measures as V10.", "",
           "| model | status | run-out (m) | deposit (m) | max crest (m) | ε_v |", "|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['model']} | {r['status']} | {r['runout']:.3f} | {r['deposit_thickness']:.3f} | "
                   f"{r['max_crest']:.3f} | {100 * r['volumetric_strain']:+.1f} % |")
    return out + ["", "![Slide models compared](slide_models.png)", ""]


def _hard(rows):
    out = ["## Hard cases H1 and H5", "",
           "H1: the fast slide launched at 7 m/s (it meets the water at about 8 m/s). H5: 6 cm of water (3Δx) over "
           "a heap weakened to φ = 10° that slumps. Inside: water particles more than Δx inside the slide "
           "(soil share of the kernel sum above 0.9, in a full neighbourhood) at the end (target 0). "
           "Drained: trades of trapped water out of the slide over the run (`numerics.interface_drainage`). "
           "Energy: the largest total energy over the initial (bounded: ≤ 1).", "",
           "| case | Δx (m) | status | water particles | lost over a wall | inside | drained | max front speed (m/s) | "
           "E_max/E_0 |", "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['case']} | {r['dx']} | {r['status']} | {r['water']} | {r['lost']} | {r['water_inside']} | "
                   f"{r.get('water_drained', '—')} | {r['max_front_speed']:.2f} | {r['energy_max_over_initial']:.3f} |")
    return out + [""]


def _fine(rows):
    if not rows:
        return ["## Fine resolution", "", "Not run yet: `bash bench/run.sh report --fine`.", ""]
    out = ["## Fine resolution", "",
           "Both paper cases as bundled (Δx = 1 cm) to their end times, and H1 at the same Δx, run by "
           "`bash bench/run.sh report --fine` (kept in `fine_runs.json` with the day they ran). Lost: particles "
           "thrown over a wall's top. Inside: water particles more than Δx inside the slide at the end. Drained: "
           "trades of trapped water out of the slide over the run. Energy: the "
           "largest total energy over the initial (bounded: ≤ 1). a_M as in V7 (the fast slide only).", "",
           "| case | Δx (m) | end (s) | status | particles | lost | steps | M particle-steps/s | a_M (m) | inside | "
           "drained | E_max/E_0 | run on |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        a_m = f"{r['a_m']:.3f}" if "a_m" in r else "—"
        energy = f"{r['energy_max_over_initial']:.3f}" if "energy_max_over_initial" in r else "—"
        out.append(f"| {r['case']} | {r['dx']} | {r['end_time']} | {r['status']} | {r['particles']} | "
                   f"{r.get('lost', '—')} | {r['steps']} | {r['particle_steps_per_second'] / 1e6:.2f} | {a_m} | "
                   f"{r['water_inside']} | {r.get('water_drained', '—')} | {energy} | {r['date']} |")
    return out + [""]


def _drained_total(report):
    """How many trades of trapped water the interface runs of V7 and V10 made, per table."""
    parts = [f"V7 {sum(r.get('water_drained', 0) for r in report['v7']['rows'])}"]
    for key, rows in report["v10"].items():
        if not key.endswith("_seepage"):
            parts.append(f"V10 {key} {sum(r.get('water_drained', 0) for r in rows)}")
    return ", ".join(parts)


def _water(rows):
    out = ["## Water cases against their restated targets (V2, V3, V11)", "",
           "From the water benchmarks' committed results (`bash bench/run.sh v2-long`, `water`, `peers`, `v11`; "
           "bench/water_scores.py states each target). V2 is scored run 0.175 later in T, the release delay the "
           "comparison literature applies; V3's plateau against the converged peer simulation, the measurement "
           "beside it; V11 against Lobovský et al.'s (2014) repeats (tests/data/LOBOVSKY_2014.md; where its "
           "front-speed and plateau targets ask more than the experiment's own record and a converged 2D "
           "peer support: docs/notes/v11_lobovsky.md).", ""]
    if not rows:
        return out + ["No water benchmark results yet.", ""]
    out += ["| case | measure | model | target | met |", "|---|---|---|---|---|"]
    verdict = {True: "yes", False: "**no**", None: "—"}
    for r in rows:
        out.append(f"| {r['case']} | {r['measure']} | {r['model']} | {r['target']} | {verdict[r['met']]} |")
    if any(r["case"] == "V11" for r in rows):
        out += ["", "![V11 wall pressure](v11_lobovsky.png)"]
    return out + [""]


def markdown(report):
    quick = " (quick: coarser runs, not the report's figures)" if report["quick"] else ""
    lines = [
        "# Validation report", "",
        f"Regenerated by `bash bench/run.sh report` on {report['date']}{quick}; {report['cpus']} CPUs "
        f"({report['cpu_model']}), runs with 2 threads. Every figure here comes from that one command; the "
        "water, soil and coupled benchmark tables behind the speed-against-error figure are in "
        "`bench/results/` (`bash bench/run.sh`, `soil`, `coupled`). The numbers are also in `report.json`.", ""]
    if report.get("interface_separation"):
        drainage = (", and the drainage of water the slide has closed round (`numerics.interface_drainage`; "
                    "trades over each table's runs: " + _drained_total(report) + ")") if report.get("interface_drainage") else ""
        lines += ["The interface coupling (B) ran with its defaults: XSPH ε = 0.5 beside the slide and the gated "
                  "unlike-pair separation ε = 1 (`numerics.interface_separation`, docs/solver.md)" + drainage + ".", ""]
    else:
        lines += ["The interface coupling's V7, V10, slide-model and hard-case runs here predate its gated "
                  "unlike-pair separation default (2026-12-23): they ran without it (`numerics.interface_separation` "
                  "0). The fine runs' table says the day each of those ran.", ""]
    names = {"v7": "the interface coupling's V7 rows", "v7_seepage": "the seepage coupling's V7 rows",
             "v10_seepage": "the seepage coupling's V10 rows", "hard_cases": "the hard cases' rows"}
    for section, day in report.get("kept", {}).items():
        lines += [f"{names[section][0].upper() + names[section][1:]} are those of the report of {day} (`--keep "
                  f"{section}`: not rerun for this regeneration; docs/solver.md says what the changes since "
                  f"then do to them).", ""]
    lines += [
        "## The paper's cases: snapshots and gauges", "",
        "V8, the slow submerged sand slide (`scenes/slow_slide_submerged.yaml`, ψ = 0):", "",
        "![V8 snapshots](v8_snapshots.png)", "", "![V8 gauges](v8_gauges.png)", "",
        "V9, the fast subaerial granular slide (`scenes/fast_slide_subaerial.yaml`, ψ = 0):", "",
        "![V9 snapshots](v9_snapshots.png)", "", "![V9 gauges](v9_gauges.png)", ""]
    lines += _water(report.get("water", []))
    lines += _v7(report["v7"])
    lines += _v7_seepage(report["v7"], report["v7_seepage"])
    lines += _v7_fine(report.get("v7_fine", {}), report["v7"], report["v7_seepage"])
    lines += _v10(report["v10"])
    lines += _slide_models(report["slide_models"])
    lines += _hard(report["hard_cases"])
    lines += _fine(report["fine"])
    lines += ["## Speed against error", "",
              "Every benchmarked case: wall seconds per simulated second (2 threads) against its error: V2 the "
              "dam-break front's mean error against Martin & Moyce, V3 the wall-pressure plateau against Buchner, V4 the column run-out (outermost particle) and deposit edge (5 % of H0) against the Lube law, "
              "V9 and V7 a_M against Heller & Hager.", "", "![speed against error](speed_vs_error.png)", "",
              "| case | run | wall s per sim s | error |", "|---|---|---|---|"]
    for p in report["speed_vs_error"]:
        lines.append(f"| {p['case']} | {p['label']} | {p['wall_per_sim_s']:.1f} | {_pct(p['error'])} |")
    return "\n".join(lines) + "\n"
