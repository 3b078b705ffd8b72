"""Many clients on one job at once: events are stored once and replayed, so every watcher gets
the same bytes; live gauge followers get what a reader after the end gets."""
from concurrent.futures import ThreadPoolExecutor

import grpc

from jobtools import (SUCCEEDED, bits, check_sequence, is_state, read_gauges, scene, stub, submit, watch)
from landslide.v1 import service_pb2, service_pb2_grpc

WATCHERS = 50
FOLLOWERS = 4


def test_fifty_watchers_and_gauge_followers_agree(start_daemon):
    d = start_daemon("--workers", "1", "--threads-per-job", "1")
    st = stub(d)
    job = submit(st, scene("quick"))
    # Half of the watchers share the daemon's channel (one HTTP/2 connection), half have their own.
    own = [grpc.insecure_channel(d.address) for _ in range(WATCHERS // 2)]
    stubs = [st] * (WATCHERS - len(own)) + [service_pb2_grpc.LandslideServiceStub(c) for c in own]

    def watcher(s):
        return [e.SerializeToString() for e in watch(s, job.id)]

    def follower(_):
        t, series, _ = read_gauges(st, job.id, follow=True)
        return bits(t), {k: bits(v) for k, v in series.items()}

    try:
        with ThreadPoolExecutor(WATCHERS + FOLLOWERS) as pool:
            watched = pool.map(watcher, stubs)
            followed = pool.map(follower, range(FOLLOWERS))
            watched, followed = list(watched), list(followed)
    finally:
        for c in own:
            c.close()

    first = watched[0]
    events = [service_pb2.JobEvent.FromString(b) for b in first]
    check_sequence(events, job.id, attempt=1)
    assert is_state(events[-1], SUCCEEDED)
    for i, other in enumerate(watched):
        assert other == first, "watcher {} saw a different sequence ({} vs {} events)".format(i, len(other), len(first))
    assert watcher(st) == first, "a watcher after the end replays the same events"

    t, series, _ = read_gauges(st, job.id)
    final = (bits(t), {k: bits(v) for k, v in series.items()})
    assert len(t) > 0
    for i, got in enumerate(followed):
        assert got == final, "follower {} differs from the complete series".format(i)
