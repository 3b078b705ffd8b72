#!/usr/bin/python3
"""V11: the dam break of Lobovský et al. (2014), H = 300 mm, against their measurements.

Runs scenes/dam_break_lobovsky.yaml at H/dx = 30, 60 and 120 (2 threads) and scores, in
t* = t·sqrt(g/H) and p* = p/(ρgH):
  * the surge front's mean speed for t* > 1 (from t* = 1 to its arrival at the wall) against
    the 1.56·sqrt(gH) that shared/validation/CASES.md gives for the paper;
  * at each sensor (3, 15, 30, 80 mm): the impact (p* first above 0.1), the first peak through
    a moving mean over 0.05 in t* (the percentiles of the repeats are smooth where single runs
    ring), the plateau's mean over t* = 3.5-5.5, against the digitised curve;
  * at 15 mm, where the 2.5-97.5 % band of the repeats exists: the impact inside the band's
    rise (the times its 97.5 % and 2.5 % curves pass 0.1), the first peak inside the band's
    range of peaks, and the share of the plateau's samples inside the band.
Data and provenance: tests/data/LOBOVSKY_2014.md. Writes bench/results/v11_lobovsky.{json,md,png}.

  bash bench/run.sh v11 [--quick]      # --quick: H/dx = 30 only, printed, the results left alone
"""
import json
import os

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bench_results import RESULTS, ROOT, fmt, prev_value, run_solver, start  # noqa: E402

SCENE = "scenes/dam_break_lobovsky.yaml"
H, L, G = 0.3, 1.61, 9.81
SENSORS = ["s3mm", "s15mm", "s30mm", "s80mm"]
PLATEAU = (3.5, 5.5)
FRONT_SPEED = 1.56  # sqrt(gH), CASES.md V11
BAND = "s15mm"


def reference(sensor):
    """The digitised data of one sensor: {column: array}, t_star first."""
    path = os.path.join(ROOT, "tests", "data", f"lobovsky_2014_h300_pressure_{sensor}.csv")
    with open(path) as f:
        rows = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    names = rows[0].split(",")
    data = np.array([[float(v) for v in r.split(",")] for r in rows[1:]])
    return {n: data[:, i] for i, n in enumerate(names)}


def smoothed(t, p, width=0.05):
    n = max(1, int(round(width / (t[1] - t[0]))))
    return np.convolve(p, np.ones(n) / n, "same")


def first_above(t, p, level=0.1):
    above = np.nonzero(p > level)[0]
    return float(t[above[0]]) if len(above) else None


def sensor_metrics(t, p, ref):
    """Impact, first peak (smoothed) and plateau of the model and of the reference curve."""
    curve = ref.get("p50", ref.get("p_star"))
    rt = ref["t_star"]
    sm = smoothed(t, p)
    early = (t > 2.0) & (t < 3.2)
    plateau = (t >= PLATEAU[0]) & (t <= PLATEAU[1])
    ref_plateau = (rt >= PLATEAU[0]) & (rt <= PLATEAU[1])
    ref_early = rt < 3.2
    m = {"impact": first_above(t, p), "first_peak": float(sm[early].max()),
         "first_peak_time": float(t[early][np.argmax(sm[early])]), "plateau": float(p[plateau].mean()),
         "ref_impact": first_above(rt, curve), "ref_first_peak": float(curve[ref_early].max()),
         "ref_first_peak_time": float(rt[ref_early][np.argmax(curve[ref_early])]),
         "ref_plateau": float(curve[ref_plateau].mean())}
    if "p2_5" in ref:
        lo, hi = ref["p2_5"], ref["p97_5"]
        m["band_rise"] = [first_above(rt, hi), first_above(rt, lo)]
        m["band_peaks"] = [float(lo[ref_early].max()), float(hi[ref_early].max())]
        m["band_plateau"] = [float(lo[ref_plateau].mean()), float(hi[ref_plateau].mean())]
        inside = (p[plateau] >= np.interp(t[plateau], rt, lo)) & (p[plateau] <= np.interp(t[plateau], rt, hi))
        m["plateau_inside_band"] = float(inside.mean())
    return m


def front_speed(t, x, dx):
    """The front's mean speed from t* = 1 to its arrival at the wall, in sqrt(gH)."""
    arrived = np.nonzero(x >= L - dx)[0]
    if not len(arrived):
        return None
    t_wall = t[arrived[0]]
    return float((x[arrived[0]] - np.interp(1.0, t, x)) / H / (t_wall - 1.0))


def score(result_file, dx):
    scale_t, scale_p = np.sqrt(G / H), 1000.0 * G * H
    out = {"sensors": {}, "series": {}}
    with h5py.File(result_file, "r") as f:
        for s in SENSORS:
            t = f[f"probes/{s}/t"][:] * scale_t
            p = f[f"probes/{s}/value"][:] / scale_p
            out["sensors"][s] = sensor_metrics(t, p, reference(s))
            out["series"][s] = (t, p)
        t = f["probes/front/t"][:] * scale_t
        out["front_speed"] = front_speed(t, f["probes/front/value"][:], dx)
    return out


