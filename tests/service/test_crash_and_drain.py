"""Crash safety (docs/daemon.md, "Crash safety"): kill -9 mid-run and restart on the same data
directory, SIGTERM drain, max_attempts, and what a restarted daemon says about ended jobs.

The runs use long.yaml cut to 0.6 s simulated (about 6 s on one thread): long enough to be
interrupted after the checkpoints at 0.1 and 0.2 s, short enough to finish twice.
"""
import signal

import grpc
import pytest

from jobtools import (FAILED, QUEUED, RUNNING, SUCCEEDED, Watch, bits, check_sequence,
                      expected_samples, get, is_state, is_terminal, progress_events, read_gauges, read_result,
                      scene, stub, submit, watch)

END = 0.6
DAEMON_ARGS = ("--workers", "2", "--threads-per-job", "1")


def is_progress_at(sim_time):
    return lambda e: e.WhichOneof("kind") == "progress" and e.progress.sim_time >= sim_time


def progress_after_last_running(events):
    last_running = max(i for i, e in enumerate(events) if is_state(e, RUNNING))
    return progress_events(events[last_running:])


def test_kill_9_mid_run_resumes_from_the_checkpoint_bit_for_bit(start_daemon):
    d = start_daemon(*DAEMON_ARGS)
    st = stub(d)
    scenario = scene("long", end_time=END)
    job = submit(st, scenario)
    w = Watch(st, job.id)
    w.until(is_progress_at(0.25), "progress at sim_time >= 0.25")  # checkpoints 0.1 and 0.2 are written
    assert all(e.attempt == 1 for e in w.events)
    w.cancel()
    assert d.kill() == -signal.SIGKILL

    d.restart()
    st = stub(d)
    j = get(st, job.id)
    assert j.attempt == 2, j
    assert j.state in (QUEUED, RUNNING), j
    # The uninterrupted run of the same scenario, same daemon options.
    reference = submit(st, scenario)

    events = watch(st, job.id)
    check_sequence(events, job.id, attempt=2)
    assert is_state(events[0], QUEUED) and is_state(events[1], RUNNING), events[:2]
    assert is_state(events[-1], SUCCEEDED), events[-1]
    progress = progress_events(events)
    assert progress and progress[0].sim_time >= 0.2 - 1e-9, "attempt 2 resumes from the 0.2 s checkpoint: {}".format(
        progress[:1])
    assert any(e.WhichOneof("kind") == "warning" for e in events), "no warning about the resume"

    # A client that last saw attempt 1 gets attempt 2 replayed from seq 1.
    stale = watch(st, job.id, attempt=1, after_seq=len(w.events))
    assert [e.SerializeToString() for e in stale] == [e.SerializeToString() for e in events]

    ref_events = watch(st, reference.id)
    check_sequence(ref_events, reference.id, attempt=1)
    assert is_state(ref_events[-1], SUCCEEDED)
    final = get(st, job.id)
    assert final.state == SUCCEEDED and final.attempt == 2, final

    t, series, _ = read_gauges(st, job.id)
    t_ref, series_ref, _ = read_gauges(st, reference.id)
    assert abs(len(t_ref) - expected_samples(scenario)) <= 1, len(t_ref)
    assert len(t) == len(t_ref)
    assert bits(t) == bits(t_ref), "sample times differ after the resume"
    assert sorted(series) == sorted(series_ref) == sorted(g.name for g in scenario.gauges)
    for name in series_ref:
        assert bits(series[name]) == bits(series_ref[name]), name


def test_a_job_that_ended_before_a_restart_answers_its_terminal_state(start_daemon):
    d = start_daemon(*DAEMON_ARGS)
    st = stub(d)
    job = submit(st, scene("quick"))
    assert is_state(watch(st, job.id)[-1], SUCCEEDED)
    t, series, _ = read_gauges(st, job.id)
    header, data, _ = read_result(st, job.id)
    rc, log = d.stop()
    assert rc == 0, log

    d.restart()
    st = stub(d)
    events = watch(st, job.id)
    assert len(events) == 1, events
    assert is_state(events[0], SUCCEEDED) and events[0].job_id == job.id, events[0]
    j = get(st, job.id)
    assert j.state == SUCCEEDED and j.attempt == 1 and j.result_bytes == len(data)
    t2, series2, _ = read_gauges(st, job.id)
    assert bits(t2) == bits(t)
    assert {k: bits(v) for k, v in series2.items()} == {k: bits(v) for k, v in series.items()}
    header2, data2, _ = read_result(st, job.id)
    assert header2.sha256 == header.sha256 and data2 == data


def test_a_job_interrupted_max_attempts_times_fails(start_daemon):
    d = start_daemon(config={"workers": 1, "threads_per_job": 1, "limits": {"max_attempts": 1}})
    st = stub(d)
    job = submit(st, scene("long"))
    w = Watch(st, job.id)
    w.until(is_progress_at(0.0), "a progress event")
    w.cancel()
    d.kill()

    d.restart()
    st = stub(d)
    events = watch(st, job.id)
    assert is_state(events[-1], FAILED), events[-1]
    assert "interrupted" in events[-1].state_change.reason, events[-1]
    j = get(st, job.id)
    assert j.state == FAILED, j
    assert "interrupted" in j.error, j.error


def test_sigterm_drains_and_the_job_resumes_on_restart(start_daemon):
    d = start_daemon("--workers", "1", "--threads-per-job", "1")
    st = stub(d)
    scenario = scene("long", end_time=END)
    job = submit(st, scenario)
    w = Watch(st, job.id)
    last = w.until(lambda e: e.WhichOneof("kind") == "progress" and e.progress.sim_time > 0, "a progress event")
    waiting = submit(st, scene("quick"))  # one worker: this one stays queued
    assert get(st, waiting.id).state == QUEUED

    d.terminate()
    with pytest.raises(grpc.RpcError) as e:
        w.to_end()
    # gRPC may surface the server's shutdown as either code, depending on who closes first.
    assert e.value.code() in (grpc.StatusCode.UNAVAILABLE, grpc.StatusCode.CANCELLED), e.value
    assert not any(is_terminal(ev) for ev in w.events), "a drained job must not end: {}".format(w.events[-3:])
    rc = d.wait(timeout=20)
    assert rc == 0, d.log()[-4000:]

    d.restart()
    st = stub(d)
    j = get(st, job.id)
    assert j.state in (QUEUED, RUNNING), j
    assert get(st, waiting.id).state in (QUEUED, RUNNING)
    events = watch(st, job.id)
    check_sequence(events, job.id)
    assert is_state(events[-1], SUCCEEDED), events[-1]
    resumed = progress_after_last_running(events)
    assert resumed and resumed[0].sim_time >= last.progress.sim_time, (
        "resumed from the drain checkpoint, not from the start: {} < {}".format(
            resumed[:1], last.progress.sim_time))
    final = get(st, job.id)
    assert final.state == SUCCEEDED and final.progress.fraction == pytest.approx(1.0, abs=1e-9)
    t, series, _ = read_gauges(st, job.id)
    assert abs(len(t) - expected_samples(scenario)) <= 1, len(t)
    assert all(a < b for a, b in zip(t, t[1:])), "samples repeated or lost across the drain"
    si = scenario.run.sample_interval
    assert all(0.5 * si < b - a < 1.5 * si for a, b in zip(t, t[1:]))
    assert all(len(v) == len(t) for v in series.values())
    # The queued job was kept too and runs after it.
    assert is_state(watch(st, waiting.id)[-1], SUCCEEDED)
