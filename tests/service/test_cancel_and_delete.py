"""CancelJob, DeleteJob and the queue order (docs/daemon.md, "Jobs")."""
import os
import time

import grpc
import h5py

from jobtools import (CANCELLED, HDF5_MAGIC, QUEUED, RUNNING, SERVING, SUCCEEDED, Watch, bits, cancel,
                      check_sequence, delete, expected_samples, get, health, is_state, job_dir, list_all,
                      read_gauges, read_result, rpc_error, scene, sha256_hex, stub, submit, watch)
from landslide.v1 import service_pb2

ONE_WORKER = ("--workers", "1", "--threads-per-job", "1")
# jobs.progress_interval_s defaults to 0.5 s; a cancel must land within one. Generous bound.
CANCEL_BOUND_S = 10


def first_progress(e):
    """A progress report from a run under way (the first one, at step 0, comes at the start)."""
    return e.WhichOneof("kind") == "progress" and e.progress.sim_time >= 0.05


def start_running(st, scenario, **fields):
    """Submit and block on the job's RUNNING event; returns (job, open Watch)."""
    job = submit(st, scenario, **fields)
    w = Watch(st, job.id)
    w.until(lambda e: is_state(e, RUNNING), "RUNNING")
    return job, w


def test_cancel_a_running_job(start_daemon, tmp_path):
    d = start_daemon(*ONE_WORKER)
    st = stub(d)
    scenario = scene("long")
    job, w = start_running(st, scenario)
    w.until(first_progress, "progress at sim_time >= 0.05")
    started = time.monotonic()
    answer = cancel(st, job.id)
    assert answer.id == job.id and answer.state in (RUNNING, CANCELLED), answer
    events = w.to_end()
    assert time.monotonic() - started < CANCEL_BOUND_S
    check_sequence(events, job.id, attempt=1)
    assert is_state(events[-1], CANCELLED), events[-1]

    j = get(st, job.id)
    assert j.state == CANCELLED
    assert 0 < j.progress.sim_time < scenario.run.end_time
    assert "local" in j.error, "a cancelled job says who cancelled it: {!r}".format(j.error)
    assert j.finished.ToNanoseconds() >= j.started.ToNanoseconds() > 0
    e = rpc_error(cancel, st, job.id)
    assert e.code() == grpc.StatusCode.FAILED_PRECONDITION, e

    # What it had is kept and served: a partial result and the samples so far.
    t, series, _ = read_gauges(st, job.id)
    assert 0 < len(t) < expected_samples(scenario)
    assert t[-1] <= j.progress.sim_time + scenario.run.sample_interval
    header, data, _ = read_result(st, job.id)
    assert data.startswith(HDF5_MAGIC) and header.size_bytes == len(data) and header.sha256 == sha256_hex(data)
    path = tmp_path / "partial.h5"
    path.write_bytes(data)
    with h5py.File(path, "r") as f:
        for name, eta in series.items():
            assert bits(f["gauges"][name]["eta"][:].tolist()) == bits(eta), name


def test_cancel_a_queued_job(start_daemon):
    d = start_daemon(*ONE_WORKER)
    st = stub(d)
    running, w = start_running(st, scene("long"))
    queued = submit(st, scene("quick"))
    assert get(st, queued.id).state == QUEUED
    answer = cancel(st, queued.id)
    assert answer.state == CANCELLED, "a queued job ends CANCELLED at once: {}".format(answer)
    events = watch(st, queued.id)
    check_sequence(events, queued.id)
    assert is_state(events[0], QUEUED) and is_state(events[-1], CANCELLED), events
    assert not any(is_state(e, RUNNING) for e in events)
    j = get(st, queued.id)
    assert j.state == CANCELLED and not j.started.ToNanoseconds()
    assert rpc_error(cancel, st, queued.id).code() == grpc.StatusCode.FAILED_PRECONDITION
    assert rpc_error(read_result, st, queued.id).code() == grpc.StatusCode.FAILED_PRECONDITION
    assert get(st, running.id).state == RUNNING, "cancelling one job leaves the others alone"
    cancel(st, running.id)
    assert is_state(w.to_end()[-1], CANCELLED)


