"""The orchestrator's HTTP API (DESIGN.md section 4) and the web viewer, on FastAPI.

Routes (all under ``/v1`` need ``Authorization: Bearer <PIGEY_API_TOKEN>`` when a token is set;
``EventSource``, ``<img>`` and ``<a>``, which cannot send headers, use a session cookie instead:
``POST /v1/session`` with the bearer header sets ``pigey_session``, a random ticket valid for
:data:`SESSION_TTL_S`, HttpOnly, SameSite=Strict, accepted on ``GET`` only (no cross-site form can
start or cancel an episode with it). The token is never accepted in a query string: URLs end up in
logs and browser history):

- ``POST /v1/session`` → 200 :class:`SessionPublic` and the cookie.
- ``POST /v1/episodes`` (:class:`EpisodeCreate`) → 201 :class:`EpisodePublic`; 429 when the queue
  is full; 409 when the named reasoner is not available here (no API key, ...); 507 below the free
  disk threshold; 422 for a bad body
  or an undeclared query parameter (``detail`` as FastAPI gives it, plus one readable ``message``).
- ``GET /v1/episodes`` → :class:`EpisodesPublic` (newest first); ``GET /v1/episodes/{id}`` → 404
  for an unknown id. Episodes of earlier runs on the same trace folder are listed too (the index).
- ``GET /v1/episodes/{id}/events``: server-sent events, the history then live events, one SSE
  event per trace event (``event:`` its kind, ``id:`` its index, ``data:`` the JSON record); the
  stream ends after ``episode_end``. ``Last-Event-ID`` (an event index, else 422) resumes; 204
  once there is nothing more.
- ``POST /v1/episodes/{id}/cancel``: queued → ``cancelled`` without running; running → the arm is
  stopped and the episode ends ``cancelled``; 409 when it has already ended.
- ``GET /v1/episodes/{id}/images/{name}`` (PNG of a step), ``GET /v1/episodes/{id}/video`` (MP4).
- ``GET /v1/health``: each backend service's liveness, round-trip latency and backend name.
- ``GET /`` the viewer (static, no data, no token needed), ``/openapi.json``, ``/docs``.

Tokens are compared in constant time and never logged (uvicorn's access log is off; the request
log here writes the path without its query string). Every status code a route returns is declared
in the OpenAPI schema (``tests/test_http_fuzz.py`` checks it with schemathesis).

Resources (:class:`HttpServer`): at most ``max_connections`` connections are served at once (uvicorn's
``limit_concurrency``: requests beyond it get 503), a connection must finish sending a request's
headers within ``header_timeout_s`` of connecting or of its previous response (slow-header clients are
closed), headers are limited to :data:`MAX_HEADER_BYTES`, and an idle keep-alive connection is closed
after ``keepalive_s``.
"""

from __future__ import annotations

import asyncio
import contextlib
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

import h11
import uvicorn
from fastapi import APIRouter, Depends, FastAPI, Header, HTTPException, Query, Request, status
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
from fastapi.staticfiles import StaticFiles
from pydantic import BaseModel, ConfigDict, Field, StringConstraints, model_validator
from uvicorn.protocols.http.h11_impl import H11Protocol

from pigey.security import is_loopback

