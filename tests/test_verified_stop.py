"""The verified stop (``RemoteBackends.stop``): the robot stop first, retried until acknowledged, the
TAMP and VLA cancels beside it, and a report of what answered. Clients are stand-ins that record
when each call arrived."""

from __future__ import annotations

import threading
import time

from pigey_protocol import RpcTimeout, Unavailable
from pigey_protocol.messages.common import CancelReply

from services.orchestrator import backends as backends_module
from services.orchestrator.backends import RemoteBackends


class Client:
    """Answers ``stop``/``cancel`` after ``delay_s``; the first ``failures`` calls raise ``error``."""

    def __init__(self, log: list, name: str, delay_s: float = 0.0, failures: int = 0, error=Unavailable) -> None:
        self.log, self.name, self.delay_s, self.failures, self.error = log, name, delay_s, failures, error
        self.lock = threading.Lock()

    def call(self, method, request=None, timeout_s=None):
        with self.lock:
            self.log.append((self.name, time.monotonic()))
            fail = self.failures > 0
            self.failures -= 1
        time.sleep(self.delay_s)
        if fail:
            raise self.error(f"{self.name} does not answer")
        return CancelReply(was_running=True)


def backends(log, robot: Client, tamp_delay_s: float = 0.0, vla_delay_s: float = 0.0) -> RemoteBackends:
    return RemoteBackends(
        robot, Client(log, "perception"), Client(log, "tamp", tamp_delay_s), Client(log, "vla", vla_delay_s)
    )


def test_the_robot_stop_is_retried_until_acknowledged_with_the_cancels_in_parallel():
    log: list = []
    robot = Client(log, "robot", failures=2, error=RpcTimeout)
    started = time.monotonic()
    report = backends(log, robot, tamp_delay_s=0.3).stop()
    assert report.status == "stopped" and report.robot_acknowledged
    assert report.attempts == 3 and len(report.errors) == 2
    assert log[0][0] == "robot"  # the arm first
    tamp_at = next(t for name, t in log if name == "tamp")
    assert tamp_at - started < 0.5  # the cancels did not wait for the robot's retries
    assert report.cancels["vla_server"] == "acknowledged"
    assert report.cancels["tamp"] in ("acknowledged", "pending")


def test_a_stop_never_acknowledged_is_reported_unconfirmed(monkeypatch):
    monkeypatch.setattr(backends_module, "STOP_DEADLINE_S", 0.4)
    log: list = []
    report = backends(log, Client(log, "robot", failures=10**6)).stop()
    assert report.status == "stop_unconfirmed" and not report.robot_acknowledged
    assert report.attempts >= 2 and report.robot_ms is None
    assert report.to_json()["status"] == "stop_unconfirmed"


def test_the_stop_returns_once_the_robot_answers_even_if_a_cancel_hangs():
    log: list = []
    started = time.monotonic()
    report = backends(log, Client(log, "robot"), vla_delay_s=2.0).stop()
    assert time.monotonic() - started < 1.0
    assert report.status == "stopped" and report.cancels["vla_server"] == "pending"
