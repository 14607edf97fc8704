"""The orchestrator's HTTP API and viewer as clients use them: real uvicorn on a free port, real HTTP.

Episodes run on :class:`FakeBackends` (no simulator) with the offline reasoner, which solves
"put the cup in the basket" there, or the scripted one. The viewer is loaded in headless Chromium
while an episode runs (skipped when Chromium is not installed).
"""

from __future__ import annotations

import concurrent.futures
import contextlib
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator

import httpx
import pytest
from fakes.fake_backends import FakeBackends
from pigey_protocol.errors import Cancelled
from pigey_protocol.testing import free_port, private_namespace

from pigey.errors import ConfigError
from services.orchestrator.episodes import EpisodeManager
from services.orchestrator.http_api import HttpServer, create_app
from services.orchestrator.service import HttpSettings, ping_services

INSTRUCTION = "put the cup in the basket"
TOKEN = "s3cret-token-for-tests"


class SlowBackends(FakeBackends):
    """Perceive and Pick take ``delay_s`` (or until stopped: then the call ends ``cancelled``)."""

    def __init__(self, delay_s: float = 0.3, **kwargs) -> None:
        super().__init__(**kwargs)
        self.delay_s = delay_s
        self.stop_event = threading.Event()

    def _wait(self) -> None:
        if self.stop_event.wait(self.delay_s):
            raise Cancelled("stopped")

    def perceive(self):
        self._wait()
        return super().perceive()

    def pick(self, label, detections):
        self._wait()
        return super().pick(label, detections)

    def stop(self):
        report = super().stop()
        self.stop_event.set()
        return report


class Harness:
    def __init__(self, tmp_path, backends_factory=FakeBackends, *, api_token=None, services_health=None, **kw):
        self.manager = EpisodeManager(backends_factory, tmp_path / "traces", **kw)
        extra = {"services_health": services_health} if services_health else {}
        self.server = HttpServer(create_app(self.manager, api_token=api_token, **extra), "127.0.0.1", free_port())
        self.server.start()
        headers = {"Authorization": f"Bearer {api_token}"} if api_token else {}
        self.client = httpx.Client(base_url=self.server.url, headers=headers, timeout=10.0)

    def post(self, **body) -> dict:
        response = self.client.post("/v1/episodes", json={"instruction": INSTRUCTION, **body})
        assert response.status_code == 201, response.text
        return response.json()

    def wait(self, episode_id: str, until=lambda ep: ep["final_status"] is not None, timeout_s: float = 15.0) -> dict:
        deadline = time.monotonic() + timeout_s
        while True:
            episode = self.client.get(f"/v1/episodes/{episode_id}").json()
            if until(episode):
                return episode
            assert time.monotonic() < deadline, f"timed out waiting; last: {episode}"
            time.sleep(0.02)

    def events(self, episode_id: str, **headers) -> list[tuple[str, str, dict]]:
        """(id, event, data) of every SSE event until the server ends the stream."""
        out, current = [], {}
        with self.client.stream("GET", f"/v1/episodes/{episode_id}/events", headers=headers) as response:
            assert response.status_code == 200 and response.headers["content-type"].startswith("text/event-stream")
            for line in response.iter_lines():
                if not line:
                    if current:
                        out.append((current["id"], current["event"], json.loads(current["data"])))
                    current = {}
                elif not line.startswith(":"):
                    key, _, value = line.partition(": ")
                    current[key] = value
        return out

    def close(self) -> None:
        self.client.close()
        self.manager.shutdown()
        self.server.stop()


@pytest.fixture
def harness(tmp_path) -> Iterator:
    made: list[Harness] = []

    def make(*args, **kwargs) -> Harness:
        made.append(Harness(tmp_path, *args, **kwargs))
        return made[-1]

    yield make
    for h in made:
        h.close()


# -- episodes -----------------------------------------------------------------------------------------


