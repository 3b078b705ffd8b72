"""landslide_client.Client against a real landslided (docs/python-client.md).

Synchronisation is by blocking on stream events and on the daemon's output, never by sleeping.
Jobs are tests/service/scenes/quick.yaml (0.3 s simulated, 61 samples per gauge, a few seconds on
one thread) or shorter; the 30 s ones are cancelled or deleted at once.
"""
import shutil
import subprocess
import threading

import grpc
import h5py
import numpy as np
import pytest
from matplotlib import image as mpimg

from daemons import QUICK, free_port, token_sha256
from landslide.v1 import scenario_pb2, service_pb2, validation_pb2
from landslide_client import (CANCELLED, FAILED, QUEUED, RUNNING, SUCCEEDED, Client, GaugeSeries, LandslideError,
                              is_terminal, load_scenario, plot_gauges, read_result)
from landslide_client import results as results_module

UNKNOWN_JOB = "j-0000000000000000"


def kind(event):
    return event.WhichOneof("kind")


def samples(end_time, interval=0.005):
    return int(round(end_time / interval)) + 1


def check_attempt(events, job_id, attempt):
    """Seq 1, 2, ... without a gap, one job and one attempt."""
    assert events, "no events of attempt {}".format(attempt)
    assert [e.seq for e in events] == list(range(1, len(events) + 1)), [e.seq for e in events]
    assert {e.attempt for e in events} == {attempt}
    assert {e.job_id for e in events} == {job_id}


@pytest.fixture(scope="module")
def d(module_daemon):
    return module_daemon


@pytest.fixture(scope="module")
def client(d):
    with Client(d.address) as c:
        yield c


@pytest.fixture(scope="module")
def quick_job(client, tmp_path_factory):
    """quick.yaml submitted, watched to its end, and its result downloaded."""
    job = client.submit(QUICK, labels={"suite": "python-client"})
    events = list(client.watch(job))
    final = client.wait(job)
    path = client.result(job, tmp_path_factory.mktemp("result"))
    return {"job": job, "events": events, "final": final, "path": path}


# --- the whole round trip ------------------------------------------------------------------------


def test_submit_watch_wait_gauges_result(client, quick_job):
    job, events, final = quick_job["job"], quick_job["events"], quick_job["final"]
    assert job.id.startswith("j-") and job.state in (QUEUED, RUNNING), job
    assert job.labels == {"suite": "python-client"} and job.name == "quick"

    check_attempt(events, job.id, 1)
    assert kind(events[0]) == "state_change" and events[0].state_change.state == QUEUED, events[0]
    assert is_terminal(events[-1]) and events[-1].state_change.state == SUCCEEDED, events[-1]
    assert not any(is_terminal(e) for e in events[:-1])
    kinds = {kind(e) for e in events}
    assert {"progress", "summary"} <= kinds, kinds
    progress = [e.progress for e in events if kind(e) == "progress"]
    assert all(a.sim_time <= b.sim_time for a, b in zip(progress, progress[1:]))

    assert final.id == job.id and final.state == SUCCEEDED and final.attempt == 1, final
    assert final.progress.fraction == pytest.approx(1.0)

    gauges = client.gauges(job)
    assert sorted(gauges) == ["g1", "g2", "g3"]
    for name, series in gauges.items():
        assert isinstance(series, GaugeSeries)
        t, eta = series
        assert t.dtype == eta.dtype == np.float64
        assert len(t) == len(eta) == samples(0.3), (name, len(t))
        assert np.all(np.diff(t) > 0)
    assert gauges["g1"].eta[0] == pytest.approx(0.04, abs=2e-3), "g1 starts under the solitary crest"
    only = client.gauges(job, ["g2"])
    assert list(only) == ["g2"] and np.array_equal(only["g2"].eta, gauges["g2"].eta)

    path = quick_job["path"]
    assert path.name == job.id + ".h5" and path.stat().st_size == final.result_bytes
    assert list(path.parent.iterdir()) == [path], "a temporary file was left behind"
    with h5py.File(path, "r") as f:
        assert sorted(f["gauges"]) == ["g1", "g2", "g3"]
        for name, (t, eta) in gauges.items():
            # Bit for bit: the streamed samples are the file's.
            assert f["gauges"][name]["t"][:].tobytes() == t.tobytes(), name
            assert f["gauges"][name]["eta"][:].tobytes() == eta.tobytes(), name
        # The last summary event says what the file's attributes say.
        last_summary = [e for e in events if kind(e) == "summary"][-1].summary
        for g in last_summary.gauges:
            assert f["gauges"][g.gauge].attrs["max_crest"] == g.max_crest
            assert f["gauges"][g.gauge].attrs["arrival_time"] == g.arrival_time

    # Asking again for an ended job: the same file, to another name.
    again = client.result(job.id, path.parent / "again.h5")
    assert again.read_bytes() == path.read_bytes()


