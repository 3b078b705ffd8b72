"""V10: the dilatancy study. The slow submerged slide (V8) and the fast subaerial slide (V9) at
psi = 0, phi/3, phi/2 and phi under both plastic-potential forms (docs/physics.md §1.3: Bui et al.
2008's g = sqrt(J2) + 3 I1 sin(psi), and g = sqrt(J2) + alpha_psi I1 with the plane-strain alpha_psi);
psi = 0 is the same run under both. Each run: the slide front against time, the deposit's thickness,
the largest crest (and, for the slow slide, the deepest trough) and the soil's volumetric strain
ln(rho_0/rho), which shows the over-dilation of the associated rule."""
import math

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

import heller_hager  # noqa: E402
from bench_results import ROOT, run_scene  # noqa: E402

FORMS = {"PLASTIC_POTENTIAL_BUI2008": "Bui 2008 (3 sin ψ)", "PLASTIC_POTENTIAL_ALPHA_PSI": "α_ψ (plane strain)"}


class Case:
    def __init__(self, key, scene, dx, end_time, output_interval, front_sign, bed, gauges, deposit_x, seepage=None):
        self.key, self.scene_path, self.dx, self.end_time = key, scene, dx, end_time
        self.output_interval, self.front_sign, self.bed, self.gauges = output_interval, front_sign, bed, gauges
        self.deposit_x = deposit_x  # the part of the floor whose soil counts as deposit: (lo, hi)
        self.seepage = seepage  # None: the interface coupling; else the slide's changes for the seepage coupling
        with open(f"{ROOT}/{scene}") as f:
            self.base = yaml.safe_load(f)
        self.friction_deg = self.base["slides"][0]["drucker_prager"]["friction_deg"]

    def scene(self, psi_deg, form):
        s = yaml.safe_load(yaml.safe_dump(self.base))
        s["name"] = f"v10_{self.key}"
        dp = s["slides"][0]["drucker_prager"]
        dp["dilatancy_deg"] = round(psi_deg, 4)
        dp["plastic_potential"] = form
        if self.seepage:
            s.setdefault("numerics", {})["coupling"] = "COUPLING_SEEPAGE"
            dp.update(self.seepage)
        s["resolution"]["dx"] = self.dx
        s["run"].update({"end_time": self.end_time, "output_interval": self.output_interval})
        return s


SLOW_GAUGES = ["g_above_slide", "g_3_0", "g_2_5", "g_2_0", "g_1_5", "g_1_0"]
CASES = {
    "slow": Case("slow", "scenes/slow_slide_submerged.yaml", 0.03, 2.0, 0.1, -1,
                 lambda x: np.maximum(0.0, x - 2.4), SLOW_GAUGES, (0.0, 4.0)),
    "fast": Case("fast", "scenes/fast_slide_subaerial.yaml", 0.02, 1.6, 0.1, +1,
                 lambda x: np.maximum(0.0, 1.8 - x), ["g2", "g3", "g4"], (1.8, 7.8)),
    # The same under the seepage coupling. The slow slide's 1950 kg/m3 is saturated; its skeleton,
    # whose pores the water particles fill, weighs 1950 - 0.38 * 1000 = 1570 kg/m3 (porosity 0.38 and
    # k = 1 mm/s as bundled). The fast slide is Fritz's dry granulate, as in the V7 seepage sweep.
    "slow_seepage": Case("slow_seepage", "scenes/slow_slide_submerged.yaml", 0.03, 2.0, 0.1, -1,
                         lambda x: np.maximum(0.0, x - 2.4), SLOW_GAUGES, (0.0, 4.0), seepage={"density": 1570.0}),
    "fast_seepage": Case("fast_seepage", "scenes/fast_slide_subaerial.yaml", 0.02, 1.6, 0.1, +1,
                         lambda x: np.maximum(0.0, 1.8 - x), ["g2", "g3", "g4"], (1.8, 7.8),
                         seepage={"porosity": 0.39, "grain_diameter": 0.004}),
}


def runs(case):
    """(psi in degrees, plastic-potential form) for every run of a case."""
    out = [(0.0, "PLASTIC_POTENTIAL_ALPHA_PSI")]
    for form in FORMS:
        for frac in (1 / 3, 1 / 2, 1.0):
            out.append((frac * case.friction_deg, form))
    return out


# The front is sought among the soil within this many spacings above the bed (measured vertically):
# grains that ride the wave or are thrown into the air are no part of the slide's run-out.
BED_BAND = 3.0


def bed_front(case, soil_position):
    """The slide's leading edge on its bed: the third soil particle from the front among those within
    BED_BAND spacings above the bed, so that one or two stray grains on the bed do not count either;
    NaN if fewer than three are there."""
    x, y = soil_position[:, 0], soil_position[:, 1]
    on_bed = np.sort(x[y - case.bed(x) < BED_BAND * case.dx])
    if len(on_bed) < 3:
        return float("nan")
    return float(on_bed[-3] if case.front_sign > 0 else on_bed[2])


