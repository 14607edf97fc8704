"""The orchestrator's HTTP API (DESIGN.md section 4) and the web viewer, on FastAPI.

Routes (all under ``/v1`` need ``Authorization: Bearer <PIGEY_API_TOKEN>`` when a token is set;
``?access_token=<token>`` is accepted too, for ``EventSource`` and ``<img>``, which cannot send
headers):

- ``POST /v1/episodes`` (:class:`EpisodeCreate`) → 201 :class:`EpisodePublic`; 429 when the queue
  is full; 422 for a bad body (``detail`` as FastAPI gives it, plus one readable ``message``).
- ``GET /v1/episodes`` → :class:`EpisodesPublic` (newest first); ``GET /v1/episodes/{id}`` → 404
  for an unknown id.
- ``GET /v1/episodes/{id}/events``: server-sent events, the history then live events, one SSE
  event per trace event (``event:`` its kind, ``id:`` its index, ``data:`` the JSON record); the
  stream ends after ``episode_end``. ``Last-Event-ID`` resumes; 204 once there is nothing more.
- ``POST /v1/episodes/{id}/cancel``: queued → ``cancelled`` without running; running → the arm is
  stopped and the episode ends ``cancelled``; 409 when it has already ended.
- ``GET /v1/episodes/{id}/images/{name}`` (PNG of a step), ``GET /v1/episodes/{id}/video`` (MP4).
- ``GET /v1/health``: each backend service's liveness, round-trip latency and backend name.
- ``GET /`` the viewer (static, no data, no token needed), ``/openapi.json``, ``/docs``.

Tokens are compared in constant time and never logged (uvicorn's access log is off; the request
log here writes the path without its query string).
"""

from __future__ import annotations

import asyncio
import contextlib
import ipaddress
import json
import logging
import re
import secrets
import socket
import threading
import time
from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path
from typing import Annotated, Any, Literal

import uvicorn
from fastapi import APIRouter, Depends, FastAPI, Header, HTTPException, Query, Request, status
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
from fastapi.staticfiles import StaticFiles
from pydantic import BaseModel, ConfigDict, Field, StringConstraints, model_validator

from .episodes import (
    EpisodeEnded,
    EpisodeManager,
    EpisodeRecord,
    EpisodeRequest,
    QueueFull,
    ReasonerUnavailable,
    ShuttingDown,
    UnknownEpisode,
)
from .errors import OrchestratorError
from .loop import CONDITIONS, FINAL_STATUSES
from .reasoners.base import REASONERS
from .tools import TOOLS_BY_NAME

log = logging.getLogger("pigey.orchestrator.http")

VIEWER_DIR = Path(__file__).parent / "viewer"
IMAGE_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*\.png$")
SSE_KEEPALIVE_S = 15.0

ReasonerName = Literal[tuple(REASONERS)]  # type: ignore[valid-type]
ConditionName = Literal[tuple(CONDITIONS)]  # type: ignore[valid-type]
ToolName = Literal[tuple(TOOLS_BY_NAME)]  # type: ignore[valid-type]
EpisodeStatus = Literal[("queued", "running", *FINAL_STATUSES)]  # type: ignore[valid-type]
ServicesHealth = Callable[[], dict[str, dict[str, Any]]]


# -- models -----------------------------------------------------------------------------------------


