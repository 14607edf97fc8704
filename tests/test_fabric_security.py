"""The compose fabric is authenticated: a router started from compose/zenoh-router.json5 itself (mutual
TLS and its access-control list; only the certificate paths and the listen endpoint changed, to a
temporary folder made by ``pigey certs``' generator and a loopback port), with each service's session
opened as compose opens it (the generated ``<name>/zenoh.json5`` as ``PIGEY_ZENOH_CONFIG``), lets

- no one without a certificate of the stack's CA in at all: plain TCP, TLS without a client
  certificate, a certificate of another CA: 0 of N ``robot_bridge/step_action`` calls reach the bridge;
- a service's certificate do only what the ACL gives its name: perception may observe but not move
  the arm, nor declare robot_bridge's queryable; orchestrator, tamp and vla_server may move it.

The robot bridge here is a bare queryable on the bridge's keys counting what reaches it (with the
robot_bridge certificate), so "accepted" is measured where it matters.
"""

from __future__ import annotations

import json
import threading
from pathlib import Path

import pytest
import zenoh
from pigey_protocol import keys
from pigey_protocol.testing import free_port, private_namespace
from pigey_protocol.transport import ZenohConfig, open_session

from apps.certs import generate

COMPOSE = Path(__file__).resolve().parents[1] / "compose"
ATTEMPTS = 4  # per kind of stranger: N = 12 unauthenticated calls
CALL_TIMEOUT_S = 3.0


ENDPOINT = f"tls/127.0.0.1:{free_port()}"