def test_highest_priority_first_then_oldest(start_daemon):
    d = start_daemon(*ONE_WORKER)
    st = stub(d)
    blocker, w = start_running(st, scene("long"))
    low = submit(st, scene("long"), priority=-5)
    normal = submit(st, scene("long"))
    high_old = submit(st, scene("long"), priority=5)
    high_new = submit(st, scene("long"), priority=5)
    order = []
    current, watching = blocker, w
    for expected in (high_old, high_new, normal, low):
        cancel(st, current.id)
        assert is_state(watching.to_end()[-1], CANCELLED)
        # The next job to start is the one the rules name; block on its RUNNING event.
        nxt = Watch(st, expected.id)
        nxt.until(lambda e: is_state(e, RUNNING), "RUNNING of priority {}".format(expected.priority))
        waiting = [j for j in (high_old, high_new, normal, low) if j.id not in order and j.id != expected.id]
        assert all(get(st, j.id).state == QUEUED for j in waiting), "two jobs running with one worker"
        order.append(expected.id)
        current, watching = expected, nxt
    cancel(st, current.id)
    watching.to_end()


def test_delete_a_finished_job_removes_record_and_directory(start_daemon):
    d = start_daemon(*ONE_WORKER)
    st = stub(d)
    job = submit(st, scene("quick"))
    assert is_state(watch(st, job.id)[-1], SUCCEEDED)
    directory = job_dir(d, job.id)
    assert os.path.isfile(os.path.join(directory, "result.h5"))
    assert isinstance(delete(st, job.id), service_pb2.DeleteJobResponse)
    assert not os.path.exists(directory)
    for call in (lambda: get(st, job.id), lambda: watch(st, job.id), lambda: read_gauges(st, job.id),
                 lambda: read_result(st, job.id), lambda: cancel(st, job.id), lambda: delete(st, job.id)):
        assert rpc_error(call).code() == grpc.StatusCode.NOT_FOUND
    assert job.id not in [j.id for j in list_all(st)[0]]


def test_delete_a_running_job_cancels_it_first(start_daemon):
    d = start_daemon(*ONE_WORKER)
    st = stub(d)
    job, w = start_running(st, scene("long"))
    w.until(first_progress, "progress at sim_time >= 0.05")
    queued = submit(st, scene("quick"))
    directory = job_dir(d, job.id)
    assert os.path.isdir(directory)
    delete(st, job.id)
    assert rpc_error(get, st, job.id).code() == grpc.StatusCode.NOT_FOUND
    # The open stream ends: with the cancel as its terminal event, or with an error, never a hang.
    try:
        events = w.to_end()
        assert is_state(events[-1], CANCELLED), events[-1]
    except grpc.RpcError as e:
        assert e.code() not in (grpc.StatusCode.DEADLINE_EXCEEDED, grpc.StatusCode.UNKNOWN,
                                grpc.StatusCode.INTERNAL), e
    # The worker is free again: the queued job runs, and by then the deleted job's files are gone
    # (the daemon may remove them once the cancelled run has stopped rather than before answering).
    wq = Watch(st, queued.id)
    wq.until(lambda e: is_state(e, RUNNING), "RUNNING of the queued job")
    assert not os.path.exists(directory)
    assert is_state(wq.to_end()[-1], SUCCEEDED)
    delete(st, queued.id)
    assert list_all(st)[0] == []
    assert health(d) == SERVING


def test_delete_a_queued_job(start_daemon):
    d = start_daemon(*ONE_WORKER)
    st = stub(d)
    running, w = start_running(st, scene("long"))
    queued = submit(st, scene("quick"))
    delete(st, queued.id)
    assert rpc_error(get, st, queued.id).code() == grpc.StatusCode.NOT_FOUND
    assert not os.path.exists(job_dir(d, queued.id))
    assert [j.id for j in list_all(st)[0]] == [running.id]
    w.cancel()
