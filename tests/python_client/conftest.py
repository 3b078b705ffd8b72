"""Fixtures for the Python client's tests: real landslided daemons (see daemons.py).

- `start_daemon(*args, listen=..., data_dir=..., config=...)`: one daemon per call; all still
  running at the end get SIGTERM and must exit 0.
- `module_daemon`: one daemon (2 workers, 1 thread per job) shared by a module's tests.
- `no_client_env`: monkeypatch with LANDSLIDE_SERVER / _TOKEN / _TOKEN_FILE removed.
"""
import pytest

from daemons import _Daemons


@pytest.fixture
def start_daemon(tmp_path):
    daemons = _Daemons(tmp_path)
    yield daemons.start
    problems = daemons.stop_all()
    assert not problems, "\n".join(problems)


@pytest.fixture(scope="module")
def module_daemon(tmp_path_factory):
    daemons = _Daemons(tmp_path_factory.mktemp("daemon"))
    d = daemons.start("--workers", "2", "--threads-per-job", "1")
    yield d
    problems = daemons.stop_all()
    assert not problems, "\n".join(problems)


@pytest.fixture
def no_client_env(monkeypatch):
    """A clean environment for the client's defaults."""
    for name in ("LANDSLIDE_SERVER", "LANDSLIDE_TOKEN", "LANDSLIDE_TOKEN_FILE"):
        monkeypatch.delenv(name, raising=False)
    return monkeypatch