from .episodes import (
    DiskLow,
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
SESSION_COOKIE = "pigey_session"
SESSION_TTL_S = 12 * 3600
MAX_SESSIONS = 1024  # tickets kept; the oldest is dropped beyond this
MAX_HEADER_BYTES = 16 * 1024  # request line and headers together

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
        json_schema_extra={
            "examples": [{"instruction": "put the cup in the basket", "reasoner": "offline"}],
            # the cross-field rule of _script_only_for_scripted, so schema-driven clients know it
            "allOf": [
                {
                    "if": {"properties": {"reasoner": {"const": "scripted"}}, "required": ["reasoner"]},
                    "then": {"required": ["script"], "properties": {"script": {"type": "array"}}},
                },
                {
                    "if": {"properties": {"script": {"type": "array"}}, "required": ["script"]},
                    "then": {"required": ["reasoner"], "properties": {"reasoner": {"const": "scripted"}}},
                },
            ],
        },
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


# OpenAPI links: what a client (or a stateful fuzzer) can call next with an episode's id
EPISODE_LINKS = {
    name: {"operationId": op, "parameters": {"episode_id": "$response.body#/id"}}
    for name, op in (
        ("GetEpisode", "get_episode"),
        ("CancelEpisode", "cancel_episode"),
        ("EpisodeEvents", "episode_events"),
        ("EpisodeVideo", "episode_video"),
    )
}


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


class ValidationMessage(BaseModel):
    detail: list[dict[str, Any]] | str
    message: str = Field(description="every problem in one readable line")


class SessionPublic(BaseModel):
    expires_in_s: int = Field(description="the pigey_session cookie is valid this long")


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


def check_bind(host: str, api_token: str | None) -> None:
    """Refuse to expose the API beyond loopback without a token."""
    if not api_token and not is_loopback(host):
        raise OrchestratorError(
            f"refusing to serve the HTTP API on {host!r} without a token: anyone who can reach it could move "
            "the robot. Set PIGEY_API_TOKEN (clients then send 'Authorization: Bearer <token>') or bind 127.0.0.1."
        )


class Sessions:
    """Session tickets for the viewer's cookie: random, expiring, at most ``max_tickets`` kept."""

    def __init__(self, ttl_s: float = SESSION_TTL_S, max_tickets: int = MAX_SESSIONS) -> None:
        self.ttl_s, self.max_tickets = ttl_s, max_tickets
        self._expiry: dict[str, float] = {}  # insertion order = age
        self._lock = threading.Lock()

    def issue(self) -> str:
        ticket = secrets.token_urlsafe(32)
        now = time.monotonic()
        with self._lock:
            for old in [t for t, expiry in self._expiry.items() if expiry <= now]:
                del self._expiry[old]
            while len(self._expiry) >= self.max_tickets:
                del self._expiry[next(iter(self._expiry))]
            self._expiry[ticket] = now + self.ttl_s
        return ticket

    def valid(self, ticket: str) -> bool:
        with self._lock:
            expiry = self._expiry.get(ticket)
        return expiry is not None and expiry > time.monotonic()


_bearer = HTTPBearer(auto_error=False, description="PIGEY_API_TOKEN, when the server has one")


def require_token(
    request: Request, credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)]
) -> None:
    """401 without a token, 403 with a wrong one; nothing to check when the server has no token.

    A GET may show the session cookie instead (``POST /v1/session``)."""
    expected: bytes | None = request.app.state.api_token
    if expected is None:
        return
    if credentials is None:
        ticket = request.cookies.get(SESSION_COOKIE)
        if ticket and request.method in ("GET", "HEAD") and request.app.state.sessions.valid(ticket):
            return
        raise HTTPException(
            status.HTTP_401_UNAUTHORIZED,
            "missing token: send 'Authorization: Bearer <PIGEY_API_TOKEN>' (browsers: the cookie POST /v1/session "
            "sets, for GET)",
            headers={"WWW-Authenticate": "Bearer"},
        )
    if not secrets.compare_digest(credentials.credentials.encode(), expected):
        raise HTTPException(status.HTTP_403_FORBIDDEN, "invalid token")


def reject_unknown_query(request: Request) -> None:
    """422 for a query parameter the route does not declare (a typo, or a token pasted into a URL)."""
    route = request.scope.get("route")
    dependant = getattr(route, "dependant", None)
    if dependant is None:
        return
    known = {p.alias for p in _query_params(dependant)}
    unknown = sorted(set(request.query_params) - known)
    if unknown:
        hint = " (tokens go in the Authorization header, never in a URL)" if "access_token" in unknown else ""
        raise RequestValidationError(
            [
                {"type": "extra_forbidden", "loc": ["query", name], "msg": f"unknown query parameter{hint}"}
                for name in unknown
            ]
        )


def _query_params(dependant) -> list:
    params = list(dependant.query_params)
    for sub in dependant.dependencies:
        params += _query_params(sub)
    return params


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
        generate_unique_id_function=lambda route: route.name,  # operationIds: the handlers' names
        docs_url=None,  # served below from local assets, not a CDN
        redoc_url=None,
    )
    app.state.manager = manager
    app.state.api_token = api_token.encode() if api_token else None
    app.state.sessions = Sessions()
    app.add_middleware(BodyLimit, limit=MAX_BODY_BYTES)
    api = APIRouter(
        prefix="/v1",
        dependencies=[Depends(require_token), Depends(reject_unknown_query)],
        responses={
            401: {"model": Message, "description": "no token (the server has one)"},
            403: {"model": Message, "description": "a wrong token"},
            422: {"model": ValidationMessage, "description": "a bad parameter or body"},
            503: {"description": "the server is at its connection limit, or shutting down"},
        },
    )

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
        responses={
            201: {"description": "queued", "links": EPISODE_LINKS},
            400: {"model": Message, "description": "a body that cannot be parsed (not UTF-8 JSON)"},
            409: {"model": ValidationMessage, "description": "the reasoner is not available on this server"},
            413: {"model": ValidationMessage, "description": "a body over the size limit"},
            429: {"model": Message},
            503: {"model": Message},
            507: {"model": Message, "description": "too little free disk where traces go (PIGEY_MIN_FREE_DISK_MB)"},
        },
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
        except DiskLow as exc:
            raise HTTPException(status.HTTP_507_INSUFFICIENT_STORAGE, str(exc)) from None
        except ReasonerUnavailable as exc:  # a valid name this server is not set up for (e.g. no API key)
            return JSONResponse(  # type: ignore[return-value]
                status_code=status.HTTP_409_CONFLICT, content={"detail": str(exc), "message": f"reasoner: {exc}"}
            )
        return to_public(record, manager)

    @api.get("/episodes", response_model=EpisodesPublic, summary="Every known episode, newest first")
    def list_episodes(
        limit: Annotated[int, Query(ge=1, le=1000)] = 100,
        status_: Annotated[EpisodeStatus | None, Query(alias="status")] = None,
    ) -> EpisodesPublic:
        records = [r for r in manager.list() if status_ is None or r.status == status_]
        return EpisodesPublic(data=[to_public(r, manager) for r in records[:limit]], count=len(records))

    @api.get(
        "/episodes/{episode_id}",
        response_model=EpisodePublic,
        responses={200: {"description": "the episode", "links": EPISODE_LINKS}, 404: {"model": Message}},
    )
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
        last_event_id: Annotated[  # str, not str | None: a header is absent or a string, never JSON null
            str,
            Header(alias="Last-Event-ID", pattern=r"^[0-9]{1,9}$", description="the index of the last event seen"),
        ] = None,  # type: ignore[assignment]
    ) -> Response:
        skip = 0 if last_event_id is None else int(last_event_id) + 1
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

    # -- session ----------------------------------------------------------------------------------

    @api.post("/session", response_model=SessionPublic, summary="Set the viewer's session cookie (GET routes)")
    def open_session(response: Response) -> SessionPublic:
        response.set_cookie(
            SESSION_COOKIE,
            app.state.sessions.issue(),
            max_age=SESSION_TTL_S,
            path="/v1",
            httponly=True,
            samesite="strict",
        )
        return SessionPublic(expires_in_s=SESSION_TTL_S)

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
    _serve_swagger_ui(app)
    return app