def test_post_runs_the_episode_and_get_and_list_report_it(harness):
    h = harness()
    created = h.post()
    assert created["status"] in ("queued", "running") and created["instruction"] == INSTRUCTION
    assert created["reasoner"] == "offline" and created["links"]["events"] == f"/v1/episodes/{created['id']}/events"
    episode = h.wait(created["id"])
    assert episode["status"] == episode["final_status"] == "done"
    names = [c["name"] for c in episode["tool_calls"]]
    assert names[0] == "Perceive" and "Pick" in names and names[-1] == "Done" and episode["steps"] == len(names)
    assert all(c["ok"] for c in episode["tool_calls"]) and episode["finished_at"] >= episode["started_at"]
    listing = h.client.get("/v1/episodes").json()
    assert listing["count"] == 1 and listing["data"][0]["id"] == created["id"]
    assert h.client.get("/v1/episodes", params={"status": "running"}).json() == {"data": [], "count": 0}
    assert h.client.get("/v1/episodes", params={"status": "done"}).json()["count"] == 1


def test_scripted_reasoner_and_conditions_from_the_body(harness):
    h = harness()
    scripted = h.post(reasoner="scripted", script=[{"name": "Perceive"}, {"name": "Done"}], max_steps=5)
    direct = h.post(condition="direct")
    assert [c["name"] for c in h.wait(scripted["id"])["tool_calls"]] == ["Perceive", "Done"]
    assert [c["name"] for c in h.wait(direct["id"])["tool_calls"]] == ["VLARollout", "Perceive", "Done"]


def test_a_scene_is_prepared_before_the_episode_and_a_failed_reset_ends_it_error(tmp_path):
    prepared = []

    def prepare(request):
        prepared.append((request.scene, request.seed))
        if request.scene == "nowhere":
            raise ValueError("invalid scene: no built-in scene 'nowhere'")

    h = Harness(tmp_path, prepare=prepare)
    try:
        ok = h.wait(h.post(scene="tabletop", seed=3)["id"])
        bad = h.wait(h.post(scene="nowhere")["id"])
        plain = h.wait(h.post()["id"])
    finally:
        h.close()
    assert (
        ok["status"] == "done"
        and plain["status"] == "done"
        and prepared == [("tabletop", 3), ("nowhere", 0), (None, 0)]
    )
    assert bad["status"] == "error" and bad["steps"] == 0 and "no built-in scene 'nowhere'" in bad["message"]


def test_a_scene_that_names_a_file_elsewhere_ends_the_episode_unknown_scene_without_its_content(tmp_path):
    """The robot bridge's own scene resolution (``task_for``) as the episode's prepare step: the HTTP
    ``scene`` field cannot make the simulator host read a file and quote it back."""
    from pigey_protocol.messages.robot_bridge import ResetRequest

    from services.robot_bridge.service import task_for

    h = Harness(tmp_path, prepare=lambda request: task_for(ResetRequest(scene=request.scene, seed=request.seed)))
    try:
        bad = [h.wait(h.post(scene=name)["id"]) for name in ("/etc/passwd", "../../../../etc/passwd.yaml")]
    finally:
        h.close()
    for episode in bad:
        assert episode["status"] == "error" and "unknown scene" in episode["message"], episode["message"]
        assert "root:" not in episode["message"]


@pytest.mark.parametrize(
    ("body", "field"),
    [
        ({}, "instruction"),
        ({"instruction": "   "}, "instruction"),
        ({"instruction": 3}, "instruction"),
        ({"instruction": "x", "condition": "sideways"}, "condition"),
        ({"instruction": "x", "reasoner": "gpt"}, "reasoner"),
        ({"instruction": "x", "max_steps": 0}, "max_steps"),
        ({"instruction": "x", "max_steps": "many"}, "max_steps"),
        ({"instruction": "x", "max_step": 5}, "max_step"),
        ({"instruction": "x", "reasoner": "scripted"}, "script"),
        ({"instruction": "x", "reasoner": "scripted", "script": [{"name": "Fly"}]}, "script.0.name"),
        ({"instruction": "x", "script": [{"name": "Done"}]}, "script"),
        ({"instruction": "x", "scene": "tabletop", "seed": -1}, "seed"),
    ],
)
def test_bad_bodies_get_422_with_a_message_naming_the_field(harness, body, field):
    h = harness()
    response = h.client.post("/v1/episodes", json=body)
    assert response.status_code == 422
    reply = response.json()
    assert field in reply["message"], reply
    assert isinstance(reply["detail"], list) and reply["detail"][0]["msg"]
    assert h.client.get("/v1/episodes").json()["count"] == 0


