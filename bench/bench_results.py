"""Where the benchmarks keep their results, the previous run's figures to print beside new ones,
and how they run landslide-solve."""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "bench", "results")


def load_previous(name):
    """The committed results/<name> (JSON) from before this run, or None."""
    path = os.path.join(RESULTS, name)
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f)
    return None


def run_solver(solver, scene, overrides, threads, workdir, tag):
    """Runs landslide-solve on a scene (path under the repository) with --set overrides; returns its
    summary JSON plus the peak RSS (KiB) and the result file's path."""
    out = os.path.join(workdir, tag + ".h5")
    summary = os.path.join(workdir, tag + ".json")
    cmd = ["/usr/bin/time", "-f", "%M", solver, os.path.join(ROOT, scene), "--out", out, "--threads", str(threads),
           "-q", "--summary-json", summary]
    for o in overrides:
        cmd += ["--set", o]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        # /usr/bin/time adds the exit status and the peak RSS: keep the solver's own diagnostic
        # last, where callers that record a stopped run (v10_dilatancy.py) read it.
        lines = p.stderr.strip().splitlines()[:-1]
        solver_err = "\n".join(x for x in lines if not x.startswith("Command ")).strip()
        sys.exit("benchmark run failed: " + " ".join(cmd) + "\n" + p.stdout + solver_err)
    with open(summary) as f:
        s = json.load(f)
    s["max_rss_kb"] = int(p.stderr.strip().splitlines()[-1])
    s["result_file"] = out
    return s


def cpu_model():
    """The processor's name, so that speeds from different machines are not compared by mistake."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def start(results_name):
    """The common start of a solver benchmark: parses --solver/--quick, and returns the arguments,
    the previous results, a scratch directory and the report's header."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--solver", required=True)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    os.makedirs(RESULTS, exist_ok=True)
    report = {"date": datetime.datetime.utcnow().strftime("%Y-%m-%dT%H:%M:%SZ"), "machine": platform.node(),
              "cpu_model": cpu_model(), "cpus": os.cpu_count(), "quick": args.quick}
    return args, load_previous(results_name), tempfile.mkdtemp(prefix="landslide_bench_"), report


def prev_value(prev, key, idx, field):
    """prev[key][idx][field] from the previous run's JSON, or None."""
    try:
        return prev[key][idx][field]
    except (TypeError, KeyError, IndexError):
        return None


def fmt(v, scale=1.0, digits=2, suffix=""):
    """A figure for a Markdown cell, or a dash when there is none."""
    return "—" if v is None else f"{v / scale:.{digits}f}{suffix}"


def run_scene(solver, scene, threads, workdir, tag, reuse=False):
    """Writes a scene dict as <workdir>/<tag>.yaml and runs it like run_solver. With reuse, a run whose
    scene file, result and summary are already there unchanged, and which ran to its end, is not run
    again (an interrupted run's summary says "stopped")."""
    workdir = os.path.abspath(workdir)
    path = os.path.join(workdir, tag + ".yaml")
    text = yaml.safe_dump(scene, sort_keys=False)
    summary = os.path.join(workdir, tag + ".json")
    if reuse and os.path.exists(summary) and os.path.exists(path):
        with open(path) as f:
            if f.read() == text:
                with open(summary) as g:
                    s = json.load(g)
                if s.get("status") == "completed":
                    s["result_file"] = os.path.join(workdir, tag + ".h5")
                    return s
    with open(path, "w") as f:
        f.write(text)
    return run_solver(solver, path, [], threads, workdir, tag)