def test_wait_reports_every_event(client):
    seen = []
    job = client.submit(QUICK, set={"run.end_time": 0.05})
    final = client.wait(job, on_event=seen.append)
    assert final.state == SUCCEEDED, final
    check_attempt(seen, job.id, 1)
    assert is_terminal(seen[-1])


# --- overrides, idempotency, list, cancel, delete ------------------------------------------------


def test_overrides_apply(client):
    job = client.submit(QUICK, set={"run.end_time": 0.05, "name": "quick-short",
                                    "gauges[3]": {"name": "g4", "x": 5.0}, "gauges[0].x": 2.5})
    stored = client.get(job, include_scenario=True)
    assert stored.name == "quick-short"
    assert stored.scenario.run.end_time == 0.05
    assert [(g.name, g.x) for g in stored.scenario.gauges] == [("g1", 2.5), ("g2", 3.0), ("g3", 4.0), ("g4", 5.0)]
    assert stored.scenario.resolution.dx == 0.02, "the rest of the scene is the file's"
    assert client.wait(job).state == SUCCEEDED
    gauges = client.gauges(job)
    assert sorted(gauges) == ["g1", "g2", "g3", "g4"]
    t = gauges["g4"].t
    # Samples are taken at the first time step at or after each multiple of 5 ms.
    assert len(t) == samples(0.05) and t[-1] == pytest.approx(0.05, abs=0.005), t[-3:]


def test_scene_as_dict_or_message_with_request_id_and_priority(client):
    message = load_scenario(QUICK)
    message.run.end_time = 0.02
    first = client.submit(message, request_id="python-client-idem-1", priority=7, labels={"kind": "message"})
    again = client.submit(message, request_id="python-client-idem-1", priority=7, labels={"kind": "message"})
    assert again.id == first.id, "the same request_id returns the same job"
    assert first.priority == 7 and first.request_id == "python-client-idem-1"
    assert message.run.end_time == 0.02 and message.name == "quick", "submit must not modify the caller's message"

    from google.protobuf import json_format
    as_dict = json_format.MessageToDict(message)  # camelCase keys, as the JSON mapping prints them
    other = client.submit(as_dict, set={"run.endTime": 0.03})
    assert client.get(other, include_scenario=True).scenario.run.end_time == 0.03
    for j in (first, other):
        assert client.wait(j).state == SUCCEEDED


def test_list_iterates_every_page_and_filters(client):
    batch = {"batch": "list-test"}
    jobs = [client.submit(QUICK, set={"run.end_time": 0.01}, labels=batch) for _ in range(5)]
    for j in jobs:
        assert client.wait(j).state == SUCCEEDED
    listed = list(client.list(labels=batch, page_size=2))  # 3 pages
    assert [j.id for j in listed] == [j.id for j in reversed(jobs)], "newest first, every page"
    assert [j.id for j in client.list(states=["SUCCEEDED"], labels=batch, page_size=2)] == [j.id for j in listed]
    assert list(client.list(states=[FAILED, "JOB_STATE_CANCELLED"], labels=batch)) == []
    assert {j.id for j in client.list()} >= {j.id for j in jobs}
    with pytest.raises(ValueError):
        list(client.list(states=["FINISHED"]))

    with pytest.raises(LandslideError) as e:
        client.cancel(jobs[0])
    assert e.value.code == grpc.StatusCode.FAILED_PRECONDITION, e.value

    client.delete(jobs[0])
    client.delete(jobs[1].id)
    assert [j.id for j in client.list(labels=batch)] == [j.id for j in reversed(jobs[2:])]
    with pytest.raises(LandslideError) as e:
        client.get(jobs[0])
    assert e.value.code == grpc.StatusCode.NOT_FOUND