class ToolCallIn(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: ToolName
    args: dict[str, Any] = Field(default_factory=dict)


class EpisodeCreate(BaseModel):
    """A new episode. ``script`` is the list of tool calls the ``scripted`` reasoner replays."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={"examples": [{"instruction": "put the cup in the basket", "reasoner": "offline"}]},
    )
    instruction: Annotated[str, StringConstraints(strip_whitespace=True, min_length=1, max_length=2000)]
    reasoner: ReasonerName | None = Field(None, description="default: the server's PIGEY_REASONER")
    condition: ConditionName = "agentic"
    max_steps: int = Field(40, ge=1, le=500, description="T_max: tool calls, refused ones included")
    max_consecutive_failures: int = Field(5, ge=1, le=100)
    rollout_steps: int = Field(300, ge=1, le=10_000, description="control steps of one VLARollout")
    script: list[ToolCallIn] | None = Field(None, max_length=500, description="tool calls for reasoner=scripted")
    scene: Annotated[str, StringConstraints(strip_whitespace=True, min_length=1, max_length=200)] | None = Field(
        None, description="simulation only: reset the world to this built-in scene (`pigey scenes`) first"
    )
    seed: int = Field(0, ge=0, description="with scene: the placement seed")

    def to_request(self, default_reasoner: str) -> EpisodeRequest:
        """The manager's request: every field as given, the server's reasoner when none is named,
        and the script as the scripted reasoner's ``calls``."""
        options = {"calls": [(c.name, c.args) for c in self.script]} if self.script is not None else {}
        fields = self.model_dump(exclude={"reasoner", "script"})
        return EpisodeRequest(**fields, reasoner=self.reasoner or default_reasoner, reasoner_options=options)

    @model_validator(mode="after")
    def _script_only_for_scripted(self) -> EpisodeCreate:
        if self.reasoner == "scripted" and self.script is None:
            raise ValueError("reasoner 'scripted' needs 'script': a list of {name, args} tool calls")
        if self.script is not None and self.reasoner != "scripted":
            raise ValueError("'script' is only for reasoner 'scripted'")
        return self


class ToolCallPublic(BaseModel):
    name: str | None
    args: dict[str, Any]
    ok: bool
    failure: str | None = None


class EpisodeLinks(BaseModel):
    self: str
    events: str
    cancel: str
    video: str


class EpisodePublic(BaseModel):
    id: str
    instruction: str
    reasoner: str
    condition: str
    max_steps: int
    status: EpisodeStatus
    final_status: str | None = Field(None, description="set once the episode has ended")
    message: str = ""
    steps: int = Field(0, description="tool calls made")
    tool_calls: list[ToolCallPublic]
    created_at: datetime
    started_at: datetime | None = None
    finished_at: datetime | None = None
    wall_s: float | None = None
    queue_position: int | None = Field(None, description="0 = runs next; null unless queued")
    cancel_requested: bool = False
    stop: Literal["stopped", "stop_unconfirmed"] | None = Field(
        None, description="the latest robot stop: acknowledged by robot_bridge, or never acknowledged"
    )
    trace_dir: str | None = None
    events: int = Field(0, description="events recorded so far")
    links: EpisodeLinks


class EpisodesPublic(BaseModel):
    data: list[EpisodePublic]
    count: int


class ServiceHealth(BaseModel):
    live: bool
    latency_ms: float | None = None
    backend: str | None = None
    error: str | None = None


class OrchestratorHealth(BaseModel):
    live: bool = True
    queued: int
    running: str | None = None
    auth: bool


class HealthPublic(BaseModel):
    status: Literal["ok", "degraded"]
    orchestrator: OrchestratorHealth
    services: dict[str, ServiceHealth]


class Message(BaseModel):
    detail: str


def _ts(value: float | None) -> datetime | None:
    return None if value is None else datetime.fromtimestamp(value, UTC)


def to_public(record: EpisodeRecord, manager: EpisodeManager) -> EpisodePublic:
    snap = record.snapshot()
    base = f"/v1/episodes/{record.id}"
    return EpisodePublic(
        **{k: v for k, v in snap.items() if k not in ("created_at", "started_at", "finished_at")},
        created_at=_ts(snap["created_at"]),
        started_at=_ts(snap["started_at"]),
        finished_at=_ts(snap["finished_at"]),
        queue_position=manager.queue_position(record.id) if snap["status"] == "queued" else None,
        links=EpisodeLinks(self=base, events=f"{base}/events", cancel=f"{base}/cancel", video=f"{base}/video"),
    )


# -- auth -------------------------------------------------------------------------------------------


def is_loopback(host: str) -> bool:
    if host.strip("[]").lower() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False  # a host name: it may resolve to anything; treat it as exposed


def check_bind(host: str, api_token: str | None) -> None:
    """Refuse to expose the API beyond loopback without a token."""
    if not api_token and not is_loopback(host):
        raise OrchestratorError(
            f"refusing to serve the HTTP API on {host!r} without a token: anyone who can reach it could move "
            "the robot. Set PIGEY_API_TOKEN (clients then send 'Authorization: Bearer <token>') or bind 127.0.0.1."
        )


_bearer = HTTPBearer(auto_error=False, description="PIGEY_API_TOKEN, when the server has one")


def require_token(
    request: Request,
    credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)],
    access_token: Annotated[str | None, Query(include_in_schema=False)] = None,
) -> None:
    """401 without a token, 403 with a wrong one; nothing to check when the server has no token."""
    expected: bytes | None = request.app.state.api_token
    if expected is None:
        return
    given = credentials.credentials if credentials is not None else access_token
    if not given:
        raise HTTPException(
            status.HTTP_401_UNAUTHORIZED,
            "missing token: send 'Authorization: Bearer <PIGEY_API_TOKEN>'",
            headers={"WWW-Authenticate": "Bearer"},
        )
    if not secrets.compare_digest(given.encode(), expected):
        raise HTTPException(status.HTTP_403_FORBIDDEN, "invalid token")


