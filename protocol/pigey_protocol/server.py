"""Serve a core object on one or more transports, handlers on a worker thread you own.

A *core* is any object with one method per implemented RPC, named as in the service spec,
taking the request message and returning the reply message::

    class TampCore:
        def pick(self, request: PickRequest) -> ActionResult: ...

Methods the core lacks answer ``unavailable`` ("not implemented in this build"); they never
pretend to succeed. ``health`` is answered by the server itself.

Threading: transports receive on their own threads, where the server only decodes and checks
the request (bad payloads and unknown methods are answered there at once). Calls to
``concurrent`` methods (stop, cancel) run there too. All other calls are queued and run one at
a time by :meth:`ServiceServer.serve_forever` on the thread that calls it, so a core that owns
thread-bound resources (a GL context) can create them on that thread and keep them there.
"""

from __future__ import annotations

import logging
import os
import queue
import threading
import time
from collections.abc import Callable
from typing import Any

from .codec import CodecError
from .errors import BadRequest, Busy, Internal, NotFound, RpcError, RpcTimeout, Unavailable
from .message import Message
from .messages.common import HealthReply
from .services import HEALTH, MethodSpec, ServiceSpec
from .transport.base import IncomingCall, ServerTransport

log = logging.getLogger("pigey.server")

VERSION = "0.1.0"
_STOP = object()