def test_cancel_a_running_job(client):
    job = client.submit(QUICK, set={"run.end_time": 30.0})
    events = client.watch(job)
    for e in events:
        if kind(e) == "progress":
            break
    client.cancel(job)
    rest = list(events)  # the same stream goes on to the terminal event
    assert is_terminal(rest[-1]) and rest[-1].state_change.state == CANCELLED, rest[-1:]
    final = client.get(job)
    assert final.state == CANCELLED and final.error, final
    client.delete(job)


# --- errors ----------------------------------------------------------------------------------------


def test_invalid_argument_gives_field_paths(client):
    before = {j.id for j in client.list()}
    with pytest.raises(LandslideError) as e:
        client.submit(QUICK, set={"run.end_time": -1.0, "gauges[0].x": 99.0})
    err = e.value
    assert err.code == grpc.StatusCode.INVALID_ARGUMENT
    assert isinstance(err.rpc_error, grpc.RpcError) and err.__cause__ is err.rpc_error
    assert sorted(err.field_paths) == ["gauges[0].x", "run.end_time"], err.field_paths
    assert isinstance(err.report, validation_pb2.ValidationReport) and not err.report.valid
    for issue in err.report.issues:
        assert "{}: {}".format(issue.field_path, issue.message) in err.message
    assert "run.end_time" in str(err) and str(err).startswith("INVALID_ARGUMENT: ")
    # The same report ValidateScenario answers (and validate() does not raise for it).
    report = client.validate(QUICK, set={"run.end_time": -1.0, "gauges[0].x": 99.0})
    assert not report.valid and list(report.issues) == list(err.report.issues)
    assert client.validate(QUICK).valid
    assert {j.id for j in client.list()} == before, "a rejected submit made a job"


def test_other_errors_keep_their_codes(client, quick_job):
    for call in (lambda: client.get(UNKNOWN_JOB), lambda: list(client.watch(UNKNOWN_JOB)),
                 lambda: client.gauges(UNKNOWN_JOB), lambda: client.cancel(UNKNOWN_JOB)):
        with pytest.raises(LandslideError) as e:
            call()
        assert e.value.code == grpc.StatusCode.NOT_FOUND, e.value
        assert e.value.report is None and e.value.field_paths == []
    with pytest.raises(LandslideError) as e:
        client.get("not-a-job")
    assert e.value.code == grpc.StatusCode.INVALID_ARGUMENT and e.value.field_paths == ["job_id"], e.value
    with pytest.raises(LandslideError) as e:
        client.gauges(quick_job["job"], ["g1", "nope"])
    assert e.value.code == grpc.StatusCode.INVALID_ARGUMENT and "nope" in e.value.message
    # A local problem: the override names no field; nothing is sent.
    with pytest.raises(LandslideError) as e:
        client.submit(QUICK, set={"run.end_tme": 1.0})
    assert e.value.code == grpc.StatusCode.INVALID_ARGUMENT and e.value.field_paths == ["run.end_tme"]
    assert e.value.rpc_error is None


def test_result_before_the_job_ended_is_failed_precondition(client, tmp_path):
    job = client.submit(QUICK, set={"run.end_time": 30.0})
    with pytest.raises(LandslideError) as e:
        client.result(job, tmp_path / "early.h5")
    assert e.value.code == grpc.StatusCode.FAILED_PRECONDITION, e.value
    assert list(tmp_path.iterdir()) == [], "nothing is written for a refused download"
    client.delete(job)