def test_a_body_that_is_not_json_gets_422(harness):
    response = harness().client.post("/v1/episodes", content=b"{not json", headers={"Content-Type": "application/json"})
    assert response.status_code == 422 and "JSON" in response.json()["message"]


@pytest.mark.parametrize(
    ("method", "path"),
    [
        ("GET", "/v1/episodes/nope"),
        ("GET", "/v1/episodes/nope/events"),
        ("POST", "/v1/episodes/nope/cancel"),
        ("GET", "/v1/episodes/nope/images/step_001_wrist.png"),
        ("GET", "/v1/episodes/nope/video"),
    ],
)
def test_unknown_ids_get_404_with_a_clear_message(harness, method, path):
    response = harness().client.request(method, path)
    assert response.status_code == 404
    assert response.json()["detail"] == "no episode with id 'nope'; GET /v1/episodes lists the known ones"


# -- auth ---------------------------------------------------------------------------------------------


def test_a_token_is_required_on_every_api_route_when_configured(harness):
    h = harness(api_token=TOKEN)
    bare = httpx.Client(base_url=h.server.url, timeout=10.0)
    episode = h.post()
    routes = [
        ("GET", "/v1/episodes"),
        ("GET", f"/v1/episodes/{episode['id']}"),
        ("GET", f"/v1/episodes/{episode['id']}/video"),
        ("POST", "/v1/episodes"),
        ("GET", "/v1/health"),
    ]
    for method, path in routes:
        missing = bare.request(method, path)
        assert missing.status_code == 401, path
        assert missing.headers["WWW-Authenticate"] == "Bearer" and "Bearer" in missing.json()["detail"]
        wrong = bare.request(method, path, headers={"Authorization": "Bearer wrong"})
        assert wrong.status_code == 403 and wrong.json()["detail"] == "invalid token", path
        assert bare.request(method, path, headers={"Authorization": "Basic abc"}).status_code == 401
    assert bare.get("/v1/episodes", headers={"Authorization": f"Bearer {TOKEN}"}).status_code == 200
    assert bare.get("/v1/episodes", params={"access_token": TOKEN}).status_code == 401  # never in a URL
    assert bare.post("/v1/session").status_code == 401
    # EventSource, <img>: the session cookie, set with the bearer header, for GET routes only
    opened = bare.post("/v1/session", headers={"Authorization": f"Bearer {TOKEN}"})
    cookie = opened.headers["set-cookie"]
    assert opened.status_code == 200 and "HttpOnly" in cookie and "SameSite=strict" in cookie and TOKEN not in cookie
    assert bare.get("/v1/episodes").status_code == 200 and bare.get("/v1/health").status_code == 200
    assert bare.post("/v1/episodes", json={"instruction": INSTRUCTION}).status_code == 401  # not for POST
    bare.cookies.clear()
    bare.cookies.set("pigey_session", "forged-ticket")
    assert bare.get("/v1/episodes").status_code == 401
    bare.cookies.clear()
    assert h.wait(episode["id"])["status"] == "done"
    assert bare.get("/").status_code == 200 and bare.get("/viewer/app.js").status_code == 200  # static, no data
    bare.close()


def test_without_a_token_the_api_is_open_on_loopback(harness):
    assert harness().client.get("/v1/episodes", headers={"Authorization": "Bearer anything"}).status_code == 200


@pytest.mark.parametrize("host", ["0.0.0.0", "192.168.1.20", "::", "robot.example.org"])
def test_binding_a_non_loopback_address_without_a_token_is_refused(host):
    with pytest.raises(ConfigError, match="PIGEY_API_TOKEN"):
        HttpSettings.load(env={"PIGEY_HTTP_HOST": host})
    for placeholder in ("change-me-to-a-long-random-string", "<token>", "your-api-token", "abc"):
        with pytest.raises(ConfigError, match="PIGEY_API_TOKEN"):  # the .env.example one is no secret
            HttpSettings.load(env={"PIGEY_HTTP_HOST": host, "PIGEY_API_TOKEN": placeholder})
    settings = HttpSettings.load(env={"PIGEY_HTTP_HOST": host, "PIGEY_API_TOKEN": TOKEN})
    assert settings.api_token == TOKEN and TOKEN not in repr(settings)


