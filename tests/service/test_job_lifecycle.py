"""A job's whole life against a real daemon: SubmitJob, WatchJob, GetJob, StreamGauges,
GetResult and ListJobs (docs/daemon.md, "Jobs").

Two jobs run once for the module: quick.yaml (3 gauges, 61 samples) and a dense variant
(200 gauges, 1201 samples: more than one gauge batch, a result file of several MiB).
"""
import math
import os
from types import SimpleNamespace

import grpc
import h5py
import pytest

from jobtools import (CANCELLED, HDF5_MAGIC, JOB_ID, QUEUED, RUNNING, SUCCEEDED, Watch, bits, cancel,
                      check_sequence, dense_scene, expected_samples, get, is_state, job_dir, list_all,
                      list_jobs, progress_events, read_gauges, read_result, rpc_error, scene, sha256_hex, stub,
                      submit, watch)
from landslide.v1 import service_pb2

MiB = 1 << 20


@pytest.fixture(scope="module")
def d(start_module_daemon):
    return start_module_daemon("--workers", "2", "--threads-per-job", "1")


@pytest.fixture(scope="module")
def jobs(d):
    st = stub(d)
    out = {}
    for key, scenario in (("quick", scene("quick")), ("dense", dense_scene())):
        submitted = submit(st, scenario, labels={"suite": "lifecycle", "scene": key})
        out[key] = SimpleNamespace(scenario=scenario, submitted=submitted)
    for job in out.values():
        # Blocks until the job's terminal event: the stream is the synchronisation.
        job.events = watch(st, job.submitted.id)
        job.final = get(st, job.submitted.id)
    return out


def test_submit_answers_the_new_job(d, jobs):
    quick = jobs["quick"]
    j = quick.submitted
    assert JOB_ID.match(j.id), j.id
    # docs/daemon.md does not say which: the daemon answers after dispatching, so a job that found
    # a free worker is already RUNNING (one that waits is QUEUED: test_list_jobs_...).
    assert j.state in (QUEUED, RUNNING)
    assert j.attempt == 1
    assert j.name == "quick"
    assert j.owner == "local"
    assert dict(j.labels) == {"suite": "lifecycle", "scene": "quick"}
    assert j.priority == 0
    assert j.created.ToNanoseconds() > 0
    assert j.result_bytes == 0 and not j.error
    assert not j.HasField("scenario"), "the scenario comes only with GetJob(include_scenario)"
    report = stub(d).ValidateScenario(service_pb2.ValidateScenarioRequest(scenario=quick.scenario), timeout=30)
    assert j.estimate.total_particles == report.estimate.total_particles > 0
    assert jobs["dense"].submitted.id != j.id


@pytest.mark.parametrize("key", ["quick", "dense"])
def test_watch_sees_the_whole_life(jobs, key):
    job = jobs[key]
    events = job.events
    check_sequence(events, job.submitted.id, attempt=1)
    assert is_state(events[0], QUEUED), events[0]
    assert is_state(events[1], RUNNING), events[1]
    assert is_state(events[-1], SUCCEEDED), events[-1]
    kinds = [e.WhichOneof("kind") for e in events]
    assert "state_change" not in kinds[2:-1], "no state change between RUNNING and the end"
    progress = progress_events(events)
    assert progress, "no progress event"
    end_time = job.scenario.run.end_time
    for p in progress:
        assert 0.0 <= p.fraction <= 1.0, p
        assert p.fraction == pytest.approx(min(1.0, p.sim_time / end_time), abs=1e-6), p
        assert p.dt > 0 and p.step >= 0 and p.wall_seconds >= 0, p
    # Increasing; equal neighbours are allowed: the solver reports the last step once more at
    # the end, which repeats a periodic report that happened to fall on that step.
    sim_times = [p.sim_time for p in progress]
    assert sim_times == sorted(sim_times) and sim_times[-1] > sim_times[0], sim_times
    assert len(set(sim_times)) >= len(sim_times) - 1, sim_times
    steps = [p.step for p in progress]
    assert steps == sorted(steps) and steps[-1] > steps[0], steps
    assert progress[-1].sim_time >= end_time - 1e-9 and progress[-1].fraction == pytest.approx(1.0, abs=1e-9)
    walls = [p.wall_seconds for p in progress]
    assert walls == sorted(walls)
    summaries = [e.summary for e in events if e.WhichOneof("kind") == "summary"]
    assert summaries, "no summary event (one comes at the end)"
    assert sorted(g.gauge for g in summaries[-1].gauges) == sorted(g.name for g in job.scenario.gauges)


