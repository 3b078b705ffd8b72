"""landslide_client: the Python client of landslided, and helpers for landslide results.

- `Client`, `LandslideError` (and `GaugeSeries`, `format_event`, ...): the gRPC client
  (docs/python-client.md). They need the generated stubs on PYTHONPATH
  (`build/<preset>/python`) and are imported on first use, so reading and plotting result
  files works with `PYTHONPATH=client/python` alone.
- `read_result`, `plot_result`, `plot_gauges`: result files (HDF5) and plots (matplotlib Agg);
  `sustained_crest`: a gauge's largest crest without the splash that crosses it.

Uses Debian's python3-grpcio, -protobuf, -h5py, -numpy, -matplotlib and -yaml only; run with
/usr/bin/python3.
"""
from .results import plot_gauges, plot_result, read_result, sustained_crest  # noqa: F401

_CLIENT_NAMES = ("Client", "LandslideError", "GaugeSeries", "format_event", "load_scenario", "apply_overrides",
                 "is_terminal", "state_name", "QUEUED", "RUNNING", "SUCCEEDED", "FAILED", "CANCELLED",
                 "TERMINAL_STATES")

__all__ = ["read_result", "plot_result", "plot_gauges", "sustained_crest", *_CLIENT_NAMES]


def __getattr__(name):
    if name in _CLIENT_NAMES:
        from . import client
        return getattr(client, name)
    raise AttributeError("module {!r} has no attribute {!r}".format(__name__, name))


def __dir__():
    return sorted(set(globals()) | set(_CLIENT_NAMES))
