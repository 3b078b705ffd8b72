"""V7: the Heller & Hager sweep. Eight slides into the 45-degree channel of
scenes/fast_slide_subaerial.yaml, varying the launch speed, the thickness, the length (so the mass)
and the water depth one at a time about the base case; each run's largest crest at g2-g4 (after a 25 ms running
median that drops splash crossing a gauge, heller_hager.max_crest; the raw maximum is kept too)
against the formula's a_M.

V_s in P is Heller & Hager's: the centroid's speed when it reaches the still-water level, from the
drop height with the bed's friction (their estimate, ignoring the water). The speed the simulated
slide has when its front meets the water (lower: the centroid is still up the ramp) is measured too,
with the a_M it gives, so the table shows how much the choice of V_s moves the comparison."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import heller_hager as hh  # noqa: E402
from bench_results import run_scene  # noqa: E402

END = 1.6
FINE_DX = 0.01  # the fine sweep (validation_report.py --fine-v7)
SNAPSHOT_INTERVAL = 0.02  # fine enough to catch the front meeting the water at 6 m/s within 12 cm
GAUGES = ["g2", "g3", "g4"]

SLIDES = [
    hh.Slide("base", launch=4.0, thickness=0.15, length=0.8),
    hh.Slide("slow", launch=2.0, thickness=0.15, length=0.8),
    hh.Slide("fast", launch=6.0, thickness=0.15, length=0.8),
    hh.Slide("thin", launch=4.0, thickness=0.10, length=0.8),
    hh.Slide("thick", launch=4.0, thickness=0.20, length=0.8),
    hh.Slide("short", launch=4.0, thickness=0.15, length=0.5),
    hh.Slide("long", launch=4.0, thickness=0.15, length=1.2),
    hh.Slide("deep", launch=4.0, thickness=0.15, length=0.8, depth=0.45),
]


# The seepage coupling's granulate: Fritz (2002)'s PP-BaSO4, grains d = 4 mm of 2.64 t/m3 at a
# bulk density of 1.62 t/m3, so n = 1 - 1.62/2.64 = 0.39; Ergun's drag from d.
SEEPAGE = {"porosity": 0.39, "grain_diameter": 0.004}


def seepage_scene(scene):
    scene.setdefault("numerics", {})["coupling"] = "COUPLING_SEEPAGE"
    scene["slides"][0]["drucker_prager"].update(SEEPAGE)
    return scene


def run(solver, workdir, dx, reuse=False, slides=SLIDES, threads=2, seepage=False):
    """The sweep under the interface coupling (B), or with seepage=True under the seepage coupling (A)."""
    rows = []
    for slide in slides:
        scene = slide.scene(dx, END, SNAPSHOT_INTERVAL)
        if seepage:
            scene = seepage_scene(scene)
        tag = "v7a" if seepage else "v7"
        s = run_scene(solver, scene, threads, workdir, f"{tag}_{slide.name}_{dx}", reuse)
        impact = hh.slide_at_impact(s["result_file"], slide.depth)
        if impact is None:
            raise SystemExit(f"V7 run {slide.name}: the slide never reached the water")
        numbers = hh.impulse_product(slide.kinematic_impact_speed(), slide.thickness, slide.mass_per_width(),
                                     slide.depth)
        a_formula = hh.max_amplitude(numbers["P"], slide.depth)
        p_front = hh.impulse_product(impact["speed"], slide.thickness, slide.mass_per_width(), slide.depth)["P"]
        crests = hh.gauge_crests(s["result_file"], GAUGES)
        a_m, a_m_raw = hh.max_crest(s["result_file"], GAUGES, crests=crests)
        cut_off = hh.crests_cut_off(s["result_file"], GAUGES, a_m, crests=crests)
        rows.append({"run": slide.name, "launch": slide.launch, "thickness": slide.thickness, "length": slide.length,
                     "depth": slide.depth, "dx": dx, "impact_speed": slide.kinematic_impact_speed(),
                     "front_contact_speed": impact["speed"], **numbers, "P_front_contact": p_front,
                     "outside_validity": hh.outside_validity(numbers), "a_m": a_m, "crest_cut_off_at": cut_off,
                     "a_m_raw": a_m_raw, "a_m_formula": a_formula,
                     "a_m_error": a_m / a_formula - 1.0,
                     "a_m_error_front_contact": a_m / hh.max_amplitude(p_front, slide.depth) - 1.0,
                     "particles": s["particles"]["total"],
                     "wall_seconds": s["wall_seconds"], "particle_steps_per_second": s["particle_steps_per_second"],
                     "water_drained": s.get("water_drained", 0), "result_file": s["result_file"]})
        r = rows[-1]
        print(f"V7{' (seepage)' if seepage else ''} {slide.name}: V_s {r['impact_speed']:.2f} m/s, P {r['P']:.2f}, a_M {a_m:.3f} m vs "
              f"{a_formula:.3f} m ({100 * r['a_m_error']:+.0f} %), {s['wall_seconds']:.0f} s", flush=True)
    return rows


def trend_slope(rows):
    """The slope of log(a_M/h) against log(P) over the sweep (the formula's is 0.8)."""
    p = np.log([r["P"] for r in rows])
    a = np.log([r["a_m"] / r["depth"] for r in rows])
    return float(np.polyfit(p, a, 1)[0])


def plot(groups, path, title):
    """a_M/h against P, one marker series per (rows, label) in groups, over the formula and its
    +-30 % band."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    every = [r for rows, _ in groups for r in rows]
    p = np.linspace(0.8 * min(r["P"] for r in every), 1.2 * max(r["P"] for r in every), 50)
    ax.plot(p, 4 / 9 * p ** 0.8, "k-", label="Heller & Hager (2010)")
    ax.fill_between(p, 0.7 * 4 / 9 * p ** 0.8, 1.3 * 4 / 9 * p ** 0.8, color="0.85", label="±30 % scatter")
    for k, (rows, label) in enumerate(groups):
        for i, r in enumerate(rows):
            ax.plot(r["P"], r["a_m"] / r["depth"], "os^v"[k % 4], color=f"C{k}", label=label if i == 0 else None)
            ax.annotate(r["run"], (r["P"], r["a_m"] / r["depth"]), textcoords="offset points", xytext=(4, 4),
                        fontsize=7, color=f"C{k}")
    ax.set_xlabel("impulse product P")
    ax.set_ylabel("a_M / h")
    ax.set_title(title)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