def markdown(report, previous):
    lines = [f"# V11: Lobovský et al. (2014) dam break, H = 300 mm ({report['date']})", "",
             "Produced by `bash bench/run.sh v11` (bench/v11_lobovsky.py): `scenes/dam_break_lobovsky.yaml`, "
             "2 threads, point sensors on the right wall. t* = t·sqrt(g/H), p* = p/(ρgH). Impact: p* first above "
             "0.1; first peak: through a moving mean over 0.05 in t*; plateau: mean over t* = 3.5–5.5. Reference: "
             "the 15 mm band's median (AQUAgpusph) and PySPH's digitised curves at 3, 30, 80 mm "
             "(tests/data/LOBOVSKY_2014.md). Previous figures in brackets.", "",
             "| H/dx | particles | wall (s) | front speed (target 1.56 ± 5 %) | 15 mm impact | 15 mm first peak | "
             "15 mm plateau | plateau samples inside the band |", "|---|---|---|---|---|---|---|---|"]
    for i, r in enumerate(report["runs"]):
        b = r["sensors"][BAND]
        lines.append(f"| {r['h_over_dx']} | {r['particles']} | {r['wall_seconds']:.0f} | "
                     f"{fmt(r['front_speed'], 1, 2)} [{fmt(prev_value(previous, 'runs', i, 'front_speed'), 1, 2)}] | "
                     f"{b['impact']:.3f} (band {b['band_rise'][0]:.3f}–{b['band_rise'][1]:.3f}) | "
                     f"{b['first_peak']:.2f} (band {b['band_peaks'][0]:.2f}–{b['band_peaks'][1]:.2f}) | "
                     f"{b['plateau']:.3f} (band {b['band_plateau'][0]:.3f}–{b['band_plateau'][1]:.3f}) | "
                     f"{100 * b['plateau_inside_band']:.0f} % |")
    lines += ["", "Every sensor against its digitised curve (model / measured):", "",
              "| H/dx | sensor | impact | first peak | peak time | plateau |", "|---|---|---|---|---|---|"]
    for r in report["runs"]:
        for s in SENSORS:
            m = r["sensors"][s]
            lines.append(f"| {r['h_over_dx']} | {s[1:]} | {fmt(m['impact'], 1, 3)} / {fmt(m['ref_impact'], 1, 3)} | "
                         f"{m['first_peak']:.2f} / {m['ref_first_peak']:.2f} | {m['first_peak_time']:.2f} / "
                         f"{m['ref_first_peak_time']:.2f} | {m['plateau']:.3f} / {m['ref_plateau']:.3f} |")
    return lines


def plot(series, path):
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for ax, s in zip(axes.flat, SENSORS):
        ref = reference(s)
        if "p2_5" in ref:
            ax.fill_between(ref["t_star"], ref["p2_5"], ref["p97_5"], color="0.8", label="2.5–97.5 % of the repeats")
            ax.plot(ref["t_star"], ref["p50"], "k.", ms=2, label="median")
        else:
            ax.plot(ref["t_star"], ref["p_star"], "k.-", ms=3, lw=0.8, label="measured (digitised)")
        for ratio, data in series:
            t, p = data[s]
            ax.plot(t, smoothed(t, p), lw=0.9, label=f"model H/dx = {ratio} (moving mean 0.05)")
        ax.set_title(f"sensor {s[1:]}")
        ax.set_xlim(2.0, 7.15)
        ax.set_ylim(-0.2, 3.5)
        ax.set_ylabel("p/(ρgH)")
    for ax in axes[1]:
        ax.set_xlabel("t·sqrt(g/H)")
    axes[0, 0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    args, previous, work, report = start("v11_lobovsky.json")
    rows, series = [], []
    for ratio in ([30] if args.quick else [30, 60, 120]):
        dx = H / ratio
        s = run_solver(args.solver, SCENE, [f"resolution.dx={dx!r}", "run.output_interval=0"], 2, work,
                       f"v11_{ratio}")
        m = score(s["result_file"], dx)
        series.append((ratio, m.pop("series")))
        rows.append({"h_over_dx": ratio, "dx": dx, "particles": s["particles"]["total"],
                     "wall_seconds": s["wall_seconds"], **m})
        b = m["sensors"][BAND]
        print(f"V11 H/dx={ratio}: front {fmt(m['front_speed'], 1, 2)} sqrt(gH) (target {FRONT_SPEED}), 15 mm impact "
              f"{b['impact']:.3f}, peak {b['first_peak']:.2f}, plateau {b['plateau']:.3f} "
              f"({100 * b['plateau_inside_band']:.0f} % inside the band) ({s['wall_seconds']:.0f} s)", flush=True)
    report["runs"] = rows
    lines = markdown(report, previous)
    print("\n".join(lines))
    if args.quick:
        return  # a smoke check of the bench: the committed results stay
    with open(os.path.join(RESULTS, "v11_lobovsky.json"), "w") as f:
        json.dump(report, f, indent=2)
    with open(os.path.join(RESULTS, "v11_lobovsky.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    plot(series, os.path.join(RESULTS, "v11_lobovsky.png"))


if __name__ == "__main__":
    main()
