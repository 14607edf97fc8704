"""The RPC layer's contract, over both transports (zenoh through a real router, JSON lines).

Typed replies for every method of every service; bad_request for malformed payloads with the
service still serving; not_found for unknown methods; unavailable for a dead or absent service
and for methods a core does not implement; timeout past the deadline; internal for handler bugs.
"""

from __future__ import annotations

import threading
import time

import pytest
from pigey_protocol import (
    SERVICES,
    Busy,
    Internal,
    Refused,
    RpcTimeout,
    TooLarge,
    Unavailable,
)
from pigey_protocol.codec import JSON, MSGPACK
from pigey_protocol.errors import ErrorReply
from pigey_protocol.messages.common import Empty
from pigey_protocol.messages.tamp import ActionResult, PickRequest
from pigey_protocol.services import tamp
from pigey_protocol.testing import client_session, messages_equal, private_namespace
from pigey_protocol.transport import JsonLinesClientTransport, ZenohClientTransport


class RecordingCore:
    """Implements every method of a spec: records the request, answers the reply's example."""

    backend_name = "recording"

    def __init__(self, spec):
        self.received = []
        for method in spec.methods:
            if method.name != "health":
                setattr(self, method.name, self._handler(method))

    def _handler(self, method):
        def handle(request):
            self.received.append((method.name, request))
            return method.reply.example()

        return handle


@pytest.mark.parametrize("service", list(SERVICES))
def test_every_request_and_reply_type_round_trips_through_the_transport(serve, service):
    spec = SERVICES[service]
    core = RecordingCore(spec)
    client = serve(spec, core)
    for method in spec.methods:
        if method.name == "health":
            continue
        request = method.request.example()
        reply = client.call(method, request)
        assert messages_equal(reply, method.reply.example()), method.name
        name, received = core.received[-1]
        assert name == method.name and messages_equal(received, request), method.name


def test_health_reports_the_core_and_where_it_listens(serve, transport):
    spec = SERVICES["tamp"]
    client = serve(spec, RecordingCore(spec))
    health, rtt = client.health()
    assert health.service == "tamp" and health.backend == "recording" and health.ready
    assert set(health.methods) == {m.name for m in spec.methods} - {"health"}
    assert health.transports and health.transports[0].startswith(transport)
    assert rtt < 5.0


class TampCore:
    backend_name = "test"

    def __init__(self):
        self.calls = 0
        self.release_started = threading.Event()
        self.release_gate = threading.Event()
        self.cancelled = threading.Event()

    def pick(self, request: PickRequest) -> ActionResult:
        self.calls += 1
        if request.label == "boom":
            raise KeyError("gripper driver vanished")
        if request.label == "unsafe":
            raise Refused("target is outside the workspace box x in [0.2, 0.85] m")
        if request.label == "wrong-type":
            return Empty()  # type: ignore[return-value]
        if request.label.startswith("sleep:"):
            time.sleep(float(request.label.split(":")[1]))
        return ActionResult(success=True, is_grasped=True, gripper_width_m=0.05, elapsed_s=0.1)

    def release(self, request: Empty) -> ActionResult:
        self.release_started.set()
        self.release_gate.wait(10)
        return ActionResult(success=True, is_grasped=False, gripper_width_m=0.08, elapsed_s=0.1)

    def cancel(self, request: Empty):
        from pigey_protocol.messages.common import CancelReply

        self.cancelled.set()
        self.release_gate.set()
        return CancelReply(was_running=self.release_started.is_set())


def _raw_call(client, method: str, payload: bytes, timeout_s: float = 5.0):
    ok, data = client.transport.call(client.spec.name, method, payload, timeout_s)
    return ok, data


# Payloads that are not JSON at all break the JSON-lines envelope itself; test_jsonl_wire.py
# covers those lines. Over zenoh every one of them is a malformed request body.
MALFORMED_ANYWHERE = [b"[1, 2]", b'"a string"', b'{"label": 5}', b'{"label": "cup", "bogus": 1}', b"{}"]
MALFORMED_BINARY = [b"", b"\xc1\xc1", b"{", b"not a message", b"\x92\x01\x02"]


@pytest.mark.parametrize("payload", MALFORMED_ANYWHERE)
def test_malformed_payloads_get_bad_request_and_the_service_keeps_serving(serve, payload):
    _check_bad_request_then_serving(serve, payload)


@pytest.mark.parametrize("payload", MALFORMED_BINARY)
def test_undecodable_zenoh_payloads_get_bad_request(router_endpoint, payload):
    from pigey_protocol.testing import served_service

    with served_service(tamp.SPEC, TampCore(), "zenoh", router_endpoint=router_endpoint) as client:
        _check_bad_request_then_serving(lambda spec, core: client, payload)


