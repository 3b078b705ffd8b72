"""Authentication and ownership with users in the config file (docs/daemon.md, "Authentication"):
alice and bob are users, ops is an admin."""
import grpc
import pytest

from conftest import bearer, token_sha256
from jobtools import (CANCELLED, RUNNING, SERVING, SUCCEEDED, TOKENS, Watch, as_user, cancel, delete, get,
                      health, is_state, list_all, list_jobs, read_gauges, read_result, rpc_error, scene, stub,
                      submit, users_config, watch)
from landslide.v1 import service_pb2

ALICE, BOB, OPS = as_user("alice"), as_user("bob"), as_user("ops")

# Every landslide.v1 call, as (name, call(stub, job_id, metadata)); streams are read to the end.
RPCS = [
    ("SubmitJob", lambda st, job_id, md: submit(st, scene("quick"), md)),
    ("GetJob", lambda st, job_id, md: get(st, job_id, md)),
    ("ListJobs", lambda st, job_id, md: list_jobs(st, md)),
    ("CancelJob", lambda st, job_id, md: cancel(st, job_id, md)),
    ("DeleteJob", lambda st, job_id, md: delete(st, job_id, md)),
    ("WatchJob", lambda st, job_id, md: watch(st, job_id, md)),
    ("StreamGauges", lambda st, job_id, md: read_gauges(st, job_id, md=md)),
    ("GetResult", lambda st, job_id, md: read_result(st, job_id, md)),
    ("ValidateScenario", lambda st, job_id, md: st.ValidateScenario(
        service_pb2.ValidateScenarioRequest(scenario=scene("quick")), metadata=md, timeout=30)),
    ("Screen", lambda st, job_id, md: st.Screen(service_pb2.ScreenRequest(
        slide_speed=5.0, slide_thickness=0.15, slide_volume=0.06, water_depth=0.3, slope_angle_deg=45),
        metadata=md, timeout=30)),
]
JOB_RPCS = [r for r in RPCS if r[0] not in ("SubmitJob", "ListJobs", "ValidateScenario", "Screen")]

BAD_CREDENTIALS = {
    "no token": None,
    "unknown token": bearer("not-a-token"),
    "empty token": (("authorization", "Bearer "),),
    "the stored hash": bearer(token_sha256(TOKENS["alice"])),
    "no Bearer scheme": (("authorization", TOKENS["alice"]),),
    "another header": (("x-token", TOKENS["alice"]),),
}


@pytest.fixture(scope="module")
def d(start_module_daemon):
    return start_module_daemon(config=users_config(workers=2, threads_per_job=1))


@pytest.fixture(scope="module")
def alice_job(d):
    """A SUCCEEDED job of alice's."""
    st = stub(d)
    job = submit(st, scene("quick"), ALICE, labels={"owner": "alice"})
    assert is_state(watch(st, job.id, ALICE)[-1], SUCCEEDED)
    return job


@pytest.mark.parametrize("how", BAD_CREDENTIALS, ids=str)
@pytest.mark.parametrize("name,call", RPCS, ids=[r[0] for r in RPCS])
def test_without_a_valid_token_every_call_is_unauthenticated(d, alice_job, name, call, how):
    e = rpc_error(call, stub(d), alice_job.id, BAD_CREDENTIALS[how])
    assert e.code() == grpc.StatusCode.UNAUTHENTICATED, (name, how, e)


def test_unauthenticated_calls_changed_nothing(d, alice_job):
    st = stub(d)
    j = get(st, alice_job.id, ALICE)
    assert j.state == SUCCEEDED
    assert [x.id for x in list_all(st, ALICE)[0]] == [alice_job.id], "an unauthenticated SubmitJob made a job"


def test_health_and_reflection_need_no_token(d):
    assert health(d) == SERVING
    info = d.channel.stream_stream("/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo")
    assert any(b"landslide.v1.LandslideService" in r for r in info(iter([b"\x3a\x00"]), timeout=10))


@pytest.mark.parametrize("name,call", JOB_RPCS, ids=[r[0] for r in JOB_RPCS])
def test_another_users_job_is_not_found(d, alice_job, name, call):
    st = stub(d)
    e = rpc_error(call, st, alice_job.id, BOB)
    assert e.code() == grpc.StatusCode.NOT_FOUND, (name, e)
    assert get(st, alice_job.id, ALICE).state == SUCCEEDED, "bob's call changed alice's job"


def test_admin_reads_alices_job(d, alice_job, tmp_path):
    st = stub(d)
    j = get(st, alice_job.id, OPS)
    assert j.owner == "alice" and j.state == SUCCEEDED
    assert is_state(watch(st, alice_job.id, OPS)[-1], SUCCEEDED)
    t, series, _ = read_gauges(st, alice_job.id, md=OPS)
    assert t and sorted(series) == ["g1", "g2", "g3"]
    t_alice, _, _ = read_gauges(st, alice_job.id, md=ALICE)
    assert t == t_alice
    header, data, _ = read_result(st, alice_job.id, OPS)
    assert header.size_bytes == len(data) == j.result_bytes > 0
    # Allowed, but the job has ended.
    assert rpc_error(cancel, st, alice_job.id, OPS).code() == grpc.StatusCode.FAILED_PRECONDITION


def test_admin_cancels_and_deletes_alices_job(d):
    st = stub(d)
    job = submit(st, scene("long"), ALICE)
    w = Watch(st, job.id, ALICE)
    w.until(lambda e: is_state(e, RUNNING), "RUNNING")
    cancel(st, job.id, OPS)
    assert is_state(w.to_end()[-1], CANCELLED)
    j = get(st, job.id, ALICE)
    assert j.state == CANCELLED
    assert "ops" in j.error, "a cancelled job says who cancelled it: {!r}".format(j.error)
    delete(st, job.id, OPS)
    assert rpc_error(get, st, job.id, ALICE).code() == grpc.StatusCode.NOT_FOUND


def test_list_jobs_shows_each_user_their_own(d, alice_job):
    st = stub(d)
    bobs = submit(st, scene("long"), BOB, labels={"owner": "bob"})
    try:
        def ids(md, **fields):
            return [j.id for j in list_all(st, md, **fields)[0]]

        assert alice_job.id in ids(ALICE) and bobs.id not in ids(ALICE)
        assert ids(BOB) == [bobs.id]
        assert ids(BOB, labels={"owner": "alice"}) == []
        everyone = ids(OPS)
        assert alice_job.id in everyone and bobs.id in everyone
        assert ids(OPS, labels={"owner": "alice"}) == [alice_job.id]
        assert all(j.owner == "bob" for j in list_all(st, BOB)[0])
    finally:
        delete(st, bobs.id, BOB)
