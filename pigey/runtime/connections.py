"""Clients for the services a process calls, built from its configuration.

All zenoh clients share one session (opening one costs tens of milliseconds); JSON-lines
endpoints get one multiplexed connection each. Change ``PIGEY_ENDPOINT_<SERVICE>`` or the zenoh
endpoints to move a service to another machine; nothing else changes.
"""

from __future__ import annotations

import threading

import zenoh
from pigey_protocol import ServiceClient
from pigey_protocol.services import ServiceSpec
from pigey_protocol.transport import JsonLinesClientTransport, ZenohClientTransport, open_session

from .config import RuntimeConfig


class ServiceConnections:
    def __init__(self, config: RuntimeConfig, session: zenoh.Session | None = None) -> None:
        self.config = config
        self._session = session
        self._owns_session = session is None
        self._lock = threading.Lock()
        self._clients: dict[str, ServiceClient] = {}

    @property
    def session(self) -> zenoh.Session:
        with self._lock:
            if self._session is None:
                self._session = open_session(self.config.zenoh, attempts=10)
            return self._session

    def client(self, spec: ServiceSpec, *, retries: int = 0) -> ServiceClient:
        """A client for ``spec`` over the configured endpoint (cached per service)."""
        cached = self._clients.get(spec.name)
        if cached is not None:
            return cached
        endpoint = self.config.endpoint_for(spec.name)
        if endpoint.kind == "jsonl":
            transport = JsonLinesClientTransport(
                endpoint.host,
                endpoint.port,
                max_payload_bytes=self.config.max_payload_bytes,
                token=self.config.jsonl_token,
            )
        else:
            transport = ZenohClientTransport(
                self.session, self.config.namespace, max_payload_bytes=self.config.max_payload_bytes
            )
        client = ServiceClient(spec, transport, retries=retries)
        self._clients[spec.name] = client
        return client

    def close(self) -> None:
        for client in self._clients.values():
            client.close()
        self._clients.clear()
        with self._lock:
            if self._session is not None and self._owns_session:
                self._session.close()
            self._session = None