def get_manager(request: Request) -> EpisodeManager:
    return request.app.state.manager


ManagerDep = Annotated[EpisodeManager, Depends(get_manager)]


def get_record(episode_id: str, manager: ManagerDep) -> EpisodeRecord:
    try:
        return manager.get(episode_id)
    except UnknownEpisode as exc:
        raise HTTPException(status.HTTP_404_NOT_FOUND, str(exc)) from None


RecordDep = Annotated[EpisodeRecord, Depends(get_record)]


# -- app --------------------------------------------------------------------------------------------


def _no_services() -> dict[str, dict[str, Any]]:
    return {}


MAX_BODY_BYTES = 1_000_000  # an episode request is a few hundred bytes; a larger body is refused with 413


class BodyLimit:
    """ASGI middleware: refuse request bodies over ``limit`` bytes with 413, declared or streamed."""

    def __init__(self, app, limit: int = MAX_BODY_BYTES) -> None:
        self.app, self.limit = app, limit

    async def __call__(self, scope, receive, send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = dict(scope.get("headers") or []).get(b"content-length")
        if declared is not None and declared.isdigit() and int(declared) > self.limit:
            await self._refuse(send)
            return
        # read the whole (small) body first, so an oversize stream is refused before the app sees it
        messages, seen = [], 0
        while True:
            message = await receive()
            messages.append(message)
            if message["type"] != "http.request":
                break
            seen += len(message.get("body", b""))
            if seen > self.limit:
                await self._refuse(send)
                return
            if not message.get("more_body", False):
                break

        async def replay():
            return messages.pop(0) if messages else await receive()

        await self.app(scope, replay, send)

    async def _refuse(self, send) -> None:
        body = json.dumps(
            {"detail": "request body too large", "message": f"request bodies are limited to {self.limit} bytes"}
        ).encode()
        await send(
            {
                "type": "http.response.start",
                "status": 413,
                "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())],
            }
        )
        await send({"type": "http.response.body", "body": body})


def create_app(
    manager: EpisodeManager,
    *,
    api_token: str | None = None,
    services_health: ServicesHealth = _no_services,
    default_reasoner: str = "offline",
) -> FastAPI:
    app = FastAPI(
        title="Pigey orchestrator",
        version="0.1.0",
        description="Submit instructions, follow episodes live, cancel them. See DESIGN.md section 4.",
    )
    app.state.manager = manager
    app.state.api_token = api_token.encode() if api_token else None
    app.add_middleware(BodyLimit, limit=MAX_BODY_BYTES)
    api = APIRouter(prefix="/v1", dependencies=[Depends(require_token)])

    @app.exception_handler(RequestValidationError)
    async def _validation_error(request: Request, exc: RequestValidationError) -> JSONResponse:
        errors = exc.errors()
        parts = []
        for err in errors:
            loc = ".".join(str(p) for p in err.get("loc", ()) if p != "body") or "body"
            parts.append(f"{loc}: {err.get('msg', 'invalid')}")
        detail = [{k: v for k, v in err.items() if k in ("type", "loc", "msg")} for err in errors]
        return JSONResponse(status_code=422, content={"detail": detail, "message": "; ".join(parts)})

    @app.middleware("http")
    async def _request_log(request: Request, call_next):
        started = time.perf_counter()
        response = await call_next(request)
        log.debug(  # the path only: a query string may carry the access token
            "%s %s -> %d in %.1f ms",
            request.method,
            request.url.path,
            response.status_code,
            (time.perf_counter() - started) * 1e3,
        )
        return response

    # -- episodes ---------------------------------------------------------------------------------

    @api.post(
        "/episodes",
        status_code=status.HTTP_201_CREATED,
        response_model=EpisodePublic,
        responses={429: {"model": Message}, 503: {"model": Message}},
        summary="Queue an episode",
    )
    def create_episode(body: EpisodeCreate) -> EpisodePublic:
        request = body.to_request(default_reasoner)
        try:
            record = manager.submit(request)
        except QueueFull as exc:
            raise HTTPException(status.HTTP_429_TOO_MANY_REQUESTS, str(exc), headers={"Retry-After": "5"}) from None
        except ShuttingDown as exc:
            raise HTTPException(status.HTTP_503_SERVICE_UNAVAILABLE, str(exc)) from None
        except ReasonerUnavailable as exc:
            return JSONResponse(  # type: ignore[return-value]
                status_code=422,
                content={
                    "detail": [{"type": "reasoner_unavailable", "loc": ["body", "reasoner"], "msg": str(exc)}],
                    "message": f"reasoner: {exc}",
                },
            )
        return to_public(record, manager)

    @api.get("/episodes", response_model=EpisodesPublic, summary="Every known episode, newest first")
    def list_episodes(
        limit: Annotated[int, Query(ge=1, le=1000)] = 100,
        status_: Annotated[EpisodeStatus | None, Query(alias="status")] = None,
    ) -> EpisodesPublic:
        records = [r for r in manager.list() if status_ is None or r.status == status_]
        return EpisodesPublic(data=[to_public(r, manager) for r in records[:limit]], count=len(records))

    @api.get("/episodes/{episode_id}", response_model=EpisodePublic, responses={404: {"model": Message}})
    def get_episode(record: RecordDep) -> EpisodePublic:
        return to_public(record, manager)

    @api.post(
        "/episodes/{episode_id}/cancel",
        response_model=EpisodePublic,
        responses={404: {"model": Message}, 409: {"model": Message}},
        summary="Cancel a queued or running episode (stops the arm)",
    )
    def cancel_episode(record: RecordDep) -> EpisodePublic:
        try:
            manager.cancel(record.id)
        except EpisodeEnded as exc:
            raise HTTPException(status.HTTP_409_CONFLICT, str(exc)) from None
        return to_public(record, manager)

    @api.get(
        "/episodes/{episode_id}/events",
        response_class=StreamingResponse,
        responses={
            200: {"content": {"text/event-stream": {}}, "description": "history, then live events"},
            204: {"description": "the episode has ended and nothing follows Last-Event-ID"},
            404: {"model": Message},
        },
        summary="Server-sent events of one episode",
    )
    async def episode_events(
        record: RecordDep,
        last_event_id: Annotated[str | None, Header(alias="Last-Event-ID")] = None,
    ) -> Response:
        skip = 0
        if last_event_id is not None:
            try:
                skip = int(last_event_id) + 1
            except ValueError:
                raise HTTPException(status.HTTP_400_BAD_REQUEST, "Last-Event-ID must be an event index") from None
        sub = record.subscribe(asyncio.get_running_loop())
        if skip >= len(sub.history) and sub.history and sub.history[-1].get("kind") == "episode_end":
            sub.close()
            return Response(status_code=status.HTTP_204_NO_CONTENT)  # tells EventSource to stop reconnecting

        async def stream():
            index = 0
            try:
                for event in sub.history:
                    if index >= skip:
                        yield _sse(record.id, index, event)
                    index += 1
                    if event.get("kind") == "episode_end":
                        return
                while True:
                    try:
                        event = await asyncio.wait_for(sub.queue.get(), SSE_KEEPALIVE_S)
                    except TimeoutError:
                        yield b": keepalive\n\n"
                        continue
                    if index >= skip:
                        yield _sse(record.id, index, event)
                    index += 1
                    if event.get("kind") == "episode_end":
                        return
            finally:
                sub.close()

        return StreamingResponse(
            stream(),
            media_type="text/event-stream",
            headers={"Cache-Control": "no-cache", "X-Accel-Buffering": "no"},
        )

    @api.get(
        "/episodes/{episode_id}/images/{name}",
        response_class=FileResponse,
        responses={200: {"content": {"image/png": {}}}, 404: {"model": Message}},
        summary="An image a step returned (names from tool_result events)",
    )
    def episode_image(record: RecordDep, name: str) -> FileResponse:
        name = name.removeprefix("images/")
        if not IMAGE_NAME.match(name) or ".." in name:
            raise HTTPException(status.HTTP_404_NOT_FOUND, f"no image {name!r}: names look like step_001_wrist.png")
        path = _trace_file(record, "images", name)
        return FileResponse(path, media_type="image/png")

    @api.get(
        "/episodes/{episode_id}/video",
        response_class=FileResponse,
        responses={200: {"content": {"video/mp4": {}}}, 404: {"model": Message}},
        summary="The episode's MP4 (exterior and wrist views), once it has ended",
    )
    def episode_video(record: RecordDep) -> FileResponse:
        if not record.finished:
            raise HTTPException(
                status.HTTP_404_NOT_FOUND,
                f"episode {record.id} is {record.status}; the video is complete when it has ended",
            )
        return FileResponse(_trace_file(record, "video.mp4"), media_type="video/mp4")

    # -- health -----------------------------------------------------------------------------------

    @api.get("/health", response_model=HealthPublic, summary="Liveness and latency of every service")
    def health() -> HealthPublic:
        services = {name: ServiceHealth(**row) for name, row in services_health().items()}
        running = manager.running
        return HealthPublic(
            status="ok" if all(s.live for s in services.values()) else "degraded",
            orchestrator=OrchestratorHealth(
                queued=manager.queued, running=running.id if running else None, auth=api_token is not None
            ),
            services=services,
        )

    app.include_router(api)

    # -- viewer -----------------------------------------------------------------------------------

    @app.get("/", include_in_schema=False)
    def viewer() -> FileResponse:
        return FileResponse(VIEWER_DIR / "index.html", media_type="text/html", headers={"Cache-Control": "no-cache"})

    app.mount("/viewer", StaticFiles(directory=VIEWER_DIR), name="viewer")
    return app


def _sse(episode_id: str, index: int, event: dict[str, Any]) -> bytes:
    data = dict(event)
    if event.get("images"):
        data["image_urls"] = [
            f"/v1/episodes/{episode_id}/images/{Path(p).name}" for p in event["images"] if isinstance(p, str)
        ]
    payload = json.dumps(data, default=str, separators=(",", ":"))
    return f"id: {index}\nevent: {event.get('kind', 'message')}\ndata: {payload}\n\n".encode()


def _trace_file(record: EpisodeRecord, *parts: str) -> Path:
    """A file inside the episode's trace folder, never outside it (404 otherwise)."""
    if record.trace_dir is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"episode {record.id} has no trace yet ({record.status})")
    root = Path(record.trace_dir).resolve()
    path = root.joinpath(*parts).resolve()
    if not path.is_relative_to(root) or not path.is_file():
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"episode {record.id} has no {'/'.join(parts)}")
    return path


