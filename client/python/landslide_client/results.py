"""Reading and plotting a landslide result file (HDF5, layout in docs/API.md)."""
import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_result(path):
    """Returns {"attrs": {...}, "gauges": {name: (t, eta, attrs)}, "probes": {name: (t, value, attrs)}}."""
    out = {"attrs": {}, "gauges": {}, "probes": {}}
    with h5py.File(path, "r") as f:
        out["attrs"] = dict(f.attrs)
        for kind in ("gauges", "probes"):
            if kind not in f:
                continue
            for name, g in f[kind].items():
                data = g["eta"][:] if kind == "gauges" else g["value"][:]
                out[kind][name] = (g["t"][:], data, dict(g.attrs))
    return out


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
            columns = attrs.get("columns", "").split("; ")
            for c in range(values.shape[1]):
                ax.plot(t, values[:, c], label=columns[c] if c < len(columns) else str(c))
            ax.legend(fontsize=8)
        else:
            ax.plot(t, values, label="SPH")
        if reference and name in reference:
            rt, rv, label = reference[name]
            ax.plot(rt, rv, "o", ms=4, label=label)
            ax.legend(fontsize=8)
        unit = attrs.get("units", "")
        ax.set_ylabel(("η" if kind == "gauge" else name) + (f" ({unit})" if unit else ""))
        ax.set_title(f"{kind} {name}" + (f" at x = {attrs['x']:.3g} m" if "x" in attrs else ""), fontsize=9)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t (s)")
    title = r["attrs"].get("scenario_name", "")
    fig.suptitle(f"{title}: {r['attrs'].get('status', '')}, {r['attrs'].get('particles', '')} particles")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return png
