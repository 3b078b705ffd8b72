"""The Heller & Hager (2010) impulse-product prediction for a subaerial slide into a 2D channel, and
the V7 sweep's slide scenes built from scenes/fast_slide_subaerial.yaml.

P = F S^(1/2) M^(1/4) cos(6a/7)^(1/2), F = V_s/sqrt(g h), S = s/h, M = m_s/(rho_w b h^2) (bulk slide
mass per metre of width), a_M/h = (4/9) P^(4/5), published scatter +-30 % (docs/physics.md §3, rows 5
and 5b give the validity box checked here).
"""
import math
import os
import sys

import h5py
import numpy as np
import yaml

from bench_results import ROOT

sys.path.insert(0, os.path.join(ROOT, "client", "python"))
from landslide_client.results import sustained_crest  # noqa: E402

G = 9.81
RHO_WATER = 1000.0
BASE_SCENE = "scenes/fast_slide_subaerial.yaml"
RAMP_TOP_Y = 1.8  # the base scene's ramp: y = 1.8 - x, at 45 degrees
ANGLE_DEG = 45.0
BED_FRICTION_DEG = 24.0

# Heller & Hager's 2D validity box (VAW Table 3-2).
VALIDITY = {"F": (0.86, 6.83), "S": (0.09, 1.64), "M": (0.11, 10.02), "P": (0.17, 8.13)}


def impulse_product(speed, thickness, mass_per_width, depth, angle_deg=ANGLE_DEG):
    froude = speed / math.sqrt(G * depth)
    rel_thickness = thickness / depth
    rel_mass = mass_per_width / (RHO_WATER * depth ** 2)
    p = froude * math.sqrt(rel_thickness) * rel_mass ** 0.25 * math.sqrt(math.cos(6.0 / 7.0 * math.radians(angle_deg)))
    return {"F": froude, "S": rel_thickness, "M": rel_mass, "P": p}


def max_amplitude(p, depth):
    return depth * 4.0 / 9.0 * p ** 0.8


def outside_validity(numbers):
    """The names of the dimensionless numbers outside the formula's validity box."""
    return [k for k, (lo, hi) in VALIDITY.items() if not lo <= numbers[k] <= hi]


class Slide:
    """A parallelogram slide lying on the 45-degree ramp: its lower edge starts `gap` metres up the
    ramp from the shoreline, it is `length` long along the ramp and `thickness` thick normal to it,
    launched down the ramp at `launch` m/s, into water `depth` deep."""

    def __init__(self, name, launch, thickness, length, depth=0.3, gap=0.4728, density=1620.0):
        self.name, self.launch, self.thickness, self.length = name, launch, thickness, length
        self.depth, self.gap, self.density = depth, gap, density

    def _on_ramp(self, u, offset):
        """The point `u` metres up the ramp from the shoreline and `offset` metres out of it."""
        r = math.sqrt(0.5)
        shore_x = RAMP_TOP_Y - self.depth
        return {"x": round(shore_x - u * r + offset * r, 6), "y": round(self.depth + u * r + offset * r, 6)}

    def vertices(self):
        d, e, s = self.gap, self.gap + self.length, self.thickness
        return [self._on_ramp(e, 0.0), self._on_ramp(d, 0.0), self._on_ramp(d, s), self._on_ramp(e, s)]

    def mass_per_width(self):
        return self.density * self.length * self.thickness

    def kinematic_impact_speed(self):
        """The centroid's speed when it reaches the still-water level, for a rigid block sliding with
        the bed's Coulomb friction: V^2 = V0^2 + 2 g dz (1 - tan(delta) cot(alpha)) (Heller & Hager's
        own estimate of V_s from the drop height)."""
        drop = (self.gap + 0.5 * self.length + 0.5 * self.thickness) * math.sqrt(0.5)
        gain = 2.0 * G * drop * (1.0 - math.tan(math.radians(BED_FRICTION_DEG)) / math.tan(math.radians(ANGLE_DEG)))
        return math.sqrt(self.launch ** 2 + gain)

    def scene(self, dx, end_time, output_interval):
        """The base scene with this slide and water depth, as a dict ready for yaml.safe_dump."""
        with open(f"{ROOT}/{BASE_SCENE}") as f:
            s = yaml.safe_load(f)
        s["name"] = f"v7_{self.name}"
        s["description"] = f"V7 sweep run {self.name}"
        h = self.depth
        s["water"]["regions"][0]["polygon"]["vertices"] = [
            {"x": RAMP_TOP_Y - h, "y": h}, {"x": RAMP_TOP_Y, "y": 0.0}, {"x": 7.8, "y": 0.0}, {"x": 7.8, "y": h}]
        s["water"]["level"] = h
        slide = s["slides"][0]
        slide["region"]["polygon"]["vertices"] = self.vertices()
        slide["drucker_prager"]["density"] = self.density
        c = self.launch * math.sqrt(0.5)
        slide["initial_velocity"] = {"x": round(c, 6), "y": round(-c, 6)}
        s["resolution"]["dx"] = dx
        s["run"].update({"end_time": end_time, "output_interval": output_interval})
        return s


