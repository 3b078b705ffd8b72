"""SubmitJob's request_id: the same id from the same user returns the existing job unchanged;
another id, or another user, makes a new job."""
from concurrent.futures import ThreadPoolExecutor

import grpc
import pytest

from jobtools import (CANCELLED, QUEUED, RUNNING, as_user, cancel, get, is_state, list_all, scene, stub,
                      submit, users_config, watch)

ALICE, BOB = as_user("alice"), as_user("bob")


@pytest.fixture
def st(start_daemon):
    # One worker and long jobs: nothing ends while a test runs.
    return stub(start_daemon(config=users_config(workers=1, threads_per_job=1)))


def test_same_request_id_returns_the_same_job(st):
    first = submit(st, scene("long"), ALICE, request_id="run-1", labels={"try": "1"})
    again = submit(st, scene("long"), ALICE, request_id="run-1", labels={"try": "2"}, priority=7)
    assert again.id == first.id
    assert dict(again.labels) == {"try": "1"} and again.priority == 0, "the existing job, unchanged"
    assert again.request_id == "run-1"
    other = submit(st, scene("long"), ALICE, request_id="run-2")
    assert other.id != first.id
    assert sorted(j.id for j in list_all(st, ALICE)[0]) == sorted([first.id, other.id])


def test_no_request_id_means_no_deduplication(st):
    a = submit(st, scene("long"), ALICE)
    b = submit(st, scene("long"), ALICE)
    assert a.id != b.id


def test_same_request_id_from_another_user_is_another_job(st):
    alices = submit(st, scene("long"), ALICE, request_id="shared-id")
    bobs = submit(st, scene("long"), BOB, request_id="shared-id")
    assert bobs.id != alices.id
    assert alices.owner == "alice" and bobs.owner == "bob"
    assert submit(st, scene("long"), BOB, request_id="shared-id").id == bobs.id
    assert submit(st, scene("long"), ALICE, request_id="shared-id").id == alices.id


def test_concurrent_retries_make_one_job(st):
    with ThreadPoolExecutor(20) as pool:
        ids = set(pool.map(lambda _: submit(st, scene("long"), ALICE, request_id="racy").id, range(20)))
    assert len(ids) == 1, ids
    assert [j.id for j in list_all(st, ALICE)[0]] == list(ids)


def test_same_request_id_after_the_job_ended_returns_it(st):
    job = submit(st, scene("long"), ALICE, request_id="ended")
    assert get(st, job.id, ALICE).state in (QUEUED, RUNNING)
    cancel(st, job.id, ALICE)
    w = watch(st, job.id, ALICE)
    assert is_state(w[-1], CANCELLED)
    again = submit(st, scene("long"), ALICE, request_id="ended")
    assert again.id == job.id and again.state == CANCELLED


def test_request_id_is_checked(st):
    for bad in ("x" * 129, "tab\there", "caf\u00e9"):
        with pytest.raises(grpc.RpcError) as e:
            submit(st, scene("quick"), ALICE, request_id=bad)
        assert e.value.code() == grpc.StatusCode.INVALID_ARGUMENT, bad
        assert "request_id" in e.value.details(), e.value.details()
    assert submit(st, scene("quick"), ALICE, request_id="y" * 128).request_id == "y" * 128
