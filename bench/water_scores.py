"""The water cases scored against their restated targets (shared/validation/CASES.md: V2, V3, V11),
from the water benchmarks' committed results (bench/results/), for the validation report.

  V2  Martin & Moyce's surge front, run 0.175 later in T (the release delay the comparison
      literature applies): mean error <= 3.5 %, max <= 8 % at 2a/dx >= 50 (v2_long_record.json,
      `bash bench/run.sh v2-long`); as it stands, reported.
  V3  Buchner's dam break: impact within 0.1 (water_bench.json, `bash bench/run.sh water`); the
      plateau at the sensor's centre within 5 % of the converged peer simulation (De Courcy et al.
      2024, water_peers.json, `bash bench/run.sh peers`); against the measurement, reported.
  V11 Lobovský et al. (2014): front speed within 5 % of 1.56 sqrt(gH); at 15 mm the plateau inside
      the band of the repeats, the first peak's time inside the band's rise and its height inside
      the band's range (v11_lobovsky.json, `bash bench/run.sh v11`).
Each row: case, measure, model, target, met (True, False, or None where only reported), source.
"""
import json
import os

from bench_results import RESULTS


def _load(name):
    path = os.path.join(RESULTS, name)
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def _row(case, measure, model, target, met, source):
    return {"case": case, "measure": measure, "model": model, "target": target, "met": met, "source": source}


def _v2(rows):
    d = _load("v2_long_record.json")
    if not d:
        return
    table = next(r for r in d["references"] if r["reference"].startswith("table"))
    shifts = {round(s["shift"], 3): s for s in table["by_shift"]}
    late, now = shifts[0.175], shifts[0.0]
    res = f"2a/Δx = {d['two_a_over_dx']:.0f}"
    src = "bench/results/v2_long_record.md"
    rows.append(_row("V2", f"front, run 0.175 later in T: mean error ({res})", f"{100 * late['mean']:.1f} %",
                     "≤ 3.5 %", late["mean"] <= 0.035 and d["two_a_over_dx"] >= 50, src))
    rows.append(_row("V2", f"front, run 0.175 later in T: largest error ({res})", f"{100 * late['max']:.1f} %",
                     "≤ 8 %", late["max"] <= 0.08 and d["two_a_over_dx"] >= 50, src))
    rows.append(_row("V2", f"front as it stands: mean / largest error ({res})",
                     f"{100 * now['mean']:.1f} % / {100 * now['max']:.1f} %", "reported", None, src))


def _v3(rows):
    bench, peers = _load("water_bench.json"), _load("water_peers.json")
    for r in (bench or {}).get("buchner", []):
        rows.append(_row("V3", f"impact at P1, H/Δx = {r['h_over_dx']}", f"{r['P1']['impact']:.2f}",
                         "2.45 ± 0.1", abs(r["P1"]["impact"] - 2.45) <= 0.1, "bench/results/water_bench.md"))
    for r in (peers or {}).get("runs", []):
        err = r["plateau"] / r["plateau_peer"] - 1.0
        rows.append(_row("V3", f"plateau at 0.16 m against De Courcy et al. (2024), H/Δx = {r['h_over_dx']}",
                         f"{r['plateau']:.3f} ({100 * err:+.1f} %)", f"{r['plateau_peer']:.3f} ± 5 %",
                         abs(err) <= 0.05, "bench/results/water_peers.md"))
        exp = r["plateau"] / r["plateau_experiment"] - 1.0
        rows.append(_row("V3", f"plateau at 0.16 m against Buchner's measurement, H/Δx = {r['h_over_dx']}",
                         f"{r['plateau']:.3f} ({100 * exp:+.1f} %)", f"{r['plateau_experiment']:.3f}, reported",
                         None, "bench/results/water_peers.md"))


def _v11(rows):
    d = _load("v11_lobovsky.json")
    src = "bench/results/v11_lobovsky.md"
    for r in (d or {}).get("runs", []):
        res = f"H/Δx = {r['h_over_dx']}"
        if r["front_speed"] is not None:
            rows.append(_row("V11", f"front speed for t·sqrt(g/H) > 1, {res}", f"{r['front_speed']:.2f} sqrt(gH)",
                             "1.56 ± 5 %", abs(r["front_speed"] / 1.56 - 1.0) <= 0.05, src))
        b = r["sensors"]["s15mm"]
        lo, hi = b["band_plateau"]
        rows.append(_row("V11", f"plateau at 15 mm (t* = 3.5–5.5), {res}",
                         f"{b['plateau']:.3f} ({100 * b['plateau_inside_band']:.0f} % of samples in the band)",
                         f"band {lo:.3f}–{hi:.3f}", lo <= b["plateau"] <= hi, src))
        rise = b["band_rise"]
        rows.append(_row("V11", f"impact at 15 mm, {res}", f"{b['impact']:.3f}", f"band's rise {rise[0]:.3f}–{rise[1]:.3f}",
                         rise[0] <= b["impact"] <= rise[1], src))
        peaks = b["band_peaks"]
        rows.append(_row("V11", f"first peak at 15 mm (moving mean 0.05), {res}", f"{b['first_peak']:.2f}",
                         f"band's peaks {peaks[0]:.2f}–{peaks[1]:.2f}", peaks[0] <= b["first_peak"] <= peaks[1], src))
        for s in ("s3mm", "s30mm", "s80mm"):
            m = r["sensors"][s]
            rows.append(_row("V11", f"plateau at {s[1:]}, {res}", f"{m['plateau']:.3f}",
                             f"{m['ref_plateau']:.3f} (one digitised curve), reported", None, src))


def gather():
    """Every row that the committed benchmark results allow (a benchmark not yet run adds none)."""
    rows = []
    _v2(rows)
    _v3(rows)
    _v11(rows)
    return rows
