"""Reading and plotting a landslide result file (HDF5, layout in docs/API.md)."""
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import result_layout as L  # noqa: E402


def read_result(path):
    """Returns {"attrs": {...}, "gauges": {name: (t, eta, attrs)}, "probes": {name: (t, value, attrs)}}."""
    out = {"attrs": {}, "gauges": {}, "probes": {}}
    with h5py.File(path, "r") as f:
        out["attrs"] = dict(f.attrs)
        for kind, group, values in (("gauges", L.GROUP_GAUGES, L.DATASET_ETA),
                                    ("probes", L.GROUP_PROBES, L.DATASET_VALUE)):
            if group not in f:
                continue
            for name, g in f[group].items():
                out[kind][name] = (g[L.DATASET_TIME][:], g[values][:], dict(g.attrs))
    return out


def probe_line(name, t, values, attrs):
    """One line for a probe of a result file: its sample count and last reading, each column with
    its name and unit when it has several ("front_x 0.44 m, front_speed 0 m/s")."""
    if np.ndim(values) == 1:
        last = f"{values[-1]:.5g} {attrs.get(L.ATTR_UNITS, '')}".rstrip()
    else:
        columns, units = attrs.get(L.ATTR_COLUMNS, "").split(L.LIST_SEPARATOR), attrs.get(L.ATTR_UNITS, "").split(", ")
        last = ", ".join(f"{columns[c] if c < len(columns) else c} {values[-1, c]:.5g} "
                         f"{units[c] if len(units) == values.shape[1] else units[0]}".rstrip()
                         for c in range(values.shape[1]))
    return f"probe {name}: {len(t)} samples, last {last}"


def plot_result(path, png, reference=None):
    """Plots every gauge (η vs t) and probe of a result into one PNG.

    `reference` may map a probe or gauge name to (t, value, label) to overlay measured data.
    Returns the PNG path.
    """
    r = read_result(path)
    series = [("gauge", n, *v) for n, v in r["gauges"].items()] + [("probe", n, *v) for n, v in r["probes"].items()]
    if not series:
        raise ValueError(path + " has no gauges or probes to plot")
    fig, axes = plt.subplots(len(series), 1, figsize=(8, 2.6 * len(series)), squeeze=False)
    for ax, (kind, name, t, values, attrs) in zip(axes[:, 0], series):
        values = np.asarray(values)
        if values.ndim == 2:
            columns = attrs.get(L.ATTR_COLUMNS, "").split(L.LIST_SEPARATOR)
            for c in range(values.shape[1]):
                ax.plot(t, values[:, c], label=columns[c] if c < len(columns) else str(c))
            ax.legend(fontsize=8)
        else:
            ax.plot(t, values, label="SPH")
        if reference and name in reference:
            rt, rv, label = reference[name]
            ax.plot(rt, rv, "o", ms=4, label=label)
            ax.legend(fontsize=8)
        unit = attrs.get(L.ATTR_UNITS, "")
        ax.set_ylabel(("η" if kind == "gauge" else name) + (f" ({unit})" if unit else ""))
        ax.set_title(f"{kind} {name}" + (f" at x = {attrs[L.ATTR_X]:.3g} m" if L.ATTR_X in attrs else ""), fontsize=9)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t (s)")
    a = r["attrs"]
    fig.suptitle(f"{a.get(L.ATTR_SCENARIO_NAME, '')}: {a.get(L.ATTR_STATUS, '')}, "
                 f"{a.get(L.ATTR_PARTICLES, '')} particles")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return png


def sustained_crest(t, eta, window_s=0.025):
    """The largest crest that lasts: the maximum of η after a running median over `window_s`
    (an odd number of samples, shrinking at the ends). The raw maximum also takes splash that
    crosses a gauge for a sample or two (a blob thrown over a gauge reads as a crest three times
    the wave's); the median keeps any crest lasting longer than half the window. NaN when η has
    no finite sample."""
    t, eta = np.asarray(t, dtype=float), np.asarray(eta, dtype=float)
    if not np.isfinite(eta).any():
        return float("nan")
    width = (max(1, int(round(window_s / (t[1] - t[0])))) if len(t) > 1 else 1) | 1
    half = width // 2
    medians = [np.nanmedian(eta[max(0, i - half):i + half + 1]) for i in range(len(eta))]
    return float(np.nanmax(medians))


def _arrival_threshold(dx):
    """The solver's threshold (solver/probes/probe_set.hpp): lattice noise is not an arrival."""
    return 0.25 * dx if dx > 4e-3 else 1e-3