class ServiceServer:
    """Dispatches calls for ``spec`` to ``core``.

    ``namespace`` is the key namespace the transports serve under; ``backend`` is the name of
    the implementation reported by health (default: the core's ``backend_name``); ``max_queue``
    bounds waiting calls (beyond it new calls get ``busy``). A core that listens elsewhere too
    (the orchestrator's HTTP API and viewer) names those addresses in ``extra_addresses``
    (e.g. ``("http:http://127.0.0.1:8080",)``); health lists them after the transports'.
    """

    def __init__(
        self,
        spec: ServiceSpec,
        core: Any,
        transports: list[ServerTransport],
        *,
        namespace: str,
        backend: str | None = None,
        max_queue: int = 64,
    ) -> None:
        if not transports:
            raise ValueError("a service needs at least one transport")
        self.spec = spec
        self.core = core
        self.transports = transports
        self.namespace = namespace
        self.backend = backend or getattr(core, "backend_name", type(core).__name__)
        self.max_queue = max_queue
        self._queue: queue.SimpleQueue[Any] = queue.SimpleQueue()
        self._queued = 0
        self._count_lock = threading.Lock()
        self._busy = False
        self._started_at = time.monotonic()
        self._stopping = threading.Event()
        self._running = False
        self._handlers: dict[str, Callable[[Message], Message]] = {}
        for m in spec.methods:
            fn = getattr(core, m.name, None)
            if m is not HEALTH and callable(fn):
                self._handlers[m.name] = fn

    # -- lifecycle -----------------------------------------------------------------------------

    def start(self) -> None:
        """Start every transport (calls begin to queue until :meth:`serve_forever` runs)."""
        started = []
        try:
            for transport in self.transports:
                transport.start(self.namespace, self.spec.name, self._on_call)
                started.append(transport)
        except Exception:
            for transport in started:
                transport.stop()
            raise
        self._running = True

    def serve_forever(self, poll_s: float = 0.5) -> None:
        """Run queued calls on this thread until :meth:`request_stop`; then shut down."""
        try:
            while not self._stopping.is_set():
                try:
                    item = self._queue.get(timeout=poll_s)
                except queue.Empty:
                    continue
                if item is _STOP:
                    break
                call, method, request = item
                with self._count_lock:
                    self._queued -= 1
                self._run_queued(call, method, request)
        finally:
            self._shutdown()

    def request_stop(self) -> None:
        """Ask :meth:`serve_forever` to return after the running call; safe from any thread or signal."""
        self._stopping.set()
        self._queue.put(_STOP)

    def _shutdown(self) -> None:
        if not self._running:
            return
        self._running = False
        # New calls are already refused (_stopping is set); answer the queued ones while the
        # transports can still deliver the answers, then stop the transports.
        while True:
            try:
                item = self._queue.get_nowait()
            except queue.Empty:
                break
            if item is not _STOP:
                call, method, _ = item
                self._answer_error(call, Unavailable(f"{self.spec.name} is shutting down; {method.name} did not run"))
        for transport in self.transports:
            try:
                transport.stop()
            except Exception:
                log.exception("stopping transport %s failed", transport.address())
        close = getattr(self.core, "close", None)
        if callable(close):
            try:
                close()
            except Exception:
                log.exception("closing the %s core failed", self.spec.name)

    # -- dispatch ------------------------------------------------------------------------------

    def _on_call(self, call: IncomingCall) -> None:
        """Transport thread: decode, answer errors at once, run concurrent methods, queue the rest."""
        try:
            method = self.spec.method(call.method)
        except NotFound as err:
            self._answer_error(call, err)
            return
        try:
            request = call.codec.decode(call.payload, method.request)
        except CodecError as exc:
            self._answer_error(call, BadRequest(f"{self.spec.name}.{method.name}: {exc}"))
            return
        if self._stopping.is_set():
            self._answer_error(call, Unavailable(f"{self.spec.name} is shutting down", retryable=True))
            return
        if method is HEALTH:
            self._answer(call, method, self.health())
            return
        if method.name not in self._handlers:
            self._answer_error(
                call,
                Unavailable(
                    f"{self.spec.name}.{method.name} is not implemented by the {self.backend} backend in this build",
                    retryable=False,
                ),
            )
            return
        if method.concurrent:
            self._invoke(call, method, request)
            return
        with self._count_lock:
            if self._queued >= self.max_queue:
                full = True
            else:
                full = False
                self._queued += 1
        if full:
            self._answer_error(call, Busy(f"{self.spec.name} has {self.max_queue} calls waiting; try again later"))
            return
        self._queue.put((call, method, request))

    def _run_queued(self, call: IncomingCall, method: MethodSpec, request: Message) -> None:
        if call.expired():
            waited = time.monotonic() - call.received_at
            log.warning(
                "dropping %s.%s: waited %.2f s, past the caller's deadline", self.spec.name, method.name, waited
            )
            self._answer_error(call, RpcTimeout(f"{method.name} waited {waited:.1f} s in the queue; not run"))
            return
        self._busy = True
        try:
            self._invoke(call, method, request)
        finally:
            self._busy = False

    def _invoke(self, call: IncomingCall, method: MethodSpec, request: Message) -> None:
        started = time.perf_counter()
        try:
            reply = self._handlers[method.name](request)
            if not isinstance(reply, method.reply):
                raise Internal(
                    f"{self.spec.name}.{method.name} returned {type(reply).__name__}, expected {method.reply.__name__}"
                )
        except RpcError as err:
            log.info("%s.%s -> %s", self.spec.name, method.name, err)
            self._answer_error(call, err)
            return
        except Exception as exc:
            log.exception("%s.%s failed", self.spec.name, method.name)
            self._answer_error(call, Internal(f"{self.spec.name}.{method.name} failed: {type(exc).__name__}: {exc}"))
            return
        log.debug("%s.%s ok in %.1f ms", self.spec.name, method.name, (time.perf_counter() - started) * 1e3)
        self._answer(call, method, reply)

    def _answer(self, call: IncomingCall, method: MethodSpec, reply: Message) -> None:
        try:
            payload = call.codec.encode(reply)
        except CodecError as exc:
            log.exception("%s.%s reply does not encode", self.spec.name, method.name)
            self._answer_error(call, Internal(f"{self.spec.name}.{method.name} reply does not encode: {exc}"))
            return
        call.reply_ok(payload)

    def _answer_error(self, call: IncomingCall, err: RpcError) -> None:
        call.reply_error(call.codec.encode(err.to_reply()))

    # -- health --------------------------------------------------------------------------------

    def health(self) -> HealthReply:
        return HealthReply(
            service=self.spec.name,
            namespace=self.namespace,
            backend=self.backend,
            version=VERSION,
            pid=os.getpid(),
            uptime_s=time.monotonic() - self._started_at,
            ready=self._running and not self._stopping.is_set(),
            methods=sorted(self._handlers),
            transports=[t.address() for t in self.transports] + list(getattr(self.core, "extra_addresses", ())),
            busy=self._busy,
            queued=self._queued,
            stats=self._stats(),
        )

    def _stats(self) -> dict[str, float]:
        """The core's counters (``stats()``, optional and thread-safe), {} when it has none or they fail."""
        stats = getattr(self.core, "stats", None)
        if not callable(stats):
            return {}
        try:
            return {str(k): float(v) for k, v in stats().items()}
        except Exception:  # noqa: BLE001 - health must answer even if a counter cannot be read
            log.exception("%s stats failed", self.spec.name)
            return {}
