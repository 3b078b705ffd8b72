"""The Python client of landslided (docs/python-client.md; contract: docs/API.md, docs/daemon.md).

    from landslide_client import Client, LandslideError
    c = Client()                                    # $LANDSLIDE_SERVER or 127.0.0.1:50051
    job = c.submit("scenes/x.yaml", set={"run.end_time": 0.5})
    for event in c.watch(job):                      # resumes by itself across daemon restarts
        print(format_event(event))
    final = c.wait(job)
    gauges = c.gauges(job)                          # {"g1": GaugeSeries(t, eta), ...}
    c.result(job, "x.h5")                           # size and SHA-256 checked

Needs Debian's python3-grpcio and python3-protobuf and the generated stubs on PYTHONPATH
(`build/<preset>/python`): run with /usr/bin/python3.
"""
import builtins
import hashlib
import math
import os
import re
import secrets
import time
from pathlib import Path
from typing import NamedTuple

import grpc
import numpy as np
import yaml
from google.protobuf import json_format
from google.protobuf.descriptor import FieldDescriptor
from google.protobuf.message import DecodeError

from landslide.v1 import scenario_pb2, service_pb2, service_pb2_grpc, status_pb2, validation_pb2

__all__ = ["Client", "LandslideError", "GaugeSeries", "format_event", "load_scenario", "apply_overrides",
           "is_terminal", "state_name", "QUEUED", "RUNNING", "SUCCEEDED", "FAILED", "CANCELLED", "TERMINAL_STATES"]

DEFAULT_SERVER = "127.0.0.1:50051"

QUEUED = service_pb2.JOB_STATE_QUEUED
RUNNING = service_pb2.JOB_STATE_RUNNING
SUCCEEDED = service_pb2.JOB_STATE_SUCCEEDED
FAILED = service_pb2.JOB_STATE_FAILED
CANCELLED = service_pb2.JOB_STATE_CANCELLED
TERMINAL_STATES = frozenset({SUCCEEDED, FAILED, CANCELLED})

# Codes after which a stream is resumed rather than reported. CANCELLED counts only when the
# client did not cancel the call itself: a call opened on a draining HTTP/2 connection of a
# daemon that is shutting down ends CANCELLED (PLATFORM_NOTES 1.9, pitfall 10).
_RESUMABLE = (grpc.StatusCode.UNAVAILABLE, grpc.StatusCode.CANCELLED)


# ---------------------------------------------------------------------------------------------
# Errors


_FIELD_PART = re.compile(r"^([a-z_][a-z0-9_]*(?:\[\d+\])?(?:\.[a-z_][a-z0-9_]*(?:\[\d+\])?)*): ")


class LandslideError(Exception):
    """A failed call: the gRPC status code, its message and, for INVALID_ARGUMENT, what is wrong.

    - `code`: a `grpc.StatusCode` (INVALID_ARGUMENT, NOT_FOUND, UNAUTHENTICATED, ...). Problems
      the client finds itself use the same codes: a scene it cannot read or an override that
      names no field is INVALID_ARGUMENT, a downloaded result whose size or checksum differs
      from the header is DATA_LOSS.
    - `message`: the status message (for a rejected scene: every `field_path: message`).
    - `report`: the `landslide.v1.ValidationReport` of a rejected submit (decoded from the
      `grpc-status-details-bin` trailer), else None.
    - `field_paths`: the field paths of the report's errors (all its issues' if none is an
      error); without a report, the fields an INVALID_ARGUMENT message names ("water_depth:
      must be ...") or the one path a local problem names; else empty.
    - `details`: every `google.protobuf.Any` of the status details.
    - `rpc_error`: the underlying `grpc.RpcError` (also `__cause__`), None for local problems.
    """

    def __init__(self, code, message, *, report=None, field_paths=None, details=(), rpc_error=None):
        self.code = code
        self.message = message
        self.report = report
        if field_paths is None:
            field_paths = []
            if report is not None:
                errors = [i.field_path for i in report.issues if i.severity == validation_pb2.SEVERITY_ERROR]
                field_paths = errors or [i.field_path for i in report.issues]
        self.field_paths = builtins.list(field_paths)
        self.details = builtins.list(details)
        self.rpc_error = rpc_error
        super().__init__("{}: {}".format(code.name if code is not None else "UNKNOWN", message))

    @property
    def retryable(self):
        """UNAVAILABLE or DEADLINE_EXCEEDED: worth trying again later."""
        return self.code in (grpc.StatusCode.UNAVAILABLE, grpc.StatusCode.DEADLINE_EXCEEDED)

    @classmethod
    def from_rpc(cls, err):
        """Wraps a grpc.RpcError, decoding a landslide.v1.RpcStatus (google.rpc.Status) trailer."""
        code = err.code() if hasattr(err, "code") else grpc.StatusCode.UNKNOWN
        message = (err.details() if hasattr(err, "details") else None) or str(err)
        details, report = [], None
        trailers = err.trailing_metadata() if hasattr(err, "trailing_metadata") else None
        for key, value in trailers or ():
            if key != "grpc-status-details-bin":
                continue
            try:
                status = status_pb2.RpcStatus.FromString(value)
            except DecodeError:
                break
            details = builtins.list(status.details)
            for any_msg in details:
                if any_msg.Is(validation_pb2.ValidationReport.DESCRIPTOR):
                    report = validation_pb2.ValidationReport()
                    any_msg.Unpack(report)
                    break
        field_paths = None
        if report is None and code == grpc.StatusCode.INVALID_ARGUMENT:
            # No structured report (Screen, a malformed job id): the message lists "path: problem"
            # parts separated by "; ".
            field_paths = [m.group(1) for m in (_FIELD_PART.match(p) for p in message.split("; ")) if m]
        return cls(code, message, report=report, field_paths=field_paths, details=details, rpc_error=err)