def test_screen(client):
    r = client.screen(slide_speed=5, slide_thickness=0.15, slide_volume=0.06, channel_width=0.5, water_depth=0.3,
                      slope_angle_deg=45, distances=[2, 4])
    assert isinstance(r, service_pb2.ScreenResponse)
    assert r.max_amplitude > 0 and r.froude == pytest.approx(5 / np.sqrt(9.81 * 0.3), rel=1e-3)
    assert [w.x for w in r.at_distances] == [2, 4]
    with pytest.raises(LandslideError) as e:
        client.screen(slide_speed=5, slide_thickness=0.15, slide_volume=0.06, water_depth=-1, slope_angle_deg=45)
    assert e.value.code == grpc.StatusCode.INVALID_ARGUMENT and e.value.field_paths == ["water_depth"], e.value
    with pytest.raises(TypeError, match="slide_sped"):
        client.screen(slide_sped=5)


# --- resume across a daemon restart ---------------------------------------------------------------


def test_watch_resumes_transparently_across_a_daemon_restart(start_daemon):
    port = free_port()
    d = start_daemon("--workers", "1", "--threads-per-job", "1", listen="127.0.0.1:{}".format(port))
    assert d.address == "127.0.0.1:{}".format(port)
    client = Client(d.address, resume_timeout=60)
    end = 0.3
    job = client.submit(QUICK, set={"run.end_time": end})

    # The daemon comes back (same port, same data directory) only once the client has found
    # it gone: when its channel first fails to connect after the SIGTERM. So the client really
    # waits for a daemon that is down, and no sleep orders anything.
    reconnects, restarted, failures, exit_codes = [], [], [], []
    terminated, lock = threading.Event(), threading.Lock()

    def restart():
        try:
            exit_codes.append(d.wait())  # the drained daemon's exit
            d.restart()
            restarted.append(d.address)
        except Exception as e:  # noqa: BLE001 - asserted below
            failures.append(e)

    restarter = threading.Thread(target=restart)

    def on_connectivity(state):
        with lock:
            if (state == grpc.ChannelConnectivity.TRANSIENT_FAILURE and terminated.is_set() and not done.is_set()
                    and not restarter.ident):
                restarter.start()

    done = threading.Event()
    client.channel.subscribe(on_connectivity)
    events = []
    try:
        stream = client.watch(job, on_reconnect=lambda err, n: reconnects.append(err.code if err else None))
        for e in stream:
            events.append(e)
            if kind(e) == "progress" and e.progress.sim_time > 0.05:
                break
        before = len(events)
        assert all(e.attempt == 1 for e in events)
        terminated.set()
        d.terminate()

        # The same iterator, on to the job's end.
        events += list(stream)
    finally:
        # Whatever happened, no restart may start (or still run) once the test has ended.
        client.channel.unsubscribe(on_connectivity)
        with lock:
            done.set()
        if restarter.ident:
            restarter.join(60)
    assert not failures, failures
    assert exit_codes == [0], "the drain must exit 0"
    assert restarted == ["127.0.0.1:{}".format(port)]
    assert reconnects and set(reconnects) <= {grpc.StatusCode.UNAVAILABLE, grpc.StatusCode.CANCELLED}, reconnects

    first = [e for e in events if e.attempt == 1]
    second = [e for e in events if e.attempt == 2]
    assert events == first + second, "attempt 2 follows attempt 1: {}".format([(e.attempt, e.seq) for e in events])
    assert len(first) >= before
    check_attempt(first, job.id, 1)
    check_attempt(second, job.id, 2)
    assert not any(is_terminal(e) for e in events[:-1])
    assert is_terminal(events[-1]) and events[-1].state_change.state == SUCCEEDED, events[-1]
    assert kind(second[0]) == "state_change" and second[0].state_change.state == QUEUED, second[0]
    assert any(kind(e) == "warning" for e in second), "no warning about the resume"
    resumed = [e.progress.sim_time for e in second if kind(e) == "progress"]
    assert resumed and resumed[0] >= 0.05 - 1e-9, "attempt 2 starts from the drain checkpoint"

    final = client.get(job)
    assert final.state == SUCCEEDED and final.attempt == 2, final
    t = client.gauges(job)["g1"].t
    assert len(t) == samples(end) and np.all(np.diff(t) > 0)
    client.close()