@pytest.mark.parametrize("host", ["127.0.0.1", "::1", "localhost"])
def test_loopback_needs_no_token_and_flags_override_the_environment(host):
    settings = HttpSettings.load(env={"PIGEY_HTTP_HOST": host, "PIGEY_HTTP_PORT": "9000"}, options={"http_port": 9100})
    assert settings.port == 9100 and settings.api_token is None
    with pytest.raises(ConfigError, match="PIGEY_REASONER"):
        HttpSettings.load(env={"PIGEY_REASONER": "ofline"})


# -- events -------------------------------------------------------------------------------------------


def test_events_stream_the_history_then_live_steps_and_end_after_episode_end(harness):
    h = harness(lambda: SlowBackends(0.1))
    episode = h.post()
    events = h.events(episode["id"])
    kinds = [kind for _, kind, _ in events]
    assert kinds[0] == "episode_start" and kinds[-1] == "episode_end" and kinds.count("episode_end") == 1
    assert [int(i) for i, _, _ in events] == list(range(len(events)))
    results = [data for _, kind, data in events if kind == "tool_result"]
    assert [r["step"] for r in results] == list(range(1, len(results) + 1))
    assert results[0]["call"]["name"] == "Perceive" and results[-1]["call"]["name"] == "Done"
    assert all(data["episode_id"] == episode["id"] for _, _, data in events)
    assert events[-1][2]["final_status"] == "done"
    # Image URLs in the events are served as PNG files.
    url = results[0]["image_urls"][0]
    image = h.client.get(url)
    assert image.status_code == 200 and image.headers["content-type"] == "image/png"
    assert image.content.startswith(b"\x89PNG")
    # The same history again after the end; Last-Event-ID resumes after an event; 204 once nothing follows.
    assert h.events(episode["id"]) == events
    assert h.events(episode["id"], **{"Last-Event-ID": "2"}) == events[3:]
    last = events[-1][0]
    assert h.client.get(f"/v1/episodes/{episode['id']}/events", headers={"Last-Event-ID": last}).status_code == 204


def test_an_idle_stream_gets_keepalives_and_a_closed_one_is_unsubscribed(harness, monkeypatch):
    import services.orchestrator.http_api as http_api

    monkeypatch.setattr(http_api, "SSE_KEEPALIVE_S", 0.1)
    h = harness(lambda: SlowBackends(0.6))
    episode = h.post()
    lines = []
    with h.client.stream("GET", f"/v1/episodes/{episode['id']}/events") as response:
        for line in response.iter_lines():
            lines.append(line)
            if line == ": keepalive":
                break
    assert "event: episode_start" in lines
    record = h.manager.get(episode["id"])
    deadline = time.monotonic() + 3
    while record._subscribers:
        assert time.monotonic() < deadline, "the closed stream is still subscribed"
        time.sleep(0.02)


def test_trace_files_are_served_without_path_traversal(harness, tmp_path):
    h = harness()
    episode = h.wait(h.post()["id"])
    base = f"/v1/episodes/{episode['id']}"
    video = h.client.get(f"{base}/video")
    assert video.status_code == 200 and video.headers["content-type"] == "video/mp4" and len(video.content) > 1000
    (tmp_path / "secret.png").write_bytes(b"\x89PNG secret")
    for name in ["..%2F..%2F..%2Fsecret.png", "%2e%2e%2fresult.json", "%2e%2e", "result.json", "step_999_wrist.png"]:
        response = h.client.get(f"{base}/images/{name}")
        assert response.status_code == 404, name
        assert b"secret" not in response.content
    assert h.client.get(f"{base}/images/../../../../secret.png").status_code == 404  # normalised by the client


# -- cancel -------------------------------------------------------------------------------------------