def measure(case, result_file, density0):
    with h5py.File(result_file, "r") as f:
        snaps = f["snapshots"]
        t, front = [], []
        for k in sorted(snaps.keys(), key=int):
            g = snaps[k]
            t.append(float(g.file.attrs["time"]))
            front.append(bed_front(case, g["position"][:][g["phase"][:] == 1]))
        last = snaps[str(max(int(k) for k in snaps.keys()))]
        soil = last["phase"][:] == 1
        pos = last["position"][:][soil]
        rho = last["density"][:][soil]
        trough = min(float(np.nanmin(f[f"gauges/{g}/eta"][:])) for g in case.gauges)
    crest = heller_hager.max_crest(result_file, case.gauges)[0]  # splash filtered out, as for V7
    lo, hi = case.deposit_x
    thickness = 0.0
    bins = np.floor(pos[:, 0] / (2 * case.dx)).astype(int)
    for b in np.unique(bins):
        col = pos[bins == b]
        xc = (b + 0.5) * 2 * case.dx
        if lo <= xc <= hi and len(col) >= 2:
            thickness = max(thickness, float(col[:, 1].max() - case.bed(xc)) + 0.5 * case.dx)
    return {"t": t, "front": front, "runout": abs(front[-1] - front[0]), "deposit_thickness": thickness,
            "max_crest": crest, "min_trough": trough,
            "volumetric_strain": float(np.mean(np.log(density0 / rho)))}


def run(solver, workdir, reuse=False, cases=tuple(CASES), threads=2):
    out = {}
    for key in cases:
        case = CASES[key]
        rows = []
        for psi, form in runs(case):
            tag = f"v10_{key}_{form.split('_')[-1].lower()}_{psi:.2f}"
            scene = case.scene(psi, form)
            row = {"case": key, "psi_deg": psi, "form": form, "dx": case.dx}
            try:
                s = run_scene(solver, scene, threads, workdir, tag, reuse)
            except SystemExit as e:  # a run that the solver stopped is a finding, not a crash of the study
                row["failed"] = str(e).splitlines()[-1].removeprefix("landslide-solve: run failed: ")[:400]
                rows.append(row)
                print(f"V10 {key} psi={psi:.1f} {form}: failed: {row['failed']}", flush=True)
                continue
            row.update(measure(case, s["result_file"], scene["slides"][0]["drucker_prager"]["density"]))
            row.update({"status": s.get("status"), "wall_seconds": s["wall_seconds"],
                        "water_drained": s.get("water_drained", 0),
                        "particles": s["particles"]["total"], "result_file": s["result_file"]})
            rows.append(row)
            print(f"V10 {key} psi={psi:.1f} {form}: run-out {row['runout']:.3f} m, deposit "
                  f"{row['deposit_thickness']:.3f} m, crest {row['max_crest']:.3f} m, eps_v "
                  f"{100 * row['volumetric_strain']:+.1f} %, {s['wall_seconds']:.0f} s", flush=True)
        out[key] = rows
    return out


def plot(case_key, rows, path):
    case = CASES[case_key]
    fig, (ax_f, ax_v) = plt.subplots(1, 2, figsize=(10, 4))
    styles = {"PLASTIC_POTENTIAL_BUI2008": "--", "PLASTIC_POTENTIAL_ALPHA_PSI": "-"}
    colours = {}
    for r in rows:
        if "failed" in r:
            continue
        frac = r["psi_deg"] / case.friction_deg
        colour = colours.setdefault(round(frac, 3), f"C{len(colours)}")
        label = f"ψ = {r['psi_deg']:.1f}°, {FORMS[r['form']]}" if r["psi_deg"] > 0 else "ψ = 0"
        ax_f.plot(r["t"], np.abs(np.array(r["front"]) - r["front"][0]), styles[r["form"]], color=colour, label=label)
        ax_v.plot(r["psi_deg"], 100 * r["volumetric_strain"], "s" if "BUI" in r["form"] else "o", color=colour)
    ax_f.set_xlabel("t (s)")
    ax_f.set_ylabel("slide front travel (m)")
    ax_f.legend(fontsize=7)
    ax_v.set_xlabel("ψ (degrees)")
    ax_v.set_ylabel("soil volumetric strain ln(ρ₀/ρ) at the end (%)")
    ax_v.set_title("squares: Bui 2008, circles: α_ψ")
    coupling = "seepage coupling" if case.seepage else "interface coupling"
    fig.suptitle(f"V10 dilatancy study, {case_key.split('_')[0]} slide, {coupling} (φ = {case.friction_deg}°, "
                 f"Δx = {case.dx} m)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def psi_label(psi, friction):
    frac = psi / friction
    for name, v in (("0", 0.0), ("φ/3", 1 / 3), ("φ/2", 0.5), ("φ", 1.0)):
        if math.isclose(frac, v, abs_tol=1e-6):
            return name
    return f"{psi:.1f}°"