def test_a_resumed_watch_of_a_job_that_ended_before_a_restart_gets_its_terminal_state(start_daemon):
    # The restarted daemon knows only the ended job's terminal state; it answers a watch that
    # resumes the job's attempt (after_seq >= 1) with an empty stream, and the client then asks
    # from the start.
    port = free_port()
    d = start_daemon("--workers", "1", "--threads-per-job", "1", listen="127.0.0.1:{}".format(port))
    with Client(d.address) as client:
        job = client.submit(QUICK, set={"run.end_time": 0.02})
        events = list(client.watch(job))
        assert is_terminal(events[-1]) and len(events) > 3
        rc, log = d.stop()
        assert rc == 0, log[-3000:]
        d.restart()
        resumed = list(client.watch(job, after_seq=2, attempt=1))
        assert len(resumed) == 1 and is_terminal(resumed[0]), resumed
        assert resumed[0].state_change.state == SUCCEEDED and resumed[0].job_id == job.id
        assert list(client.watch(job)) == resumed


# --- plots ---------------------------------------------------------------------------------------------


def test_plot_gauges_from_a_result_file_and_from_a_job(client, quick_job, tmp_path):
    path = quick_job["path"]
    png = plot_gauges(str(path), tmp_path / "file.png")
    img = mpimg.imread(png)
    # 8 in wide, 2.5 in per gauge + 0.5 in, at 100 dpi: three gauges, three subplots.
    assert img.shape[:2] == (800, 800), img.shape
    assert png.stat().st_size > 20000
    assert img[..., :3].std() > 0.05, "a blank image"

    one = mpimg.imread(plot_gauges(path, tmp_path / "one.png", names=["g2"]))
    assert one.shape[:2] == (300, 800), one.shape
    # An expected crest adds its line and band (in C1, orange) to the same layout.
    band = mpimg.imread(plot_gauges(path, tmp_path / "band.png", names=["g2"], expected_crest=(0.0, "a_M", 0.3)))
    assert band.shape == one.shape
    orange = (band[..., 0] > 0.9) & (band[..., 1] > 0.4) & (band[..., 1] < 0.6) & (band[..., 2] < 0.2)
    assert orange.sum() > 100 and not ((one[..., 0] > 0.9) & (one[..., 1] > 0.4) & (one[..., 1] < 0.6)
                                        & (one[..., 2] < 0.2)).any()

    from_job = plot_gauges(quick_job["job"].id, tmp_path / "job.png", client=client)
    img2 = mpimg.imread(from_job)
    assert img2.shape == img.shape and img2[..., :3].std() > 0.05
    assert (tmp_path / "job.png").stat().st_size > 20000

    # The titles' numbers from a job are the file's summary (computed as the solver does).
    from_service, _ = results_module._gauges_of_job(quick_job["job"], client)
    from_file = read_result(path)["gauges"]
    assert sorted(from_service) == sorted(from_file)
    for name, (t, eta, attrs) in from_file.items():
        t2, eta2, attrs2 = from_service[name]
        assert np.array_equal(t, t2) and np.array_equal(eta, eta2)
        for key in ("max_crest", "min_trough", "arrival_time", "x"):
            assert attrs2[key] == attrs[key], (name, key, attrs2[key], attrs[key])

    with pytest.raises(KeyError):
        plot_gauges(path, tmp_path / "x.png", names=["g9"])


def test_sustained_crest_drops_splash_and_keeps_the_wave():
    t = np.arange(0.0, 1.0, 0.005)
    wave = 0.2 * np.exp(-((t - 0.5) / 0.1) ** 2)
    splash = wave.copy()
    splash[40:42] = 0.9  # a blob over the gauge for two samples (10 ms)
    splash[150] = np.nan  # a gap in the record
    assert results_module.sustained_crest(t, splash) == pytest.approx(0.2, abs=1e-3)
    assert np.nanmax(splash) == 0.9
    # A crest lasting longer than half the window survives: 25 ms of 0.9 is a crest.
    held = wave.copy()
    held[40:46] = 0.9
    assert results_module.sustained_crest(t, held) == 0.9
    assert np.isnan(results_module.sustained_crest(t, np.full_like(t, np.nan)))