def _check_bad_request_then_serving(serve, payload):
    core = TampCore()
    client = serve(tamp.SPEC, core)
    ok, data = _raw_call(client, "pick", payload)
    assert not ok
    error = client.transport.codec.decode(data, ErrorReply)
    assert error.code.value == "bad_request" and "tamp.pick" in error.message and not error.retryable
    assert client.call(tamp.PICK, PickRequest(label="cup")).success


def test_wrongly_typed_field_message_names_the_field(serve):
    client = serve(tamp.SPEC, TampCore())
    codec = client.transport.codec
    payload = JSON.encode({"label": ["cup"]}) if codec is JSON else MSGPACK.encode({"label": ["cup"]})
    ok, data = _raw_call(client, "pick", payload)
    assert not ok and "$.label" in codec.decode(data, ErrorReply).message


def test_unknown_method_gets_not_found_with_a_suggestion(serve):
    client = serve(tamp.SPEC, TampCore())
    ok, data = _raw_call(client, "pik", client.transport.codec.encode(Empty()))
    error = client.transport.codec.decode(data, ErrorReply)
    assert not ok and error.code.value == "not_found" and "Did you mean 'pick'" in error.message
    assert client.call(tamp.PICK, PickRequest(label="cup")).success


def test_methods_the_core_lacks_answer_unavailable_not_success(serve):
    client = serve(tamp.SPEC, TampCore())
    with pytest.raises(Unavailable, match="not implemented") as info:
        client.call(tamp.GO_HOME)
    assert not info.value.retryable


def test_handler_exceptions_become_internal_and_the_service_survives(serve):
    client = serve(tamp.SPEC, TampCore())
    with pytest.raises(Internal, match="KeyError: 'gripper driver vanished'"):
        client.call(tamp.PICK, PickRequest(label="boom"))
    with pytest.raises(Internal, match="returned Empty, expected ActionResult"):
        client.call(tamp.PICK, PickRequest(label="wrong-type"))
    assert client.call(tamp.PICK, PickRequest(label="cup")).success


def test_typed_errors_raised_by_a_handler_keep_their_code(serve):
    client = serve(tamp.SPEC, TampCore())
    with pytest.raises(Refused, match="outside the workspace"):
        client.call(tamp.PICK, PickRequest(label="unsafe"))


def test_slow_call_times_out_within_the_deadline(serve):
    client = serve(tamp.SPEC, TampCore())
    started = time.monotonic()
    with pytest.raises(RpcTimeout, match="did not answer within 0.5 s"):
        client.call(tamp.PICK, PickRequest(label="sleep:2"), timeout_s=0.5)
    assert time.monotonic() - started < 1.5


def test_call_that_waited_past_its_deadline_in_the_queue_is_not_run(serve):
    core = TampCore()
    client = serve(tamp.SPEC, core)
    blocker = threading.Thread(target=lambda: client.call(tamp.PICK, PickRequest(label="sleep:1.2")))
    blocker.start()
    time.sleep(0.2)
    with pytest.raises(RpcTimeout):
        client.call(tamp.PICK, PickRequest(label="late"), timeout_s=0.4)
    blocker.join()
    time.sleep(0.1)
    assert core.calls == 1  # "late" was dropped: the caller had given up


def test_concurrent_methods_are_answered_while_the_worker_is_busy(serve):
    core = TampCore()
    client = serve(tamp.SPEC, core)
    results = []
    worker = threading.Thread(target=lambda: results.append(client.call(tamp.RELEASE)))
    worker.start()
    assert core.release_started.wait(5)
    health, _ = client.health()
    assert health.busy
    cancel = client.call(tamp.CANCEL)
    assert cancel.was_running and core.cancelled.is_set()
    worker.join(5)
    assert results and results[0].success


def test_full_queue_answers_busy(serve):
    core = TampCore()
    client = serve(tamp.SPEC, core, max_queue=1)
    running = threading.Thread(target=lambda: client.call(tamp.RELEASE))
    running.start()
    assert core.release_started.wait(5)
    queued = threading.Thread(target=lambda: client.call(tamp.PICK, PickRequest(label="cup")))
    queued.start()
    time.sleep(0.3)
    with pytest.raises(Busy) as info:
        client.call(tamp.PICK, PickRequest(label="cup"))
    assert info.value.retryable
    core.release_gate.set()
    running.join(5)
    queued.join(5)


