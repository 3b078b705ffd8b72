"""Real landslided daemons for the Python client's tests (tests/python_client); the fixtures
are in conftest.py.

Like tests/service/conftest.py: the daemon prints "landslided listening on HOST:PORT" once it
accepts calls and the fixture blocks on that line (no sleeps, no polling); its stderr (the
structured log) goes to a file, never a pipe; at the end every daemon still running gets
SIGTERM and must exit 0.

- `start_daemon(*args, listen="127.0.0.1:0", data_dir=None, config=None)`: a daemon per call.
- `module_daemon`: one daemon (2 workers, 1 thread per job) shared by a module's tests.
- `free_port()`: a port nobody listens on now (bind to port 0, read it, close it), for a test
  that restarts a daemon on the same address.
- `Daemon.terminate()`, `.wait()`, `.stop()`, `.restart()` (same address, options and data
  directory), `.log()`.
"""
import hashlib
import itertools
import os
import signal
import socket
import subprocess
import threading
from pathlib import Path

import yaml

LANDSLIDED = os.environ.get("LANDSLIDED", "landslided")
if os.sep in LANDSLIDED:
    LANDSLIDED = os.path.abspath(LANDSLIDED)  # the daemon's cwd is the test's directory
SOURCE_DIR = Path(os.environ.get("LANDSLIDE_SOURCE_DIR", Path(__file__).resolve().parents[2]))
SCENES = SOURCE_DIR / "tests" / "service" / "scenes"
QUICK = SCENES / "quick.yaml"
START_TIMEOUT_S = 60
# Passive OpenMP waits: a job's threads must not spin against the tests' own processes (or a
# concurrent build) on a small machine.
DAEMON_ENV = {**os.environ, "OMP_WAIT_POLICY": os.environ.get("OMP_WAIT_POLICY", "PASSIVE")}

_numbers = itertools.count(1)


def token_sha256(token):
    return hashlib.sha256(token.encode()).hexdigest()


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Daemon:
    def __init__(self, workdir, *args, listen="127.0.0.1:0", data_dir=None, config=None):
        self.workdir = Path(workdir)
        self.listen = listen
        self.data_dir = Path(data_dir) if data_dir is not None else self.workdir / "data-{}".format(next(_numbers))
        self.config_path = None
        if config is not None:
            if isinstance(config, (str, os.PathLike)):
                self.config_path = Path(config)
            else:
                self.config_path = self.workdir / "landslided-{}.yaml".format(next(_numbers))
                self.config_path.write_text(yaml.safe_dump(config, sort_keys=False))
        self.args = tuple(str(a) for a in args)
        self.proc = None
        self.start()

    def argv(self):
        argv = [LANDSLIDED, "--listen", self.listen, "--data-dir", str(self.data_dir)]
        if self.config_path is not None:
            argv += ["--config", str(self.config_path)]
        return argv + list(self.args)

    def start(self):
        self.log_path = self.workdir / "landslided-{}.log".format(next(_numbers))
        with open(self.log_path, "wb") as log:
            self.proc = subprocess.Popen(self.argv(), stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=log,
                                         cwd=self.workdir, text=True, env=DAEMON_ENV)
        line = []
        reader = threading.Thread(target=lambda: line.append(self.proc.stdout.readline()), daemon=True)
        reader.start()
        reader.join(START_TIMEOUT_S)  # returns as soon as the line (or EOF: the daemon exited) is read
        first = line[0] if line else ""
        if not first.startswith("landslided listening on "):
            self.proc.kill()
            self.proc.wait()
            self.proc.stdout.close()
            raise RuntimeError("daemon did not start ({}): {!r}\n{}".format(" ".join(self.argv()), first, self.log()))
        self.address = first.split()[-1]
        return self

    @property
    def running(self):
        return self.proc is not None and self.proc.poll() is None

    def log(self):
        return self.log_path.read_text(errors="replace")

    def terminate(self):
        self.proc.send_signal(signal.SIGTERM)

    def wait(self, timeout=30):
        try:
            self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        if self.proc.stdout and not self.proc.stdout.closed:
            self.proc.stdout.close()
        return self.proc.returncode

    def stop(self, timeout=30):
        if self.running:
            self.terminate()
        return self.wait(timeout), self.log()

    def restart(self):
        """Start again on the same --listen address (use a fixed port), options and data dir."""
        assert not self.running, "restart() needs a stopped daemon"
        return self.start()


class _Daemons:
    def __init__(self, directory):
        self.directory = directory
        self.started = []

    def start(self, *args, **kw):
        d = Daemon(self.directory, *args, **kw)
        self.started.append(d)
        return d

    def stop_all(self):
        problems = []
        for d in self.started:
            was_running = d.running
            rc, log = d.stop()
            if was_running and rc != 0:
                problems.append("landslided {} exited {} after SIGTERM; log tail:\n{}".format(
                    " ".join(d.args), rc, log[-4000:]))
        return problems