def test_cancel_of_a_running_episode_stops_the_arm_and_ends_it_cancelled(harness):
    backends = SlowBackends(delay_s=30.0)
    h = harness(lambda: backends)
    episode = h.post()
    h.wait(episode["id"], until=lambda ep: ep["status"] == "running")
    started = time.monotonic()
    response = h.client.post(f"/v1/episodes/{episode['id']}/cancel")
    assert response.status_code == 200 and response.json()["cancel_requested"] is True
    ended = h.wait(episode["id"], timeout_s=5.0)
    assert ended["status"] == "cancelled" and time.monotonic() - started < 5.0
    assert backends.stopped >= 1 and ended["stop"] == "stopped"  # the stop's acknowledgement, in the status
    stops = [e for _, kind, e in h.events(episode["id"]) if kind == "stop"]
    assert stops and stops[0]["robot_acknowledged"] and stops[0]["reason"] == "cancel"
    again = h.client.post(f"/v1/episodes/{episode['id']}/cancel")
    assert again.status_code == 409 and "already ended cancelled" in again.json()["detail"]
    assert h.events(episode["id"])[-1][2]["final_status"] == "cancelled"


def test_cancel_of_a_queued_episode_ends_it_without_running(harness):
    backends = SlowBackends(delay_s=30.0)
    h = harness(lambda: backends)
    first, second = h.post(), h.post()
    h.wait(first["id"], until=lambda ep: ep["status"] == "running")
    assert h.client.get(f"/v1/episodes/{second['id']}").json()["queue_position"] == 0
    assert h.client.post(f"/v1/episodes/{second['id']}/cancel").json()["status"] == "cancelled"
    events = h.events(second["id"])
    assert [kind for _, kind, _ in events] == ["episode_end"] and events[0][2]["steps"] == 0
    h.client.post(f"/v1/episodes/{first['id']}/cancel")
    assert h.wait(first["id"])["status"] == "cancelled"
    assert [name for name, _ in backends.calls].count("perceive") <= 1  # the second never touched the robot


# -- concurrency --------------------------------------------------------------------------------------


class RecordingBackends(FakeBackends):
    """A fresh world per episode; every call goes to one shared log (to check episodes never overlap)."""

    def __init__(self, log: list, lock: threading.Lock) -> None:
        super().__init__()
        self.log, self.lock = log, lock

    def __getattribute__(self, name):
        attr = super().__getattribute__(name)
        if name in ("perceive", "pick", "drop_above", "release", "go_home", "rollout", "observe"):
            with super().__getattribute__("lock"):
                super().__getattribute__("log").append(id(self))
        return attr


def test_concurrent_posts_are_queued_or_refused_none_lost_none_interleaved(harness):
    log: list[int] = []
    lock = threading.Lock()
    h = harness(lambda: RecordingBackends(log, lock), max_queue=6)

    def post(_):
        return httpx.post(f"{h.server.url}/v1/episodes", json={"instruction": INSTRUCTION}, timeout=10.0)

    with concurrent.futures.ThreadPoolExecutor(20) as pool:
        responses = list(pool.map(post, range(20)))
    codes = sorted(r.status_code for r in responses)
    assert set(codes) <= {201, 429} and codes.count(201) >= 6, codes
    refused = [r for r in responses if r.status_code == 429]
    assert all("already waiting" in r.json()["detail"] and r.headers["Retry-After"] for r in refused)
    accepted = {r.json()["id"] for r in responses if r.status_code == 201}
    assert len(accepted) == codes.count(201)
    finals = [h.wait(i, timeout_s=30.0) for i in accepted]
    assert all(ep["status"] == "done" for ep in finals)
    assert {ep["id"] for ep in h.client.get("/v1/episodes").json()["data"]} == accepted
    # One episode at a time: each backend's calls form one contiguous run, and episodes do not overlap.
    runs = [owner for i, owner in enumerate(log) if i == 0 or log[i - 1] != owner]
    assert len(runs) == len(set(runs)) == len(accepted)
    spans = []
    for episode_id in accepted:
        events = h.events(episode_id)
        steps = [d["step"] for _, k, d in events if k == "tool_result"]
        assert steps == list(range(1, len(steps) + 1)) and events[0][1] == "episode_start"
        spans.append((events[0][2]["t"], events[-1][2]["t"]))
    spans.sort()
    assert all(a_end <= b_start for (_, a_end), (b_start, _) in zip(spans, spans[1:], strict=False))


# -- health and schema --------------------------------------------------------------------------------


class _Health:
    ready, backend = True, "mujoco"


class _Client:
    def __init__(self, fail: bool) -> None:
        self.fail = fail

    def health(self, timeout_s):
        if self.fail:
            raise TimeoutError("no reply in 2.0 s")
        return _Health(), 0.0012


