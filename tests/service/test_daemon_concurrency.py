"""Many clients at once on tiny jobs: submits, watchers, gauge followers, cancels, deletes,
lists and downloads racing each other, then a drain. Cheap enough to run against the TSan build
of the daemon (ctest: python.daemon_concurrency, in every preset), where any data race in the
daemon's own code stops it (halt_on_error) and fails the test."""
from concurrent.futures import ThreadPoolExecutor

import grpc

from jobtools import (CANCELLED, SUCCEEDED, TERMINAL, as_user, cancel, delete, get, list_all, read_gauges,
                      read_result, scene, stub, submit, users_config, watch)

USERS = ("alice", "bob", "ops")


def test_clients_racing_on_tiny_jobs(start_daemon):
    d = start_daemon(config=users_config(workers=2, threads_per_job=1))
    st = stub(d)
    tiny = scene("quick", end_time=0.004)
    jobs = [(u, submit(st, tiny, as_user(u), labels={"k": str(i % 3)}).id) for i, u in enumerate(USERS * 3)]

    def watcher(args):
        user, job = args
        events = watch(st, job, as_user(user))
        return [e.SerializeToString() for e in events]

    def gauges(args):
        user, job = args
        t, _, _ = read_gauges(st, job, md=as_user(user), follow=True)
        return len(t)

    def churn(i):
        user, job = jobs[i % len(jobs)]
        md = as_user(user)
        if i % 9 == 4:
            try:
                cancel(st, job, md)
            except grpc.RpcError as e:
                assert e.code() == grpc.StatusCode.FAILED_PRECONDITION, e  # it had ended
        list_all(st, as_user("ops"), page_size=2)
        return get(st, job, md).state

    with ThreadPoolExecutor(max_workers=24) as pool:
        seen = [pool.submit(watcher, jobs[i % len(jobs)]) for i in range(3 * len(jobs))]
        followed = [pool.submit(gauges, j) for j in jobs]
        states = [pool.submit(churn, i) for i in range(36)]
        sequences = [f.result() for f in seen]
        counts = [f.result() for f in followed]
        for f in states:
            f.result()

    # Watchers of one job saw the same bytes.
    for k in range(len(jobs)):
        assert sequences[k] == sequences[k + len(jobs)] == sequences[k + 2 * len(jobs)]
    finals = {job: get(st, job, as_user(user)) for user, job in jobs}
    assert all(j.state in TERMINAL for j in finals.values()), finals
    for (user, job), n in zip(jobs, counts):
        if finals[job].state == SUCCEEDED:
            assert n >= 1
            header, data, _ = read_result(st, job, as_user(user))
            assert header.size_bytes == len(data) > 0
    done = [(u, j) for u, j in jobs if finals[j].state in (SUCCEEDED, CANCELLED)]
    with ThreadPoolExecutor(max_workers=8) as pool:
        list(pool.map(lambda uj: delete(st, uj[1], as_user(uj[0])), done))
    assert len(list_all(st, as_user("ops"))[0]) == len(jobs) - len(done)
    rc, log = d.stop()
    assert rc == 0, log[-4000:]
    assert "ThreadSanitizer" not in log and "AddressSanitizer" not in log, log[-8000:]
