"""A real landslided on 127.0.0.1 with an ephemeral port and a temporary data directory.

The daemon prints "landslided listening on HOST:PORT" once it accepts calls; the fixture
blocks on that line (no sleeps, no polling) and shuts the daemon down with SIGTERM after.
"""
import os
import signal
import subprocess

import grpc
import pytest

LANDSLIDED = os.environ.get("LANDSLIDED", "landslided")
SOURCE_DIR = os.environ.get("LANDSLIDE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


class Daemon:
    def __init__(self, tmp_path, *extra_args):
        self.proc = subprocess.Popen(
            [LANDSLIDED, "--listen", "127.0.0.1:0", "--data-dir", str(tmp_path / "data"), *extra_args],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        if not line.startswith("landslided listening on "):
            self.proc.kill()
            raise RuntimeError("daemon did not start: " + line + self.proc.stderr.read())
        self.address = line.split()[-1]
        self.channel = grpc.insecure_channel(self.address)

    def stop(self):
        self.channel.close()
        self.proc.send_signal(signal.SIGTERM)
        out, err = self.proc.communicate(timeout=30)
        return self.proc.returncode, err


@pytest.fixture
def daemon(tmp_path):
    d = Daemon(tmp_path)
    yield d
    rc, err = d.stop()
    assert rc == 0, err


@pytest.fixture
def start_daemon(tmp_path):
    started = []

    def start(*args):
        d = Daemon(tmp_path, *args)
        started.append(d)
        return d
    yield start
    for d in started:
        d.stop()