def test_health_lists_each_service_with_liveness_latency_and_backend(harness):
    rows = ping_services({"robot_bridge": _Client(False), "tamp": _Client(True)})
    assert rows["robot_bridge"] == {"live": True, "latency_ms": 1.2, "backend": "mujoco"}
    assert rows["tamp"]["live"] is False and "no reply" in rows["tamp"]["error"]
    h = harness(services_health=lambda: rows)
    health = h.client.get("/v1/health").json()
    assert health["status"] == "degraded" and health["orchestrator"]["live"] is True
    assert health["services"]["robot_bridge"] == {"live": True, "latency_ms": 1.2, "backend": "mujoco", "error": None}
    assert health["services"]["tamp"]["live"] is False


def test_openapi_describes_every_route(harness):
    schema = harness().client.get("/openapi.json").json()
    paths = schema["paths"]
    for path in [
        "/v1/episodes",
        "/v1/episodes/{episode_id}",
        "/v1/episodes/{episode_id}/events",
        "/v1/episodes/{episode_id}/cancel",
        "/v1/health",
    ]:
        assert path in paths, path
    assert {"EpisodeCreate", "EpisodePublic", "EpisodesPublic", "HealthPublic"} <= schema["components"][
        "schemas"
    ].keys()
    assert "post" in paths["/v1/episodes"] and "get" in paths["/v1/episodes"]


# -- the served process -------------------------------------------------------------------------------


def test_pigey_serve_orchestrator_serves_http_and_stops_on_sigterm(router_endpoint, tmp_path):
    port = free_port()
    env = {
        **os.environ,
        "PIGEY_NAMESPACE": private_namespace(),
        "PIGEY_ZENOH_CONNECT": router_endpoint,
        "PIGEY_TRACE_DIR": str(tmp_path / "traces"),
        "PIGEY_API_TOKEN": TOKEN,
        "PIGEY_LOG_FORMAT": "json",
    }
    proc = subprocess.Popen(
        [sys.executable, "-m", "pigey", "serve", "orchestrator", "--http-port", str(port)],
        env=env,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        client = httpx.Client(base_url=f"http://127.0.0.1:{port}", headers={"Authorization": f"Bearer {TOKEN}"})
        deadline = time.monotonic() + 30
        while True:
            with contextlib.suppress(httpx.TransportError):
                health = client.get("/v1/health")
                break
            assert proc.poll() is None and time.monotonic() < deadline
            time.sleep(0.1)
        body = health.json()
        assert health.status_code == 200 and body["status"] == "degraded"  # no backend service is running
        assert set(body["services"]) == {"robot_bridge", "perception", "tamp", "vla_server"}
        assert not any(s["live"] for s in body["services"].values())
        assert client.get("/").status_code == 200
        client.close()
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=15) == 0
    finally:
        proc.kill()
        stderr = proc.communicate()[1]
    assert TOKEN not in stderr
    assert f"http://127.0.0.1:{port}" in stderr


def test_pigey_serve_orchestrator_refuses_a_public_address_without_a_token(router_endpoint):
    env = {**os.environ, "PIGEY_ZENOH_CONNECT": router_endpoint, "PIGEY_HTTP_HOST": "0.0.0.0"}
    env.pop("PIGEY_API_TOKEN", None)
    result = subprocess.run(
        [sys.executable, "-m", "pigey", "serve", "orchestrator"], env=env, capture_output=True, text=True, timeout=30
    )
    assert result.returncode == 2 and "without a token" in result.stderr and "PIGEY_API_TOKEN" in result.stderr


# -- viewer -------------------------------------------------------------------------------------------

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser") or shutil.which("google-chrome")