@pytest.fixture(scope="module")
def certs(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("certs")
    names = ("router", "robot_bridge", "perception", "tamp", "orchestrator", "vla_server")
    generate(out, names, config_dir=str(out), router=ENDPOINT)  # the client configs point here
    other = tmp_path_factory.mktemp("other-ca")  # a stranger's CA, with a certificate named like ours
    generate(other, ("orchestrator",))
    return out


def router_config(certs: Path, endpoint: str) -> zenoh.Config:
    """compose/zenoh-router.json5 with the certificates of ``certs`` and listening on ``endpoint``."""
    cfg = zenoh.Config.from_file(str(COMPOSE / "zenoh-router.json5"))
    cfg.insert_json5("listen/endpoints", json.dumps([endpoint]))
    tls = "transport/link/tls/"
    cfg.insert_json5(tls + "root_ca_certificate", json.dumps(str(certs / "ca.pem")))
    cfg.insert_json5(tls + "listen_private_key", json.dumps(str(certs / "router" / "key.pem")))
    cfg.insert_json5(tls + "listen_certificate", json.dumps(str(certs / "router" / "cert.pem")))
    return cfg


def client_config(endpoint: str, ca: Path | None, name_dir: Path | None) -> zenoh.Config:
    cfg = zenoh.Config()
    cfg.insert_json5("mode", '"client"')
    cfg.insert_json5("connect/endpoints", json.dumps([endpoint]))
    cfg.insert_json5("scouting/multicast/enabled", "false")
    cfg.insert_json5("connect/timeout_ms", "1000")
    tls = "transport/link/tls/"
    if ca is not None:
        cfg.insert_json5(tls + "root_ca_certificate", json.dumps(str(ca)))
    if name_dir is not None:
        cfg.insert_json5(tls + "connect_private_key", json.dumps(str(name_dir / "key.pem")))
        cfg.insert_json5(tls + "connect_certificate", json.dumps(str(name_dir / "cert.pem")))
        cfg.insert_json5(tls + "enable_mtls", "true")
    return cfg


class Bridge:
    """A queryable on a service's keys (robot_bridge's by default) counting the queries reaching it, per method."""

    def __init__(self, session: zenoh.Session, namespace: str, service: str = "robot_bridge") -> None:
        self.received: dict[str, int] = {}
        self._lock = threading.Lock()
        self.queryable = session.declare_queryable(keys.service_queryable_key(namespace, service), self._on)

    def _on(self, query: zenoh.Query) -> None:
        method = str(query.key_expr).rsplit("/", 1)[-1]
        with self._lock:
            self.received[method] = self.received.get(method, 0) + 1
        query.reply(query.key_expr, b"accepted")


def call(session: zenoh.Session, namespace: str, method: str, service: str = "robot_bridge") -> bytes | None:
    """The first ok reply's payload, or None (refused, no reply, timeout)."""
    key = keys.method_key(namespace, service, method)
    for reply in session.get(key, timeout=CALL_TIMEOUT_S):
        if reply.ok is not None:
            return reply.ok.payload.to_bytes()
    return None


@pytest.fixture(scope="module")
def fabric(certs):
    endpoint = ENDPOINT
    namespace = private_namespace("fabric")
    router = zenoh.open(router_config(certs, endpoint))
    sessions = {}
    try:
        for name in ("robot_bridge", "perception", "tamp", "orchestrator", "vla_server"):
            # as a service opens it in compose: PIGEY_ZENOH_CONFIG=<certs>/<name>/zenoh.json5 (pigey certs)
            config = ZenohConfig(mode="client", connect=(endpoint,), config_file=str(certs / name / "zenoh.json5"))
            sessions[name] = open_session(config, attempts=5)
        bridge = Bridge(sessions["robot_bridge"], namespace)
        yield endpoint, namespace, sessions, bridge
    finally:
        for session in sessions.values():
            session.close()
        router.close()


def test_the_compose_router_config_is_tls_with_mtls_and_a_default_deny_acl():
    text = (COMPOSE / "zenoh-router.json5").read_text()
    cfg = json.loads(zenoh.Config.from_file(str(COMPOSE / "zenoh-router.json5")).get_json("access_control"))
    assert cfg["enabled"] is True and cfg["default_permission"] == "deny"
    assert '"tls/0.0.0.0:7447"' in text and "enable_mtls: true" in text and "tcp/" not in text


def test_without_a_certificate_of_the_stack_no_step_action_reaches_the_bridge(fabric, certs, tmp_path_factory):
    endpoint, namespace, _, bridge = fabric
    port = endpoint.rsplit(":", 1)[1]
    other = sorted(certs.parent.glob("other-ca*"))
    assert other, "the stranger's CA fixture is missing"
    strangers = {
        "plain tcp": client_config(f"tcp/127.0.0.1:{port}", None, None),
        "tls, no client certificate": client_config(endpoint, certs / "ca.pem", None),
        "another CA's certificate": client_config(endpoint, certs / "ca.pem", other[0] / "orchestrator"),
    }
    before = bridge.received.get("step_action", 0)
    accepted, refused = 0, 0
    for cfg in strangers.values():
        for _ in range(ATTEMPTS):
            try:
                session = zenoh.open(cfg)
            except zenoh.ZError:
                refused += 1  # refused at the door: the expected outcome
                continue
            try:
                accepted += call(session, namespace, "step_action") is not None
            finally:
                session.close()
    total = ATTEMPTS * len(strangers)
    assert accepted == 0, f"{accepted} of {total} unauthenticated calls were answered"
    assert bridge.received.get("step_action", 0) == before
    assert refused == total  # not even a session: the TLS handshake fails


def test_a_service_certificate_can_do_only_what_the_acl_gives_its_name(fabric):
    endpoint, namespace, sessions, bridge = fabric
    # perception: may observe, may not move the arm
    assert call(sessions["perception"], namespace, "observe") == b"accepted"
    before = bridge.received.get("step_action", 0)
    for method in ("step_action", "execute_trajectory", "move_to_named", "gripper", "reset"):
        assert call(sessions["perception"], namespace, method) is None, f"perception could call {method}"
    assert bridge.received.get("step_action", 0) == before
    # the movers may
    for name in ("orchestrator", "tamp", "vla_server"):
        assert call(sessions[name], namespace, "step_action") == b"accepted", f"{name} could not move the arm"
    assert bridge.received["step_action"] == before + 3


def test_only_robot_bridge_may_declare_robot_bridge_queryables(fabric):
    endpoint, namespace, sessions, bridge = fabric
    impostor = Bridge(sessions["perception"], namespace)  # perception pretends to be the bridge
    try:
        for _ in range(3):
            assert call(sessions["orchestrator"], namespace, "move_to_named") == b"accepted"
        assert impostor.received == {}, "the impostor queryable received queries"
        assert bridge.received.get("move_to_named", 0) >= 3
    finally:
        impostor.queryable.undeclare()


def test_only_the_orchestrator_may_call_tamp_and_every_service_may_ask_its_health(fabric):
    endpoint, namespace, sessions, _ = fabric
    tamp = Bridge(sessions["tamp"], namespace, "tamp")
    try:
        for name in ("perception", "vla_server", "robot_bridge"):
            assert call(sessions[name], namespace, "pick", "tamp") is None, f"{name} could make tamp pick"
            assert call(sessions[name], namespace, "health", "tamp") == b"accepted"
        assert call(sessions["orchestrator"], namespace, "pick", "tamp") == b"accepted"
        assert tamp.received == {"health": 3, "pick": 1}
    finally:
        tamp.queryable.undeclare()
