"""landslide_client: Python helpers for landslide results (and, with the job service, a client).

Uses Debian's python3-h5py, -numpy and -matplotlib only; run with /usr/bin/python3.
"""
from .results import read_result, plot_result  # noqa: F401