@pytest.mark.skipif(CHROMIUM is None, reason="headless Chromium is not installed (apt-get install chromium)")
def test_the_viewer_shows_the_steps_of_a_running_episode_in_headless_chromium(harness, tmp_path):
    h = harness(lambda: SlowBackends(0.4))
    episode = h.post()
    h.wait(episode["id"], until=lambda ep: ep["steps"] >= 1)
    assert h.client.get(f"/v1/episodes/{episode['id']}").json()["status"] == "running"  # loaded mid-episode
    profile = tmp_path / "chromium-profile"
    profile.mkdir()
    flags = "--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
    flags += " --disable-component-update --disable-sync"
    dom = subprocess.run(
        [
            CHROMIUM,
            *flags.split(),
            f"--user-data-dir={profile}",
            "--dump-dom",
            "--virtual-time-budget=5000",
            f"{h.server.url}/?episode={episode['id']}",
        ],
        capture_output=True,
        text=True,
        timeout=45,
    ).stdout
    (tmp_path / "dom.html").write_text(dom)
    assert f'<h2 id="episode-instruction">{INSTRUCTION}</h2>' in dom
    assert 'class="step ok" data-tool="Perceive" data-step="1"' in dom
    assert 'data-tool="Pick"' in dom and 'Step 2: Pick(label="cup")' in dom
    assert "look at the scene first" in dom  # the reasoner's thought for step 1
    assert f'src="/v1/episodes/{episode["id"]}/images/step_001_wrist.png"' in dom
    assert h.wait(episode["id"])["status"] == "done"


# -- resources ----------------------------------------------------------------------------------------


def test_slow_header_sockets_are_closed_and_the_server_keeps_serving(tmp_path):
    """Slowloris: 40 sockets each trickling a request's headers a byte at a time are all closed by the
    header deadline (1 s here; the default, PIGEY_HTTP_HEADER_TIMEOUT_S, is 10 s), well within 30 s."""
    import socket

    from pigey.settings import OrchestratorSettings

    assert OrchestratorSettings.from_env({}).http_header_timeout_s <= 30
    manager = EpisodeManager(FakeBackends, tmp_path / "traces")
    server = HttpServer(create_app(manager), "127.0.0.1", free_port(), header_timeout_s=1.0).start()
    try:
        socks = []
        for _ in range(40):
            sock = socket.create_connection(("127.0.0.1", server.port), timeout=5)
            sock.sendall(b"GET /v1/episodes HTTP/1.1\r\nHost: x\r\n")
            socks.append(sock)
        started, open_ = time.monotonic(), set(range(len(socks)))
        while open_ and time.monotonic() - started < 30:
            for i in list(open_):
                try:
                    socks[i].sendall(b"X")  # one more header byte, never the blank line
                    socks[i].settimeout(0.01)
                    if socks[i].recv(1) == b"":
                        open_.discard(i)
                except (TimeoutError, BlockingIOError):
                    pass
                except OSError:  # reset or broken pipe: closed by the server
                    open_.discard(i)
            time.sleep(0.2)
        closed_after = time.monotonic() - started
        for sock in socks:
            sock.close()
        assert not open_, f"{len(open_)} of {len(socks)} slow-header sockets still open after {closed_after:.0f} s"
        assert httpx.get(f"{server.url}/v1/episodes", timeout=10).status_code == 200
    finally:
        server.stop()
        manager.shutdown()


def test_connections_beyond_the_cap_get_503(tmp_path):
    import socket

    manager = EpisodeManager(FakeBackends, tmp_path / "traces")
    server = HttpServer(create_app(manager), "127.0.0.1", free_port(), max_connections=4).start()
    try:
        held = [socket.create_connection(("127.0.0.1", server.port), timeout=5) for _ in range(5)]
        deadline = time.monotonic() + 15  # until the server has accepted them all
        while httpx.get(f"{server.url}/v1/episodes", timeout=10).status_code != 503:
            assert time.monotonic() < deadline, "5 held connections and a cap of 4, yet no 503"
            time.sleep(0.1)
        for sock in held:
            sock.close()
        deadline = time.monotonic() + 15
        while httpx.get(f"{server.url}/v1/episodes", timeout=10).status_code != 200:
            assert time.monotonic() < deadline, "the server did not recover after the held connections closed"
            time.sleep(0.1)
    finally:
        server.stop()
        manager.shutdown()


def test_swagger_ui_is_served_from_local_assets_not_a_cdn(harness):
    client = harness().client
    page = client.get("/docs")
    assert page.status_code == 200 and "/docs-assets/swagger-ui-bundle.js" in page.text
    assert "https://" not in page.text and "http://" not in page.text  # nothing fetched from elsewhere
    for asset in ("swagger-ui-bundle.js", "swagger-ui.css"):
        assert client.get(f"/docs-assets/{asset}").status_code == 200