def test_oversize_payload_is_refused(serve):
    client = serve(tamp.SPEC, TampCore(), max_payload_bytes=4096)
    with pytest.raises(TooLarge):
        client.transport.call("tamp", "pick", b"x" * 5000, 5.0)
    assert client.call(tamp.PICK, PickRequest(label="cup")).success


def test_server_refuses_oversize_zenoh_payloads_from_any_client(router_endpoint):
    from pigey_protocol.testing import served_service

    namespace = private_namespace()
    with served_service(
        tamp.SPEC, TampCore(), "zenoh", router_endpoint=router_endpoint, namespace=namespace, max_payload_bytes=4096
    ) as client:
        client.health()  # served
        session = client_session(router_endpoint)
        try:
            unlimited = ZenohClientTransport(session, namespace)  # the client-side limit is the default 64 MiB
            ok, data = unlimited.call("tamp", "pick", MSGPACK.encode(PickRequest(label="x" * 5000)), 5.0)
        finally:
            session.close()
        error = MSGPACK.decode(data, ErrorReply)
        assert not ok and error.code.value == "too_large" and "4096-byte limit" in error.message
        assert client.call(tamp.PICK, PickRequest(label="cup")).success


def test_absent_service_fails_fast_with_unavailable(router_endpoint):
    session = client_session(router_endpoint)
    try:
        transport = ZenohClientTransport(session, private_namespace())
        from pigey_protocol import ServiceClient

        client = ServiceClient(tamp.SPEC, transport)
        started = time.monotonic()
        with pytest.raises(Unavailable, match="no tamp service answers") as info:
            client.call(tamp.PICK, PickRequest(label="cup"), timeout_s=5.0)
        assert time.monotonic() - started < 1.0
        assert info.value.retryable
    finally:
        session.close()


def test_nothing_listening_on_jsonl_fails_fast_with_unavailable():
    from pigey_protocol import ServiceClient
    from pigey_protocol.testing import free_port

    client = ServiceClient(tamp.SPEC, JsonLinesClientTransport("127.0.0.1", free_port()))
    started = time.monotonic()
    with pytest.raises(Unavailable, match="nothing answers"):
        client.call(tamp.PICK, PickRequest(label="cup"), timeout_s=5.0)
    assert time.monotonic() - started < 1.0


def test_retries_only_retryable_errors():
    from pigey_protocol import ServiceClient
    from pigey_protocol.testing import free_port

    class Flaky(JsonLinesClientTransport):
        attempts = 0

        def call(self, *args):
            Flaky.attempts += 1
            return super().call(*args)

    transport = Flaky("127.0.0.1", free_port())
    client = ServiceClient(tamp.SPEC, transport, retries=2, backoff_s=0.01)
    with pytest.raises(Unavailable):
        client.call(tamp.PICK, PickRequest(label="cup"))
    assert Flaky.attempts == 3


def test_stopping_answers_queued_calls_unavailable(router_endpoint, transport):
    from pigey_protocol import ServiceClient
    from pigey_protocol.server import ServiceServer
    from pigey_protocol.testing import serve_in_thread
    from pigey_protocol.transport import JsonLinesServerTransport, ZenohServerTransport

    core = TampCore()
    namespace = private_namespace()
    server_session = client_session(router_endpoint)
    client_sess = client_session(router_endpoint)
    if transport == "zenoh":
        server_transport = ZenohServerTransport(server_session)
    else:
        server_transport = JsonLinesServerTransport("127.0.0.1", 0)
    server = ServiceServer(tamp.SPEC, core, [server_transport], namespace=namespace)
    outcomes = []
    try:
        with serve_in_thread(server):
            if transport == "zenoh":
                client = ServiceClient(tamp.SPEC, ZenohClientTransport(client_sess, namespace))
            else:
                client = ServiceClient(tamp.SPEC, JsonLinesClientTransport("127.0.0.1", server_transport.port))

            def call(label):
                try:
                    outcomes.append(client.call(tamp.PICK, PickRequest(label=label)))
                except Exception as exc:  # noqa: BLE001
                    outcomes.append(exc)

            threads = [threading.Thread(target=call, args=("sleep:0.5",))]
            threads[0].start()
            time.sleep(0.15)
            threads.append(threading.Thread(target=call, args=("queued",)))
            threads[1].start()
            time.sleep(0.15)
            server.request_stop()
            for t in threads:
                t.join(5)
    finally:
        server_session.close()
        client_sess.close()
    assert any(isinstance(o, ActionResult) for o in outcomes), outcomes
    assert any(isinstance(o, Unavailable) and "shutting down" in str(o) for o in outcomes), outcomes
    assert core.calls == 1