def _serve_swagger_ui(app: FastAPI) -> None:
    """``/docs``: Swagger UI from the swagger-ui-bundle package (works offline; no CDN)."""
    from fastapi.openapi.docs import get_swagger_ui_html
    from swagger_ui_bundle import swagger_ui_path

    app.mount("/docs-assets", StaticFiles(directory=str(swagger_ui_path)), name="docs-assets")

    @app.get("/docs", include_in_schema=False)
    def docs() -> Response:
        return get_swagger_ui_html(
            openapi_url="/openapi.json",
            title=f"{app.title} - API",
            swagger_js_url="/docs-assets/swagger-ui-bundle.js",
            swagger_css_url="/docs-assets/swagger-ui.css",
            swagger_favicon_url="/docs-assets/favicon-32x32.png",
        )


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


class _HeaderDeadlineH11(H11Protocol):
    """uvicorn's h11 protocol with a deadline on each request's headers.

    uvicorn times out only idle keep-alive connections; a client that sends a request's headers one
    byte at a time holds its connection forever. Here the headers of a request must be complete within
    ``header_timeout_s`` of the connection opening (or of the previous request's first byte), else the
    connection is closed.
    """

    header_timeout_s = 10.0

    def connection_made(self, transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self._header_timer: asyncio.TimerHandle | None = None
        self._arm()

    def _arm(self) -> None:
        if self._header_timer is None:
            self._header_timer = self.loop.call_later(self.header_timeout_s, self._headers_late)

    def _disarm(self) -> None:
        if self._header_timer is not None:
            self._header_timer.cancel()
            self._header_timer = None

    def data_received(self, data: bytes) -> None:
        super().data_received(data)
        if self.conn.their_state is h11.IDLE:
            self._arm()  # a request has begun (or bytes before one): its headers are due
        else:
            self._disarm()

    def connection_lost(self, exc: Exception | None) -> None:
        self._disarm()
        super().connection_lost(exc)

    def _headers_late(self) -> None:
        self._header_timer = None
        if self.conn.their_state is h11.IDLE and not self.transport.is_closing():
            log.info("closing a connection from %s: no complete request headers in time", self.client)
            self.transport.close()


class HttpServer:
    """uvicorn on a thread, serving ``app`` on ``host:port`` (0 = any free port).

    The socket is bound in the constructor, so a taken port fails at once with a clear error.
    ``max_connections``: served at once (more get 503); ``header_timeout_s``: a request's headers must
    arrive within it; ``keepalive_s``: an idle keep-alive connection is closed after it.
    """

    def __init__(
        self,
        app: FastAPI,
        host: str = "127.0.0.1",
        port: int = 8080,
        *,
        max_connections: int = 100,
        header_timeout_s: float = 10.0,
        keepalive_s: int = 5,
    ) -> None:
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
        protocol = type("HeaderDeadlineH11", (_HeaderDeadlineH11,), {"header_timeout_s": header_timeout_s})
        config = uvicorn.Config(
            app,
            log_level="warning",
            access_log=False,
            timeout_graceful_shutdown=3,
            lifespan="off",
            log_config=None,
            http=protocol,
            limit_concurrency=max_connections,
            timeout_keep_alive=keepalive_s,
            h11_max_incomplete_event_size=MAX_HEADER_BYTES,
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
