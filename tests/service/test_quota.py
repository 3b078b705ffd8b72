"""A burst of 200 concurrent submits against limits.max_active_jobs_per_user = 20."""
from concurrent.futures import ThreadPoolExecutor

import grpc

from jobtools import (QUEUED, RUNNING, SERVING, TERMINAL, delete, health, list_all, rpc_error, scene, stub,
                      submit)

QUOTA = 20
BURST = 200


def test_burst_of_submits_against_the_active_job_quota(start_daemon):
    d = start_daemon(config={"workers": 1, "threads_per_job": 1,
                             "limits": {"max_active_jobs_per_user": QUOTA}})
    st = stub(d)
    scenario = scene("long")  # ~30 s each: none ends during the burst

    def one(i):
        try:
            return grpc.StatusCode.OK, submit(st, scenario, labels={"burst": str(i)})
        except grpc.RpcError as e:
            return e.code(), e.details()

    with ThreadPoolExecutor(64) as pool:
        answers = list(pool.map(one, range(BURST)))
    codes = [c for c, _ in answers]
    unexpected = {c for c in codes} - {grpc.StatusCode.OK, grpc.StatusCode.RESOURCE_EXHAUSTED}
    assert not unexpected, [a for a in answers if a[0] in unexpected][:3]
    accepted = [job for c, job in answers if c == grpc.StatusCode.OK]
    assert len({j.id for j in accepted}) == len(accepted)
    assert health(d) == SERVING

    jobs = list_all(st, page_size=500)[0]
    assert sorted(j.id for j in jobs) == sorted(j.id for j in accepted), "every accepted job, nothing else"
    active = [j for j in jobs if j.state in (QUEUED, RUNNING)]
    ended = [j for j in jobs if j.state in TERMINAL]
    assert len(active) <= QUOTA, "more active jobs than the quota"
    assert QUOTA <= len(accepted) <= QUOTA + len(ended), (len(accepted), len(ended))

    # One more: refused at the quota (the usual case: no 30 s job ended during the burst).
    if len(active) == QUOTA:
        assert rpc_error(submit, st, scenario).code() == grpc.StatusCode.RESOURCE_EXHAUSTED
    else:
        accepted.append(submit(st, scenario))

    for j in accepted:
        delete(st, j.id)
    assert list_all(st)[0] == []
    # The quota is free again.
    again = submit(st, scenario)
    delete(st, again.id)
    assert health(d) == SERVING