def test_watch_resumes_after_seq(d, jobs):
    job = jobs["quick"]
    st = stub(d)
    full = [e.SerializeToString() for e in job.events]
    for after in sorted({1, 2, len(full) // 2, len(full) - 1}):
        again = watch(st, job.submitted.id, after_seq=after)
        assert [e.SerializeToString() for e in again] == full[after:], after
    # The current attempt named explicitly is the same as 0.
    assert [e.SerializeToString() for e in watch(st, job.submitted.id, attempt=1)] == full


def test_a_late_watcher_replays_identical_events(d, jobs):
    job = jobs["quick"]
    again = watch(stub(d), job.submitted.id)
    assert [e.SerializeToString() for e in again] == [e.SerializeToString() for e in job.events]


def test_get_job_after_success(d, jobs):
    job = jobs["quick"]
    j = job.final
    assert j.id == job.submitted.id
    assert j.state == SUCCEEDED
    assert j.attempt == 1
    assert j.result_bytes > 0
    assert j.progress.fraction == pytest.approx(1.0, abs=1e-9)
    assert j.progress.sim_time >= job.scenario.run.end_time
    assert not j.error
    assert j.created.ToNanoseconds() <= j.started.ToNanoseconds() <= j.finished.ToNanoseconds()
    assert j.started.ToNanoseconds() > 0
    assert dict(j.labels) == dict(job.submitted.labels)
    assert not j.HasField("scenario")
    with_scenario = get(stub(d), j.id, include_scenario=True)
    assert with_scenario.scenario == job.scenario


def test_stream_gauges_complete(d, jobs):
    job = jobs["quick"]
    t, series, _ = read_gauges(stub(d), job.submitted.id)
    assert sorted(series) == ["g1", "g2", "g3"]
    si, end_time = job.scenario.run.sample_interval, job.scenario.run.end_time
    assert abs(len(t) - expected_samples(job.scenario)) <= 1, len(t)
    assert all(len(eta) == len(t) for eta in series.values())
    assert 0.0 <= t[0] < si
    assert abs(t[-1] - end_time) < si
    gaps = [b - a for a, b in zip(t, t[1:])]
    assert all(0.5 * si < g < 1.5 * si for g in gaps), (min(gaps), max(gaps))
    assert all(math.isfinite(v) for eta in series.values() for v in eta)
    # The summary sent at the end holds the extremes of the series.
    summary = [e.summary for e in job.events if e.WhichOneof("kind") == "summary"][-1]
    for g in summary.gauges:
        assert g.max_crest == pytest.approx(max(series[g.gauge]), rel=1e-9, abs=1e-12), g
        assert g.min_trough == pytest.approx(min(series[g.gauge]), rel=1e-9, abs=1e-12), g


def test_stream_gauges_subset_and_offset(d, jobs):
    st = stub(d)
    job_id = jobs["quick"].submitted.id
    t, series, _ = read_gauges(st, job_id)
    t2, only_g2, _ = read_gauges(st, job_id, gauges=["g2"], after_sample=10)
    assert list(only_g2) == ["g2"]
    assert bits(t2) == bits(t[10:])
    assert bits(only_g2["g2"]) == bits(series["g2"][10:])
    _, two, _ = read_gauges(st, job_id, gauges=["g3", "g1"])
    assert sorted(two) == ["g1", "g3"]
    assert bits(two["g1"]) == bits(series["g1"]) and bits(two["g3"]) == bits(series["g3"])
    t_end, _, _ = read_gauges(st, job_id, after_sample=len(t))
    assert t_end == []


def test_stream_gauges_follow_on_an_ended_job_ends(d, jobs):
    st = stub(d)
    job_id = jobs["quick"].submitted.id
    t, series, _ = read_gauges(st, job_id)
    t_follow, series_follow, _ = read_gauges(st, job_id, follow=True, timeout=60)
    assert bits(t_follow) == bits(t)
    assert {k: bits(v) for k, v in series_follow.items()} == {k: bits(v) for k, v in series.items()}


def test_stream_gauges_unknown_gauge_is_invalid(d, jobs):
    e = rpc_error(read_gauges, stub(d), jobs["quick"].submitted.id, gauges=["g1", "no_such_gauge"])
    assert e.code() == grpc.StatusCode.INVALID_ARGUMENT
    assert "no_such_gauge" in e.details()


def test_gauge_batches_hold_at_most_1000_samples(d, jobs):
    job = jobs["dense"]
    t, series, batches = read_gauges(stub(d), job.submitted.id)  # checks ≤ 1000 and first_sample
    assert abs(len(t) - expected_samples(job.scenario)) <= 1, len(t)
    assert len(batches) >= 2
    assert sorted(series) == sorted(g.name for g in job.scenario.gauges)
    assert all(a < b for a, b in zip(t, t[1:]))


@pytest.mark.parametrize("key", ["quick", "dense"])
def test_result_is_the_hdf5_file_with_the_streamed_gauges(d, jobs, key, tmp_path):
    job = jobs[key]
    st = stub(d)
    header, data, sizes = read_result(st, job.submitted.id)
    assert header.size_bytes == len(data) == job.final.result_bytes
    assert header.sha256 == sha256_hex(data)
    assert header.filename.endswith(".h5"), header.filename
    assert all(0 < s <= MiB for s in sizes), sizes
    assert len(sizes) >= math.ceil(len(data) / MiB)
    if key == "dense":
        assert len(data) > MiB, "the dense result should need several chunks"
    assert data.startswith(HDF5_MAGIC)
    with open(os.path.join(job_dir(d, job.submitted.id), "result.h5"), "rb") as f:
        assert sha256_hex(f.read()) == header.sha256, "GetResult serves <data-dir>/jobs/<id>/result.h5"
    path = tmp_path / "result.h5"
    path.write_bytes(data)
    t, series, _ = read_gauges(st, job.submitted.id)
    with h5py.File(path, "r") as f:
        assert sorted(f["gauges"]) == sorted(series)
        for name, eta in series.items():
            assert bits(f["gauges"][name]["eta"][:].tolist()) == bits(eta), name
            assert bits(f["gauges"][name]["t"][:].tolist()) == bits(t), name


def test_result_before_success_is_a_failed_precondition(start_daemon):
    d = start_daemon("--workers", "1", "--threads-per-job", "1")
    st = stub(d)
    running = submit(st, scene("long"))
    w = Watch(st, running.id)
    w.until(lambda e: is_state(e, RUNNING), "RUNNING")
    queued = submit(st, scene("quick"))
    for job_id in (running.id, queued.id):
        e = rpc_error(read_result, st, job_id)
        assert e.code() == grpc.StatusCode.FAILED_PRECONDITION, (job_id, e)
    w.cancel()


def test_list_jobs_newest_first_paged_and_filtered(start_daemon):
    d = start_daemon("--workers", "1", "--threads-per-job", "1")
    st = stub(d)
    a = submit(st, scene("long"), labels={"team": "a", "kind": "long"})
    w = Watch(st, a.id)
    w.until(lambda e: is_state(e, RUNNING), "RUNNING")  # one worker: b and c stay queued
    b = submit(st, scene("quick"), labels={"team": "b"})
    c = submit(st, scene("quick"), labels={"team": "a"})
    assert b.state == QUEUED and c.state == QUEUED, "no worker free: the answer is QUEUED"
    assert cancel(st, c.id).state == CANCELLED

    def ids(jobs):
        return [j.id for j in jobs]

    everything = list_jobs(st)
    assert ids(everything.jobs) == [c.id, b.id, a.id]
    assert [j.state for j in everything.jobs] == [CANCELLED, QUEUED, RUNNING]
    assert not everything.next_page_token

    first = list_jobs(st, page_size=1)
    assert ids(first.jobs) == [c.id] and first.next_page_token
    paged, pages = list_all(st, page_size=1)
    assert ids(paged) == [c.id, b.id, a.id]
    assert pages == 3, "the last page (the third) has an empty next_page_token"
    two, pages = list_all(st, page_size=2)
    assert ids(two) == [c.id, b.id, a.id] and pages == 2

    def listed(**fields):
        return ids(list_all(st, **fields)[0])

    assert listed(states=[QUEUED]) == [b.id]
    assert listed(states=[RUNNING]) == [a.id]
    assert listed(states=[CANCELLED]) == [c.id]
    assert listed(states=[SUCCEEDED]) == []
    assert listed(states=[QUEUED, RUNNING]) == [b.id, a.id]
    assert listed(states=[QUEUED, CANCELLED], page_size=1) == [c.id, b.id]
    assert listed(labels={"team": "a"}) == [c.id, a.id]
    assert listed(labels={"team": "a", "kind": "long"}) == [a.id]
    assert listed(labels={"team": "z"}) == []
    assert listed(labels={"kind": "long"}, states=[QUEUED]) == []
    assert listed(labels={"team": "a"}, states=[RUNNING, CANCELLED], page_size=1) == [c.id, a.id]
    w.cancel()