# -- serving ----------------------------------------------------------------------------------------


class HttpServer:
    """uvicorn on a thread, serving ``app`` on ``host:port`` (0 = any free port).

    The socket is bound in the constructor, so a taken port fails at once with a clear error.
    """

    def __init__(self, app: FastAPI, host: str = "127.0.0.1", port: int = 8080) -> None:
        family = socket.AF_INET6 if ":" in host.strip("[]") else socket.AF_INET
        self.socket = socket.socket(family, socket.SOCK_STREAM)
        self.socket.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            self.socket.bind((host.strip("[]"), port))
        except OSError as exc:
            self.socket.close()
            raise OrchestratorError(
                f"cannot serve the HTTP API on {host}:{port}: {exc.strerror or exc}. "
                "Pick another port with --http-port / PIGEY_HTTP_PORT (0 = any free port)."
            ) from None
        self.socket.listen(128)
        self.host = host
        self.port = self.socket.getsockname()[1]
        config = uvicorn.Config(
            app, log_level="warning", access_log=False, timeout_graceful_shutdown=3, lifespan="off", log_config=None
        )
        self.server = uvicorn.Server(config)
        self.thread = threading.Thread(target=self._serve, name="http-api", daemon=True)

    @property
    def url(self) -> str:
        host = f"[{self.host}]" if ":" in self.host and not self.host.startswith("[") else self.host
        return f"http://{host}:{self.port}"

    def _serve(self) -> None:
        try:
            self.server.run(sockets=[self.socket])
        except Exception:  # noqa: BLE001 - logged; the zenoh side keeps answering health
            log.exception("the HTTP server stopped with an error")

    def start(self, timeout_s: float = 10.0) -> HttpServer:
        self.thread.start()
        deadline = time.monotonic() + timeout_s
        while not self.server.started:
            if not self.thread.is_alive() or time.monotonic() > deadline:
                raise OrchestratorError(f"the HTTP server on {self.url} did not start")
            time.sleep(0.01)
        return self

    def stop(self, timeout_s: float = 5.0) -> None:
        self.server.should_exit = True
        if self.thread.is_alive():
            self.thread.join(timeout_s)
        if self.thread.is_alive():
            self.server.force_exit = True
            self.thread.join(2.0)
        with contextlib.suppress(OSError):
            self.socket.close()