def test_plot_gauges_computes_the_arrival_like_the_solver():
    t = np.array([0.0, 0.1, 0.2, 0.3])
    eta = np.array([0.01, 0.0105, 0.02, np.nan])
    s = results_module._summarise(t, eta, 0.005)
    # Samples 0.1 s apart are wider than the 25 ms window: the sustained crest is the raw one.
    assert s == {"max_crest": 0.02, "sustained_crest": 0.02, "min_trough": 0.01, "arrival_time": 0.2}
    assert results_module._summarise(t, np.array([0.0, 0.001, -0.001, 0.0]), 0.005)["arrival_time"] == -1.0
    assert results_module._arrival_threshold(0.02) == 0.005 and results_module._arrival_threshold(0.002) == 1e-3


# --- authentication and transport ------------------------------------------------------------------

TOKENS = {"alice": "alice-token-31f0", "bob": "bob-token-9c2d"}


def test_token_from_argument_env_and_file(start_daemon, no_client_env, tmp_path):
    env = no_client_env
    d = start_daemon(config={"users": [{"name": n, "token_sha256": token_sha256(t), "admin": False}
                                       for n, t in TOKENS.items()]})
    env.setenv("LANDSLIDE_SERVER", d.address)

    with pytest.raises(LandslideError) as e:
        list(Client().list())
    assert e.value.code == grpc.StatusCode.UNAUTHENTICATED, e.value

    env.setenv("LANDSLIDE_TOKEN", TOKENS["alice"])
    alice = Client()
    assert alice.server == d.address and alice.metadata == (("authorization", "Bearer " + TOKENS["alice"]),)
    job = alice.submit(QUICK, set={"run.end_time": 0.01})
    assert job.owner == "alice"
    assert [j.id for j in alice.list()] == [job.id]

    token_file = tmp_path / "token"
    token_file.write_text(TOKENS["bob"] + "\n")
    env.setenv("LANDSLIDE_TOKEN_FILE", str(token_file))
    assert [j.owner for j in Client().list()] == ["alice"], "LANDSLIDE_TOKEN wins over the file"
    env.delenv("LANDSLIDE_TOKEN")
    bob = Client()
    assert bob.token == TOKENS["bob"], "the file's first line, stripped"
    assert list(bob.list()) == []
    with pytest.raises(LandslideError) as e:
        bob.get(job)
    assert e.value.code == grpc.StatusCode.NOT_FOUND, "another user's job does not exist for bob"

    # An explicit token wins over the environment; a wrong one is refused.
    assert [j.id for j in Client(token=TOKENS["alice"]).list()] == [job.id]
    with pytest.raises(LandslideError) as e:
        Client(token="not-a-token").get(job)
    assert e.value.code == grpc.StatusCode.UNAUTHENTICATED

    assert alice.wait(job).state == SUCCEEDED
    alice.delete(job)


@pytest.mark.skipif(shutil.which("openssl") is None, reason="needs openssl to make a test certificate")
def test_tls_with_root_certs(start_daemon, tmp_path):
    cert, key = tmp_path / "server.crt", tmp_path / "server.key"
    subprocess.run(["openssl", "req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1",
                    "-nodes", "-days", "1", "-subj", "/CN=localhost", "-addext",
                    "subjectAltName=IP:127.0.0.1,DNS:localhost", "-keyout", str(key), "-out", str(cert)],
                   check=True, capture_output=True)
    d = start_daemon(config={"tls": {"cert": str(cert), "key": str(key)}})
    with Client(d.address, root_certs=cert) as c:
        assert c.tls
        assert c.validate(QUICK).valid
    with Client(d.address, root_certs=cert.read_bytes()) as c:
        assert c.screen(slide_speed=5, slide_thickness=0.15, slide_volume=0.06, water_depth=0.3,
                        slope_angle_deg=45).max_amplitude > 0
    with Client(d.address, timeout=5) as plain:
        with pytest.raises(LandslideError) as e:
            plain.validate(QUICK)
        assert e.value.code == grpc.StatusCode.UNAVAILABLE, e.value


def test_scenario_types_are_checked():
    with pytest.raises(TypeError):
        load_scenario(42)
    assert isinstance(load_scenario(QUICK), scenario_pb2.Scenario)