def _invalid(message, path=None):
    return LandslideError(grpc.StatusCode.INVALID_ARGUMENT, message, field_paths=[path] if path else [])


# ---------------------------------------------------------------------------------------------
# Scenes and overrides


def load_scenario(scene):
    """A `landslide.v1.Scenario` from a YAML path (str or PathLike), a dict (the protobuf JSON
    mapping, either field-name spelling) or a Scenario message (copied)."""
    if isinstance(scene, scenario_pb2.Scenario):
        out = scenario_pb2.Scenario()
        out.CopyFrom(scene)
        return out
    if isinstance(scene, (str, os.PathLike)):
        path = os.fspath(scene)
        try:
            with open(path) as f:
                data = yaml.safe_load(f)
        except yaml.YAMLError as e:
            raise _invalid("{}: not valid YAML: {}".format(path, e)) from e
        if data is None:
            data = {}
        if not isinstance(data, dict):
            raise _invalid("{}: a scene file is a mapping, not {}".format(path, type(data).__name__))
        return _parse_dict(data, path)
    if isinstance(scene, dict):
        return _parse_dict(scene, "scene")
    raise TypeError("scene must be a YAML path, a dict or a landslide.v1.Scenario, not " + type(scene).__name__)


def _parse_dict(data, where):
    try:
        return json_format.ParseDict(_jsonable(data), scenario_pb2.Scenario())
    except json_format.ParseError as e:
        raise _invalid("{}: {}".format(where, e)) from e