def slide_at_impact(result_file, depth):
    """The slide's mean speed and the time when its front (its third-lowest particle, so that a
    stray grain does not count) first reaches the still-water level, interpolated between
    snapshots: the speed at which it meets the water, before the water slows it. None when the
    front never gets there."""
    with h5py.File(result_file, "r") as f:
        snaps = f["snapshots"]
        rows = []
        for k in sorted(snaps.keys(), key=int):
            g = snaps[k]
            soil = g["phase"][:] == 1
            y = np.sort(g["position"][:][soil][:, 1])
            v = g["velocity"][:][soil]
            rows.append((float(g.file.attrs["time"]), y[min(2, len(y) - 1)], np.linalg.norm(v.mean(axis=0))))
    for (t0, y0, v0), (t1, y1, v1) in zip(rows, rows[1:]):
        if y0 > depth >= y1:
            w = (y0 - depth) / (y0 - y1)
            return {"time": t0 + w * (t1 - t0), "speed": v0 + w * (v1 - v0)}
    return None


def gauge_crests(result_file, gauges, window_s=0.025):
    """Per gauge: its sustained crest after a running median over window_s (landslide_client's
    sustained_crest: the raw maximum takes splash that crosses a gauge for one or two samples, a
    blob thrown over g2 reads as a 0.9 m crest in 0.3 m of water; the waves here last 0.2 s and
    more), its raw maximum and its last sample."""
    crests = {}
    with h5py.File(result_file, "r") as f:
        for g in gauges:
            t = f[f"gauges/{g}/t"][:]
            eta = f[f"gauges/{g}/eta"][:]
            crests[g] = {"sustained": sustained_crest(t, eta, window_s), "raw": float(np.nanmax(eta)),
                         "last": float(eta[-1])}
    return crests


def max_crest(result_file, gauges, window_s=0.025, crests=None):
    """The largest crest over the gauges, sustained and raw (gauge_crests). Returns (filtered, raw)."""
    crests = crests or gauge_crests(result_file, gauges, window_s)
    return max(c["sustained"] for c in crests.values()), max(c["raw"] for c in crests.values())


def crests_cut_off(result_file, gauges, a_m, window_s=0.025, crests=None):
    """The gauges whose crest had not passed when the run ended (the last sample still within 2 %
    of the gauge's largest crest) and might still have outgrown a_M (that crest already above
    half of it): where a longer run could only raise a_M."""
    crests = crests or gauge_crests(result_file, gauges, window_s)
    return [g for g, c in crests.items()
            if c["sustained"] > 0.5 * a_m and np.isfinite(c["last"]) and c["last"] >= 0.98 * c["sustained"]]
