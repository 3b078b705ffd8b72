"""Where the benchmarks keep their results, and the previous run's figures to print beside new ones."""
import json
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "bench", "results")


def load_previous(name):
    """The committed results/<name> (JSON) from before this run, or None."""
    path = os.path.join(RESULTS, name)
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f)
    return None