def _jsonable(value):
    """Non-finite floats as the JSON mapping spells them ("NaN", "Infinity", "-Infinity")."""
    if isinstance(value, float) and not math.isfinite(value):
        return "NaN" if math.isnan(value) else ("Infinity" if value > 0 else "-Infinity")
    if isinstance(value, dict):
        return {k: _jsonable(v) for k, v in value.items()}
    if isinstance(value, (builtins.list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.generic):
        return _jsonable(value.item())
    return value


def _parse_path(path):
    """'slides[0].region.polygon' -> [('slides', 0), ('region', None), ('polygon', None)]."""
    segments = []
    for part in path.split("."):
        name, index = part, None
        if part.endswith("]") and "[" in part:
            name, _, rest = part[:-1].partition("[")
            if not rest.isdigit():
                raise _invalid("set: {!r}: an index is a non-negative integer, e.g. slides[0]".format(path), path)
            index = int(rest)
        if not name or not (name.replace("_", "").isalnum()):
            raise _invalid("set: {!r} is not a field path like resolution.dx or slides[0].name".format(path), path)
        segments.append((name, index))
    return segments


def _find_field(descriptor, name):
    f = descriptor.fields_by_name.get(name)
    if f is None:
        f = next((g for g in descriptor.fields if g.json_name == name), None)
    return f


def apply_overrides(scenario, overrides):
    """A copy of `scenario` with `overrides` applied: {field path: value}.

    A field path is the protobuf JSON path the validation report uses: `run.end_time`,
    `resolution.dx`, `slides[0].drucker_prager.friction_deg` (proto or JSON field names). An
    index equal to the list's length appends an entry. Values are Python values as in the JSON
    mapping: numbers, strings, enum names, dicts for messages, lists for repeated fields. Setting
    one member of a oneof clears its siblings. Applied in order; later paths see earlier ones.
    A path that names no field is INVALID_ARGUMENT (with the path in `field_paths`).
    """
    scenario = load_scenario(scenario)
    if not overrides:
        return scenario
    doc = json_format.MessageToDict(scenario, preserving_proto_field_name=True)
    for path, value in dict(overrides).items():
        _set_path(doc, scenario_pb2.Scenario.DESCRIPTOR, path, _jsonable(value))
    return _parse_dict(doc, "set")


def _set_path(doc, descriptor, path, value):
    if not isinstance(path, str):
        raise TypeError("override paths are strings, not " + type(path).__name__)
    segments = _parse_path(path)
    cur, done = doc, ""
    for k, (name, index) in enumerate(segments):
        f = _find_field(descriptor, name)
        here = name if not done else done + "." + name
        if f is None:
            known = ", ".join(sorted(descriptor.fields_by_name))
            raise _invalid("set: {!r}: {} has no field '{}' (it has: {})".format(path, descriptor.name, name, known), here)
        is_map = f.message_type is not None and f.message_type.GetOptions().map_entry
        repeated = f.label == FieldDescriptor.LABEL_REPEATED
        last = k + 1 == len(segments)
        if index is not None and (not repeated or is_map):
            raise _invalid("set: {!r}: field '{}' is not a list and takes no [index]".format(path, f.name), here)
        if not last and f.cpp_type != FieldDescriptor.CPPTYPE_MESSAGE:
            raise _invalid("set: {!r}: field '{}' is a scalar and has no sub-fields".format(path, f.name), here)
        if not last and (is_map or (repeated and index is None)):
            raise _invalid("set: {!r}: field '{}' is a list; give an index, e.g. {}[0]".format(path, f.name, f.name), here)
        if f.containing_oneof is not None:
            for sibling in f.containing_oneof.fields:
                if sibling.name != f.name:
                    cur.pop(sibling.name, None)
        if index is not None:
            items = cur.setdefault(f.name, [])
            if index > len(items):
                raise _invalid("set: {!r}: index out of range (the list has {} entries)".format(path, len(items)),
                               "{}[{}]".format(here, index))
            if index == len(items):
                items.append({})
            if last:
                items[index] = value
                return
            if not isinstance(items[index], dict):
                items[index] = {}
            cur = items[index]
            here = "{}[{}]".format(here, index)
        else:
            if last:
                cur[f.name] = value
                return
            child = cur.get(f.name)
            if not isinstance(child, dict):
                child = cur[f.name] = {}
            cur = child
        descriptor = f.message_type
        done = here


# ---------------------------------------------------------------------------------------------
# Small helpers


class GaugeSeries(NamedTuple):
    """One gauge's samples: `t` (s) and `eta` (m), float64 numpy arrays of equal length.
    Unpacks as a pair: `t, eta = gauges["g1"]`."""
    t: np.ndarray
    eta: np.ndarray


def state_name(state):
    """JOB_STATE_RUNNING -> "RUNNING"."""
    return service_pb2.JobState.Name(state).replace("JOB_STATE_", "")


def is_terminal(event):
    """True for the JobEvent that ends a watch: a state change to SUCCEEDED, FAILED or CANCELLED."""
    return event.WhichOneof("kind") == "state_change" and event.state_change.state in TERMINAL_STATES


def format_event(event):
    """A one-line, human-readable description of a JobEvent."""
    kind = event.WhichOneof("kind")
    head = "[{}.{}]".format(event.attempt, event.seq)
    if kind == "state_change":
        sc = event.state_change
        return "{} {}{}".format(head, state_name(sc.state), ": " + sc.reason if sc.reason else "")
    if kind == "progress":
        p = event.progress
        if p.phase == service_pb2.JOB_PHASE_SETTLING:
            return "{} settling the initial stress {:5.1f}%  step {}  eta {:.0f} s".format(
                head, 100 * p.settling_fraction, p.step, p.eta_seconds)
        return "{} {:5.1f}%  t = {:.4g} s  step {}  eta {:.0f} s".format(
            head, 100 * p.fraction, p.sim_time, p.step, p.eta_seconds)
    if kind == "warning":
        return "{} warning: {}".format(head, event.warning.message)
    if kind == "summary":
        parts = []
        for g in event.summary.gauges:
            arrival = "{:.3f} s".format(g.arrival_time) if g.arrival_time >= 0 else "-"
            parts.append("{} crest {:+.4f} m (lasting 25 ms {:+.4f} m) arrival {}".format(
                g.gauge, g.max_crest, g.sustained_crest, arrival))
        return "{} summary: {}".format(head, "; ".join(parts))
    return "{} {}".format(head, kind)


def _job_id(job):
    if isinstance(job, str):
        return job
    job_id = getattr(job, "id", None)
    if isinstance(job_id, str):
        return job_id
    raise TypeError("job must be a job id or a landslide.v1.Job, not " + type(job).__name__)


def _state(value):
    if isinstance(value, str):
        name = value.upper()
        if not name.startswith("JOB_STATE_"):
            name = "JOB_STATE_" + name
        try:
            return service_pb2.JobState.Value(name)
        except ValueError:
            raise ValueError("unknown job state {!r}".format(value)) from None
    return int(value)


def _read_token(token):
    if token is None:
        token = os.environ.get("LANDSLIDE_TOKEN") or None
    if token is None and os.environ.get("LANDSLIDE_TOKEN_FILE"):
        with open(os.environ["LANDSLIDE_TOKEN_FILE"]) as f:
            lines = f.read().splitlines()
        token = lines[0].strip() if lines else ""
    if token is not None:
        token = token.strip()
    return token or None


# ---------------------------------------------------------------------------------------------
# The client


class Client:
    """A connection to landslided.

    - `server`: HOST:PORT; default `$LANDSLIDE_SERVER`, else 127.0.0.1:50051.
    - `token`: sent as `authorization: Bearer <token>`; default `$LANDSLIDE_TOKEN`, else the
      first line of the file named by `$LANDSLIDE_TOKEN_FILE`, else none (fine for a daemon
      without configured users).
    - `timeout`: deadline in seconds of each unary call (submit, get, cancel, ...). Streams
      (watch, wait, gauges, result) have no deadline unless given one per call.
    - `tls`: True for a TLS channel with the system's roots; `root_certs` (PEM bytes, or the
      path of a PEM file) implies TLS and trusts those roots instead.
    - `max_retries`, `resume_timeout`: how hard a stream tries to resume (see `watch`).
    - `channel_options`: extra (key, value) gRPC channel arguments.

    Use as a context manager or call `close()`.
    """

    def __init__(self, server=None, token=None, *, timeout=30, tls=False, root_certs=None,
                 max_retries=20, resume_timeout=120, channel_options=()):
        self.server = server or os.environ.get("LANDSLIDE_SERVER") or DEFAULT_SERVER
        self.token = _read_token(token)
        self.timeout = timeout
        self.max_retries = max_retries
        self.resume_timeout = resume_timeout
        self.metadata = (("authorization", "Bearer " + self.token),) if self.token else ()
        options = [
            # Bounded reconnect backoff, so a resumed stream finds a restarted daemon quickly.
            ("grpc.initial_reconnect_backoff_ms", 500),
            ("grpc.min_reconnect_backoff_ms", 500),
            ("grpc.max_reconnect_backoff_ms", 2000),
            ("grpc.max_receive_message_length", 32 * 1024 * 1024),
        ]
        options += builtins.list(channel_options)
        if isinstance(root_certs, (str, os.PathLike)):
            root_certs = Path(root_certs).read_bytes()
        self.tls = bool(tls or root_certs)
        if self.tls:
            creds = grpc.ssl_channel_credentials(root_certificates=root_certs)
            self.channel = grpc.secure_channel(self.server, creds, options=options)
        else:
            self.channel = grpc.insecure_channel(self.server, options=options)
        self.stub = service_pb2_grpc.LandslideServiceStub(self.channel)

    def close(self):
        self.channel.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        return "Client({!r}{})".format(self.server, ", tls" if self.tls else "")

    # -- plumbing -------------------------------------------------------------------------

    def _unary(self, method, request):
        try:
            return getattr(self.stub, method)(request, metadata=self.metadata, timeout=self.timeout)
        except grpc.RpcError as e:
            raise LandslideError.from_rpc(e) from e

    def _resumable(self, open_call, on_item, *, on_reconnect=None, finished=None):
        """Iterates a server stream, reopening it after UNAVAILABLE or an unrequested CANCELLED.

        `open_call(wait_for_ready)` opens the stream (with the resume position the callbacks
        keep); `on_item(item)` returns (yield it?, stop after it?). `finished()` is asked when a
        stream ends without the item that stops it: True ends the iteration, False reopens it
        (counted as a retry). Up to `max_retries` reopenings in a row without an item in between,
        within `resume_timeout` s of the first failure; then the last error is raised.
        """
        retries, failed_since, delay = 0, None, 0.1
        wait_for_ready = False
        while True:
            call = open_call(wait_for_ready)
            wait_for_ready = True
            error = None
            try:
                for item in call:
                    retries, failed_since, delay = 0, None, 0.1
                    emit, stop = on_item(item)
                    if emit:
                        yield item
                    if stop:
                        return
                if finished is None or finished():
                    return
            except grpc.RpcError as e:
                if e.code() not in _RESUMABLE:
                    raise LandslideError.from_rpc(e) from e
                error = e
            finally:
                # Also ends the call when the consumer stops early (GeneratorExit at the yield).
                call.cancel()
            retries += 1
            if failed_since is None:
                failed_since = time.monotonic()

            def give_up(why):
                if error is not None:
                    return LandslideError.from_rpc(error)
                return LandslideError(grpc.StatusCode.UNAVAILABLE, why)

            if retries > self.max_retries or time.monotonic() - failed_since >= self.resume_timeout:
                raise give_up("the stream kept ending early") from error
            if on_reconnect is not None:
                on_reconnect(LandslideError.from_rpc(error) if error is not None else None, retries)
            time.sleep(delay)  # bounded exponential backoff: 0.1, 0.2, 0.4, ... 2 s
            delay = min(2 * delay, 2.0)
            # Wait (bounded) for the daemon to come back; the call itself uses wait_for_ready.
            ready = grpc.channel_ready_future(self.channel)
            try:
                ready.result(timeout=max(self.resume_timeout - (time.monotonic() - failed_since), 0.001))
            except grpc.FutureTimeoutError:
                ready.cancel()
                raise give_up("the daemon did not come back within {} s".format(self.resume_timeout)) from error

    # -- jobs ---------------------------------------------------------------------------------

    def submit(self, scene, *, set=None, request_id=None, priority=0, labels=None):  # noqa: A002
        """Queues a scenario; returns the `landslide.v1.Job`.

        `scene` is a YAML path, a dict (the protobuf JSON mapping) or a Scenario message; `set`
        maps field paths to values ({"run.end_time": 0.5, "slides[0].drucker_prager.friction_deg":
        30}, see `apply_overrides`). `request_id` makes the submit idempotent (the same id returns
        the same job). An invalid scene raises LandslideError(INVALID_ARGUMENT) with `report`
        and `field_paths`.
        """
        scenario = apply_overrides(scene, set)
        request = service_pb2.SubmitJobRequest(scenario=scenario, request_id=request_id or "",
                                               priority=priority, labels=dict(labels or {}))
        return self._unary("SubmitJob", request)

    def get(self, job, *, include_scenario=False):
        """The job now (a `landslide.v1.Job`); with `include_scenario` its scenario too."""
        return self._unary("GetJob", service_pb2.GetJobRequest(job_id=_job_id(job), include_scenario=include_scenario))

    def list(self, states=None, labels=None, *, page_size=0):
        """Iterates over every matching job, newest first, fetching page after page.

        `states`: job states (JOB_STATE_* values or names like "RUNNING"); `labels`: every given
        label must match."""
        request = service_pb2.ListJobsRequest(page_size=page_size, labels=dict(labels or {}),
                                              states=[_state(s) for s in (states or ())])
        while True:
            response = self._unary("ListJobs", request)
            yield from response.jobs
            if not response.next_page_token:
                return
            request.page_token = response.next_page_token

    def cancel(self, job):
        """Cancels a queued or running job; returns the Job. An ended job is FAILED_PRECONDITION."""
        return self._unary("CancelJob", service_pb2.CancelJobRequest(job_id=_job_id(job)))

    def delete(self, job):
        """Removes the job and its files (cancelling it first when it runs)."""
        self._unary("DeleteJob", service_pb2.DeleteJobRequest(job_id=_job_id(job)))

    def watch(self, job, *, after_seq=0, attempt=0, timeout=None, on_reconnect=None):
        """Iterates the job's events (`landslide.v1.JobEvent`) up to and including the terminal one.

        When the stream breaks (UNAVAILABLE, e.g. the daemon drains for a restart, or a CANCELLED
        the client did not ask for) it is reopened with `wait_for_ready` and the `after_seq` and
        `attempt` of the last event seen: nothing is lost or repeated within an attempt, and a
        job that the restarted daemon resumed (attempt + 1) continues with that attempt's
        events from seq 1. Tries up to `max_retries` times in a row, backing off from 0.1 s to
        2 s, for at most `resume_timeout` s, then raises the last error. `on_reconnect(error,
        retry)` is called before each reopening. `timeout` bounds each stream (default none).
        Stopping the iteration early (break, close()) cancels the call.
        """
        job_id = _job_id(job)
        ask = {"seq": after_seq, "attempt": attempt}   # what the next (re)opened stream asks for
        seen = {"seq": after_seq, "attempt": attempt}  # the last event handed out
        fallback = {"used": False}

        def open_call(wait_for_ready):
            request = service_pb2.WatchJobRequest(job_id=job_id, after_seq=ask["seq"], attempt=ask["attempt"])
            return self.stub.WatchJob(request, metadata=self.metadata, timeout=timeout, wait_for_ready=wait_for_ready)

        def on_item(event):
            terminal = is_terminal(event)
            if event.attempt == seen["attempt"] and event.seq <= seen["seq"] and not terminal:
                return False, False  # seen already (a replay)
            seen["seq"], seen["attempt"] = event.seq, event.attempt
            ask.update(seen)
            return True, terminal

        def finished():
            # The stream ended without a terminal event. A daemon started after the job ended
            # has only its terminal state, and answers a watch that resumes the job's last
            # attempt (after_seq >= 1) with nothing; asking once from the start gets it.
            if fallback["used"]:
                return True
            try:
                ended = self.get(job_id).state in TERMINAL_STATES
            except LandslideError as e:
                if e.code in _RESUMABLE:
                    return False  # the daemon is going away: resume as after UNAVAILABLE
                raise
            if not ended:
                return False
            fallback["used"] = True
            ask["seq"], ask["attempt"] = 0, 0
            return False

        return self._resumable(open_call, on_item, on_reconnect=on_reconnect, finished=finished)

    def wait(self, job, *, on_event=None, timeout=None):
        """Watches the job to its end (resuming as `watch` does); returns the final Job.
        `on_event(event)` sees every event on the way."""
        for event in self.watch(job, timeout=timeout):
            if on_event is not None:
                on_event(event)
        return self.get(job)

    def gauge_batches(self, job, names=None, *, after_sample=0, follow=False, timeout=None):
        """Iterates the raw `landslide.v1.GaugeBatch`es of StreamGauges (resuming with
        after_sample like `watch`). `follow` streams live until the job ends."""
        job_id = _job_id(job)
        names = [names] if isinstance(names, str) else builtins.list(names or ())
        state = {"next": after_sample}

        def open_call(wait_for_ready):
            request = service_pb2.StreamGaugesRequest(job_id=job_id, gauges=names, after_sample=state["next"],
                                                      follow=follow)
            return self.stub.StreamGauges(request, metadata=self.metadata, timeout=timeout,
                                          wait_for_ready=wait_for_ready)

        def on_item(batch):
            if batch.first_sample != state["next"]:
                raise LandslideError(grpc.StatusCode.DATA_LOSS, "gauge batch starts at sample {}, expected {}".format(
                    batch.first_sample, state["next"]))
            state["next"] += len(batch.t)
            return True, False

        return self._resumable(open_call, on_item)

    def gauges(self, job, names=None, *, follow=False, timeout=None):
        """The job's gauge records: {name: GaugeSeries(t, eta)} (numpy float64 arrays).
        `names` selects gauges (default all; an unknown name is INVALID_ARGUMENT). Without
        `follow` it returns what has been sampled so far; with it, waits for the job's end."""
        t, eta = [], {}
        for batch in self.gauge_batches(job, names, follow=follow, timeout=timeout):
            t.extend(batch.t)
            for s in batch.series:
                eta.setdefault(s.gauge, []).extend(s.eta)
        times = np.asarray(t, dtype=np.float64)
        return {name: GaugeSeries(times.copy(), np.asarray(v, dtype=np.float64)) for name, v in eta.items()}

    def result(self, job, path, *, timeout=None):
        """Downloads the job's HDF5 result to `path` (a file, or a directory: the server's file
        name inside it); returns the Path. The file appears only complete: it is written next
        to `path` and renamed once its size and SHA-256 match the header (else DATA_LOSS).
        FAILED_PRECONDITION until the job has SUCCEEDED (or was CANCELLED with a partial
        result)."""
        job_id = _job_id(job)
        path = Path(path)
        call = self.stub.GetResult(service_pb2.GetResultRequest(job_id=job_id), metadata=self.metadata, timeout=timeout)
        header, out, tmp = None, None, None
        digest, size = hashlib.sha256(), 0
        try:
            try:
                for chunk in call:
                    part = chunk.WhichOneof("part")
                    if header is None:
                        if part != "header":
                            raise LandslideError(grpc.StatusCode.DATA_LOSS, "GetResult sent data before its header")
                        header = chunk.header
                        if path.is_dir():
                            path = path / (os.path.basename(header.filename) or job_id + ".h5")
                        # Created like open() would (mode 0666 less the umask), under a fresh name.
                        tmp = path.parent / ".{}.{}.part".format(path.name, secrets.token_hex(6))
                        out = os.fdopen(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666), "wb")
                        continue
                    if part != "data":
                        raise LandslideError(grpc.StatusCode.DATA_LOSS, "GetResult sent a second header")
                    out.write(chunk.data)
                    digest.update(chunk.data)
                    size += len(chunk.data)
            except grpc.RpcError as e:
                raise LandslideError.from_rpc(e) from e
            if header is None:
                raise LandslideError(grpc.StatusCode.DATA_LOSS, "GetResult sent no header")
            out.close()
            if size != header.size_bytes:
                raise LandslideError(grpc.StatusCode.DATA_LOSS, "result of {}: received {} bytes, the header says {}".format(
                    job_id, size, header.size_bytes))
            if digest.hexdigest() != header.sha256.lower():
                raise LandslideError(grpc.StatusCode.DATA_LOSS, "result of {}: SHA-256 {} differs from the header's {}".format(
                    job_id, digest.hexdigest(), header.sha256))
            os.replace(tmp, path)
            tmp = None
            return path
        finally:
            call.cancel()
            if out is not None:
                out.close()
            if tmp is not None:
                os.unlink(tmp)

    # -- scenes and screening -------------------------------------------------------------------

    def validate(self, scene, *, set=None):  # noqa: A002
        """The server's `landslide.v1.ValidationReport` (always answered; check `.valid`)."""
        scenario = apply_overrides(scene, set)
        return self._unary("ValidateScenario", service_pb2.ValidateScenarioRequest(scenario=scenario))

    def screen(self, **params):
        """Heller & Hager (2010) estimate: keyword arguments are ScreenRequest fields
        (slide_speed, slide_thickness, slide_volume, water_depth, slope_angle_deg, ...;
        distances a list). Returns the `landslide.v1.ScreenResponse`."""
        fields = service_pb2.ScreenRequest.DESCRIPTOR.fields_by_name
        unknown = sorted(set_ for set_ in params if set_ not in fields)
        if unknown:
            raise TypeError("screen() got unknown parameter(s) {}; known: {}".format(
                ", ".join(unknown), ", ".join(sorted(fields))))
        return self._unary("Screen", service_pb2.ScreenRequest(**params))