def _summarise(t, eta, threshold):
    """Max crest, sustained crest, min trough and arrival as the solver computes them (first
    departure of η from its first finite value by more than `threshold`; −1 when there is none)."""
    finite = np.isfinite(eta)
    if not finite.any():
        return {L.ATTR_MAX_CREST: float("nan"), L.ATTR_SUSTAINED_CREST: float("nan"), L.ATTR_MIN_TROUGH: float("nan"),
                L.ATTR_ARRIVAL_TIME: -1.0}
    e = eta[finite]
    moved = np.nonzero(np.abs(e - e[0]) > threshold)[0]
    return {L.ATTR_MAX_CREST: float(e.max()), L.ATTR_SUSTAINED_CREST: sustained_crest(t, eta),
            L.ATTR_MIN_TROUGH: float(e.min()), L.ATTR_ARRIVAL_TIME: float(t[finite][moved[0]]) if moved.size else -1.0}


def _gauges_of_job(job, client):
    """{name: (t, eta, attrs)} for a job of the service, attrs like a result file's."""
    if client is None:
        from .client import Client
        client = Client()
    j = client.get(job, include_scenario=True)
    threshold = _arrival_threshold(j.estimate.dx) if j.estimate.dx > 0 else 1e-3
    xs = {g.name: g.x for g in j.scenario.gauges}
    out = {}
    for name, (t, eta) in client.gauges(j).items():
        attrs = {L.ATTR_UNITS: "m", **_summarise(t, eta, threshold)}
        if name in xs:
            attrs[L.ATTR_X] = xs[name]
        out[name] = (t, eta, attrs)
    from .client import state_name
    return out, "{} ({}): {}".format(j.name or j.id, j.id, state_name(j.state))


def plot_gauges(job_or_file, png, client=None, *, names=None, expected_crest=None):
    """Plots one subplot per wave gauge (η vs t) into `png`; returns the PNG path.

    `job_or_file` is a result HDF5 path (read with `read_result`) or a job (id or
    `landslide.v1.Job`) fetched through `client` (default: `Client()` from the environment).
    Each title gives the gauge's position, max crest and arrival time (from the file's
    attributes, or computed from the streamed samples as the solver does). `names` selects and
    orders gauges. `expected_crest`, a (value in m, label, relative scatter) triple such as a
    Heller & Hager a_M with its ±30 %, is drawn on every gauge as a dashed line in its band.
    """
    is_file = isinstance(job_or_file, os.PathLike) or (
        isinstance(job_or_file, str) and (os.path.exists(job_or_file) or not job_or_file.startswith("j-")))
    if is_file:
        r = read_result(job_or_file)
        gauges = r["gauges"]
        title = "{}: {}".format(r["attrs"].get(L.ATTR_SCENARIO_NAME, os.path.basename(os.fspath(job_or_file))),
                                r["attrs"].get(L.ATTR_STATUS, ""))
    else:
        gauges, title = _gauges_of_job(job_or_file, client)
    if names is not None:
        missing = [n for n in names if n not in gauges]
        if missing:
            raise KeyError("no gauge named {} (there are: {})".format(", ".join(missing), ", ".join(gauges) or "none"))
        gauges = {n: gauges[n] for n in names}
    if not gauges:
        raise ValueError("{} has no gauges to plot".format(job_or_file))
    fig, axes = plt.subplots(len(gauges), 1, figsize=(8, 2.5 * len(gauges) + 0.5), squeeze=False, sharex=True)
    for ax, (name, (t, eta, attrs)) in zip(axes[:, 0], gauges.items()):
        ax.plot(t, eta, lw=1.2)
        crest, arrival = attrs.get(L.ATTR_MAX_CREST), attrs.get(L.ATTR_ARRIVAL_TIME)
        parts = ["gauge " + name]
        if L.ATTR_X in attrs:
            parts.append("x = {:.3g} m".format(attrs[L.ATTR_X]))
        if crest is not None:
            parts.append("max crest {:+.4f} m".format(crest))
        if arrival is not None:
            parts.append("arrival {}".format("{:.3f} s".format(arrival) if arrival >= 0 else "none"))
        ax.set_title(", ".join(parts), fontsize=9)
        if arrival is not None and arrival >= 0:
            ax.axvline(arrival, color="0.5", ls=":", lw=1)
        ax.axhline(0.0, color="0.7", lw=0.6)
        if expected_crest is not None:
            value, label, scatter = expected_crest
            ax.axhspan(value * (1 - scatter), value * (1 + scatter), color="C1", alpha=0.15, lw=0)
            ax.axhline(value, color="C1", ls="--", lw=1, label="{} ±{:.0f} %".format(label, 100 * scatter))
            ax.legend(fontsize=8, loc="upper right")
        ax.set_ylabel("η (m)")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    plt.close(fig)
    return png
