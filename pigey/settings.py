"""Every ``PIGEY_*`` setting in one place: its type, default, unit and meaning.

This module is the only place that reads the process environment for settings. Each group is a
pydantic-settings class (one per service, plus the shared runtime, the reasoners and the apps);
a service's factory gets them from :class:`Settings` (``context.settings.vla_server``), never from
``os.environ``. ``pigey config`` prints the effective values (secrets masked) with this table.

A group is read when it is asked for, from the live environment (or the mapping given), so a
variable set before a service is built is the one it sees. An empty number or flag counts as
unset. An invalid value is a
:class:`~pigey.errors.ConfigError` naming the variable. Flags (``--namespace``, ``--http-port``,
…) override the variables where a program has them; :mod:`pigey.runtime.config` merges the
runtime group with the connection flags.

The reasoners (``services/orchestrator/reasoners/``) still read their variables themselves; they
are listed here (:class:`ReasonerSettings`) so the table is complete, and will read this group.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Iterator, Mapping
from typing import Any, ClassVar, Literal, TypeVar, get_args

from pigey_protocol import keys
from pigey_protocol.transport.base import DEFAULT_MAX_PAYLOAD_BYTES
from pydantic import Field, ValidationError, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from .errors import ConfigError

_TRUE = ("1", "true", "yes", "on")
_FALSE = ("0", "false", "no", "off")


def setting(default: Any, meaning: str, *, env: str, unit: str = "", secret: bool = False) -> Any:
    """One field: its variable ``env``, ``default``, one-line ``meaning``, ``unit``, and whether it is secret."""
    return Field(
        default,
        validation_alias=env,
        description=meaning,
        repr=not secret,
        json_schema_extra={"env": env, "unit": unit, "secret": secret},
    )


class _Group(BaseSettings):
    """A group of settings; ``from_env`` reads it from a mapping (default: the process environment)."""

    model_config = SettingsConfigDict(case_sensitive=True, frozen=True, extra="ignore", populate_by_name=True)
    title: ClassVar[str] = ""

    @classmethod
    def from_env(cls: type[G], env: Mapping[str, str] | None = None) -> G:
        env = os.environ if env is None else env
        try:
            return cls.model_validate({var: env[var] for var in _variables(cls) if var in env})
        except ValidationError as exc:
            raise ConfigError(_message(cls, exc)) from None

    @field_validator("*", mode="before")
    @classmethod
    def _parse(cls, value: Any, info: Any) -> Any:
        """Text from the environment to the field's type, with a message naming the variable."""
        if not isinstance(value, str):
            return value
        field = cls.model_fields[info.field_name]
        var, unit = field.validation_alias, (field.json_schema_extra or {}).get("unit", "")
        kinds = {a for a in (get_args(field.annotation) or (field.annotation,)) if a is not type(None)}
        if value.strip() == "" and str not in kinds:
            return field.default  # an empty number or flag is an unset one
        if bool in kinds:
            if value.strip().lower() in _TRUE:
                return True
            if value.strip().lower() in _FALSE:
                return False
            raise ValueError(f"{var}={value!r}: use 1 or 0")
        if int in kinds:
            try:
                return int(value)
            except ValueError:
                raise ValueError(f"{var}={value!r} is not an integer{f' ({unit})' if unit else ''}") from None
        if float in kinds:
            try:
                return float(value)
            except ValueError:
                raise ValueError(f"{var}={value!r} is not a number{f' ({unit})' if unit else ''}") from None
        return value


G = TypeVar("G", bound=_Group)


def _variables(cls: type[_Group]) -> list[str]:
    return [str(info.validation_alias) for info in cls.model_fields.values()]


def _message(cls: type[_Group], exc: ValidationError) -> str:
    error = exc.errors()[0]
    ctx_error = (error.get("ctx") or {}).get("error")
    if ctx_error is not None:
        return str(ctx_error)
    var = error["loc"][0] if error["loc"] else "?"
    return f"{var}={error.get('input')!r}: {error['msg']}"


class RuntimeSettings(_Group):
    """Connection, transport and logging settings every process shares (flags override them)."""

    title: ClassVar[str] = "runtime (every process)"

    namespace: str = setting(keys.DEFAULT_NAMESPACE, "key namespace shared by one stack", env="PIGEY_NAMESPACE")
    zenoh_mode: str = setting("client", "zenoh mode: client (through a router), peer or router", env="PIGEY_ZENOH_MODE")
    zenoh_connect: str | None = setting(
        None, "comma-separated zenoh endpoints to connect to (unset: tcp/127.0.0.1:7447)", env="PIGEY_ZENOH_CONNECT"
    )
    zenoh_listen: str | None = setting(None, "comma-separated zenoh endpoints to listen on", env="PIGEY_ZENOH_LISTEN")
    zenoh_config: str | None = setting(None, "a zenoh JSON5 file (TLS, access control)", env="PIGEY_ZENOH_CONFIG")
    transports: str = setting(
        "zenoh", "what a service serves on: zenoh, jsonl or both, comma-separated", env="PIGEY_TRANSPORTS"
    )
    jsonl_host: str = setting("127.0.0.1", "JSON-lines listen address", env="PIGEY_JSONL_HOST")
    jsonl_port: int | None = setting(
        None, "JSON-lines port, 0 = any free (unset: per service, 7611-7615)", env="PIGEY_JSONL_PORT", unit="port"
    )
    jsonl_token: str | None = setting(
        None,
        "JSON-lines shared secret: servers answer only requests carrying it, clients send it (required off loopback)",
        env="PIGEY_JSONL_TOKEN",
        secret=True,
    )
    jsonl_max_connections: int = setting(
        64, "JSON-lines clients served at once per service (one more gets busy)", env="PIGEY_JSONL_MAX_CONNECTIONS"
    )
    jsonl_idle_timeout_s: float = setting(
        300.0,
        "a JSON-lines connection with nothing in flight is closed after this long without a request, 0 = never",
        env="PIGEY_JSONL_IDLE_TIMEOUT_S",
        unit="s",
    )
    endpoint_robot_bridge: str | None = setting(
        None, "how clients reach robot_bridge: zenoh or jsonl://HOST:PORT", env="PIGEY_ENDPOINT_ROBOT_BRIDGE"
    )
    endpoint_perception: str | None = setting(
        None, "how clients reach perception: zenoh or jsonl://HOST:PORT", env="PIGEY_ENDPOINT_PERCEPTION"
    )
    endpoint_tamp: str | None = setting(
        None, "how clients reach tamp: zenoh or jsonl://HOST:PORT", env="PIGEY_ENDPOINT_TAMP"
    )
    endpoint_vla_server: str | None = setting(
        None, "how clients reach vla_server: zenoh or jsonl://HOST:PORT", env="PIGEY_ENDPOINT_VLA_SERVER"
    )
    endpoint_orchestrator: str | None = setting(
        None, "how clients reach orchestrator: zenoh or jsonl://HOST:PORT", env="PIGEY_ENDPOINT_ORCHESTRATOR"
    )
    parent_pid: int | None = setting(
        None,
        "the process that started this service (pigey up, run, eval); the service stops when it is gone",
        env="PIGEY_PARENT_PID",
    )
    max_payload_bytes: int = setting(
        DEFAULT_MAX_PAYLOAD_BYTES,
        "largest request or reply on any transport",
        env="PIGEY_MAX_PAYLOAD_BYTES",
        unit="bytes",
    )
    log_level: str = setting("info", "debug, info, warning or error", env="PIGEY_LOG_LEVEL")
    log_format: str = setting("auto", "json, text or auto: text on a terminal", env="PIGEY_LOG_FORMAT")

    def endpoint(self, service: str) -> str | None:
        return getattr(self, f"endpoint_{service}", None)


class RobotBridgeSettings(_Group):
    title: ClassVar[str] = "robot_bridge"

    backend: str = setting("mujoco", "robot backend (entry points pigey.robot_backends)", env="PIGEY_ROBOT_BACKEND")
    scene: str = setting("tabletop", "the scene the simulator starts with", env="PIGEY_ROBOT_SCENE")
    scene_dirs: str | None = setting(
        None,
        "comma-separated folders whose task/scene files a reset may name (unset: the suite's tasks/); "
        "other names than built-in scenes are refused",
        env="PIGEY_SCENE_DIRS",
    )
    droid_address: str = setting(
        "tcp://127.0.0.1:4242", "the DROID NUC's zerorpc address (droid backend)", env="PIGEY_DROID_ADDRESS"
    )
    camera_config: str | None = setting(
        None,
        "the droid backend's cameras: a YAML/JSON file naming each camera, its kind (opencv, realsense, zed), "
        "parameters and calibration (docs/cameras.md); unset: observations carry no cameras",
        env="PIGEY_CAMERA_CONFIG",
    )
    libero_scene: str = setting(
        "libero_object_swap/0",
        "the LIBERO task the libero backend starts with: '<suite>/<task index>'",
        env="PIGEY_LIBERO_SCENE",
    )
    libero_image_size: int = setting(
        224, "side of the libero backend's square camera images", env="PIGEY_LIBERO_IMAGE_SIZE", unit="px"
    )
    libero_render: str = setting(
        "fast",
        "libero backend rendering: fast (no MSAA, shadows, reflections; CPU) or faithful (robosuite's quality, "
        "what a π0.5-LIBERO policy saw in training)",
        env="PIGEY_LIBERO_RENDER",
    )
    lease: Literal["auto", "required", "optional"] = setting(
        "auto",
        "motion without a lease: auto = refused on a real robot, allowed in simulation while none is held",
        env="PIGEY_ROBOT_LEASE",
    )
    lease_ttl_s: float = setting(
        0.5,
        "a motion lease lapses (the arm holds) this long after its last renewal",
        env="PIGEY_ROBOT_LEASE_TTL_S",
        unit="s",
    )
    realtime_factor: float = setting(
        0.0,
        "pace the simulator at this multiple of real time (0 = as fast as it steps)",
        env="PIGEY_ROBOT_REALTIME_FACTOR",
    )


class PerceptionSettings(_Group):
    title: ClassVar[str] = "perception"

    detector: str = setting("sim", "detector (entry points pigey.detectors): sim or gemini", env="PIGEY_DETECTOR")
    sim_detector_naming: str = setting(
        "scene",
        "sim detector labels: scene (the scene's labels) or category (perception tells duplicates apart)",
        env="PIGEY_SIM_DETECTOR_NAMING",
    )
    label_noise: float = setting(
        0.0, "synonym drift rate of detected labels, 0 = off", env="PIGEY_PERCEPTION_LABEL_NOISE", unit="[0, 1]"
    )
    noise_seed: int = setting(0, "seed of the synonym drift", env="PIGEY_PERCEPTION_NOISE_SEED")
    table_z_m: float = setting(0.0, "height of the table plane in the base frame", env="PIGEY_TABLE_Z_M", unit="m")
    gemini_model: str = setting("gemini-robotics-er-2-preview", "the gemini detector's model", env="PIGEY_GEMINI_MODEL")
    gemini_base_url: str = setting(
        "https://generativelanguage.googleapis.com", "the gemini API (or a proxy)", env="PIGEY_GEMINI_BASE_URL"
    )
    gemini_timeout_s: float = setting(30.0, "timeout of one gemini request", env="PIGEY_GEMINI_TIMEOUT_S", unit="s")
    gemini_api_key: str | None = setting(None, "the gemini API key", env="GEMINI_API_KEY", secret=True)
    google_api_key: str | None = setting(
        None, "the gemini API key, if GEMINI_API_KEY is unset", env="GOOGLE_API_KEY", secret=True
    )


class TampServiceSettings(_Group):
    title: ClassVar[str] = "tamp"

    backend: str = setting("ompl", "TAMP backend (entry points pigey.tamp_backends)", env="PIGEY_TAMP_BACKEND")
    table_z: float = setting(
        0.0,
        "height of the table top in the base frame (0: the simulator's; set it for a real robot)",
        env="PIGEY_TAMP_TABLE_Z",
        unit="m",
    )


class VlaSettings(_Group):
    title: ClassVar[str] = "vla_server"

    backend: str = setting(
        "scripted",
        "policy backend (entry points pigey.vla_backends): scripted, scripted_libero, openpi, torch, lerobot",
        env="PIGEY_VLA_BACKEND",
    )
    openpi_url: str = setting(
        "ws://127.0.0.1:8000", "the openpi policy server (openpi backend)", env="PIGEY_OPENPI_URL"
    )
    openpi_api_key: str | None = setting(None, "the openpi server's API key", env="PIGEY_OPENPI_API_KEY", secret=True)
    openpi_format: str = setting(
        "droid", "observation format sent to openpi: droid or libero", env="PIGEY_OPENPI_FORMAT"
    )
    torch_path: str | None = setting(
        None, "the policy file of the torch backend (TorchScript .pt or .safetensors)", env="PIGEY_VLA_TORCH_PATH"
    )
    torch_config: str | None = setting(
        None, "the torch policy's JSON config (unset: next to the file)", env="PIGEY_VLA_TORCH_CONFIG"
    )
    torch_device: str = setting(
        "cpu", "torch device of the torch and lerobot backends: cpu or cuda", env="PIGEY_VLA_TORCH_DEVICE"
    )
    lerobot_path: str | None = setting(
        None,
        "the LeRobot checkpoint folder of the lerobot backend (pretrained_model: config.json, model.safetensors)",
        env="PIGEY_VLA_LEROBOT_PATH",
    )
    lerobot_images: str = setting(
        "",
        "lerobot backend cameras, FEATURE=KEY,... (e.g. front=exterior_image_1_left); unset: by name",
        env="PIGEY_VLA_LEROBOT_IMAGES",
    )
    lerobot_action_space: str = setting(
        "joint_velocity",
        "what the LeRobot checkpoint's actions are: joint_velocity, cartesian_velocity or libero",
        env="PIGEY_VLA_LEROBOT_ACTION_SPACE",
    )
    lerobot_control_hz: float = setting(
        15.0,
        "the lerobot backend's action rate (its training dataset's fps)",
        env="PIGEY_VLA_LEROBOT_CONTROL_HZ",
        unit="Hz",
    )
    ws_port: int | None = setting(
        None, "the openpi websocket port we serve on, 0 = none (unset: 8000)", env="PIGEY_VLA_WS_PORT", unit="port"
    )
    ws_host: str = setting("127.0.0.1", "the openpi websocket listen address", env="PIGEY_VLA_WS_HOST")
    api_key: str | None = setting(
        None, "when set, websocket clients must send Authorization: Api-Key <key>", env="PIGEY_VLA_API_KEY", secret=True
    )


class OrchestratorSettings(_Group):
    title: ClassVar[str] = "orchestrator"

    http_host: str = setting(
        "127.0.0.1", "HTTP listen address (non-loopback needs PIGEY_API_TOKEN)", env="PIGEY_HTTP_HOST"
    )
    http_port: int = setting(
        8080, "HTTP port, 0 = any free (--http-port overrides it)", env="PIGEY_HTTP_PORT", unit="port"
    )
    api_token: str | None = setting(
        None, "bearer token every /v1 route then requires", env="PIGEY_API_TOKEN", secret=True
    )
    trace_dir: str = setting("./traces", "where episode traces are written", env="PIGEY_TRACE_DIR")
    rerun: bool = setting(
        False,
        "also write a Rerun recording, episode.rrd, in each episode's trace folder (needs rerun-sdk; "
        "pigey run/eval --rerun sets it for one command)",
        env="PIGEY_RERUN",
    )
    reasoner: str = setting("offline", "reasoner for episodes that name none", env="PIGEY_REASONER")
    max_queued: int = setting(
        16, "episodes that may wait behind the running one (more get 429)", env="PIGEY_MAX_QUEUED", unit="episodes"
    )
    min_free_disk_mb: int = setting(
        200,
        "episodes are refused (HTTP 507) while the trace folder's disk has less free",
        env="PIGEY_MIN_FREE_DISK_MB",
        unit="MiB",
    )
    http_max_connections: int = setting(
        100, "HTTP connections served at once (requests beyond get 503)", env="PIGEY_HTTP_MAX_CONNECTIONS"
    )
    http_header_timeout_s: float = setting(
        10.0,
        "a request's headers must arrive within this long, else the connection is closed",
        env="PIGEY_HTTP_HEADER_TIMEOUT_S",
        unit="s",
    )
    http_keepalive_s: int = setting(
        5, "an idle keep-alive HTTP connection is closed after this long", env="PIGEY_HTTP_KEEPALIVE_S", unit="s"
    )


class ReasonerSettings(_Group):
    """The reasoners' settings (``services/orchestrator/reasoners/``: the API reasoners, the offline reasoner's
    embedding and model fallbacks)."""

    title: ClassVar[str] = "reasoners"

    offline_knowledge: str = setting(
        "tabletop",
        "the offline reasoner's object knowledge: comma list of tabletop (our simulator's), libero "
        "(LIBERO-PRO's, added by pigey eval --suite libero-pro) or knowledge YAML files",
        env="PIGEY_OFFLINE_KNOWLEDGE",
    )
    anthropic_model: str = setting("claude-sonnet-4-5", "the anthropic reasoner's model", env="PIGEY_ANTHROPIC_MODEL")
    anthropic_max_tokens: int = setting(
        2048, "max tokens of one anthropic reply", env="PIGEY_ANTHROPIC_MAX_TOKENS", unit="tokens"
    )
    anthropic_prompt_cache: bool = setting(
        True, "mark the system prompt and tools for prompt caching", env="PIGEY_ANTHROPIC_PROMPT_CACHE"
    )
    anthropic_api_key: str | None = setting(None, "the Anthropic API key", env="ANTHROPIC_API_KEY", secret=True)
    openai_base_url: str | None = setting(
        None, "an OpenAI-compatible server (else OPENAI_BASE_URL, else OpenAI's API)", env="PIGEY_OPENAI_BASE_URL"
    )
    openai_sdk_base_url: str | None = setting(
        None, "the OpenAI SDK's own base URL variable, used when PIGEY_OPENAI_BASE_URL is unset", env="OPENAI_BASE_URL"
    )
    openai_model: str | None = setting(
        None, "the model the server serves (OpenAI's API: gpt-4.1)", env="PIGEY_OPENAI_MODEL"
    )
    openai_images: bool = setting(True, "send images (0 for text-only models)", env="PIGEY_OPENAI_IMAGES")
    openai_tools: bool = setting(
        True, "use native tool calling (0: tools described in the prompt)", env="PIGEY_OPENAI_TOOLS"
    )
    openai_max_tokens: int = setting(
        0, "max_tokens sent with each request, 0 = not sent", env="PIGEY_OPENAI_MAX_TOKENS", unit="tokens"
    )
    openai_api_key: str | None = setting(None, "the OpenAI API key", env="OPENAI_API_KEY", secret=True)
    retries: int = setting(4, "retries of one API request after the first", env="PIGEY_REASONER_RETRIES")
    backoff_s: float = setting(1.0, "first wait between retries (doubles)", env="PIGEY_REASONER_BACKOFF_S", unit="s")
    max_backoff_s: float = setting(30.0, "longest wait between retries", env="PIGEY_REASONER_MAX_BACKOFF_S", unit="s")
    timeout_s: float = setting(120.0, "timeout of one API request", env="PIGEY_REASONER_TIMEOUT_S", unit="s")
    embeddings: str = setting(
        "auto", "the offline reasoner's embedding fallback: auto, minilm or none", env="PIGEY_EMBEDDINGS"
    )
    offline_fallback_url: str | None = setting(
        None,
        "an OpenAI-compatible base URL the offline reasoner asks once for a refused instruction's goal",
        env="PIGEY_OFFLINE_FALLBACK_URL",
    )
    offline_fallback_model: str = setting(
        "default", "the model that fallback server serves", env="PIGEY_OFFLINE_FALLBACK_MODEL"
    )
    offline_fallback_key: str | None = setting(
        None, "bearer token for the fallback server", env="PIGEY_OFFLINE_FALLBACK_KEY", secret=True
    )
    offline_fallback_timeout_s: float = setting(
        30.0, "timeout of the fallback request", env="PIGEY_OFFLINE_FALLBACK_TIMEOUT_S", unit="s"
    )


class AppSettings(_Group):
    """Defaults of ``pigey run`` / ``pigey eval`` flags (two variables the orchestrator reads too)."""

    title: ClassVar[str] = "apps (pigey run, eval)"

    run_child_log: str = setting(
        "warning", "log level of the embedded stack pigey run and pigey eval start", env="PIGEY_RUN_CHILD_LOG"
    )
    reasoner: str = setting("offline", "default of --reasoner (pigey run, pigey eval)", env="PIGEY_REASONER")
    trace_dir: str = setting("traces", "default of --trace-dir (pigey run)", env="PIGEY_TRACE_DIR")


GROUPS: dict[str, type[_Group]] = {
    "runtime": RuntimeSettings,
    "robot_bridge": RobotBridgeSettings,
    "perception": PerceptionSettings,
    "tamp": TampServiceSettings,
    "vla_server": VlaSettings,
    "orchestrator": OrchestratorSettings,
    "reasoners": ReasonerSettings,
    "apps": AppSettings,
}


@dataclasses.dataclass(frozen=True)
class Settings:
    """All settings, by group, read on access from ``env`` (None: the process environment, live).

    What a service factory receives (``ServiceContext.settings``); tests pass a mapping instead.
    """

    env: Mapping[str, str] | None = None

    def group(self, cls: type[G]) -> G:
        return cls.from_env(self.env)

    @property
    def runtime(self) -> RuntimeSettings:
        return self.group(RuntimeSettings)

    @property
    def robot_bridge(self) -> RobotBridgeSettings:
        return self.group(RobotBridgeSettings)

    @property
    def perception(self) -> PerceptionSettings:
        return self.group(PerceptionSettings)

    @property
    def tamp(self) -> TampServiceSettings:
        return self.group(TampServiceSettings)

    @property
    def vla_server(self) -> VlaSettings:
        return self.group(VlaSettings)

    @property
    def orchestrator(self) -> OrchestratorSettings:
        return self.group(OrchestratorSettings)

    @property
    def reasoners(self) -> ReasonerSettings:
        return self.group(ReasonerSettings)

    @property
    def apps(self) -> AppSettings:
        return self.group(AppSettings)


@dataclasses.dataclass(frozen=True)
class SettingRow:
    """One line of ``pigey config``."""

    group: str
    env: str
    type: str
    default: Any
    unit: str
    meaning: str
    secret: bool
    value: Any  # effective value (None when unset and the default is None)
    is_set: bool  # the variable is in the environment


def _type_name(annotation: Any) -> str:
    args = [a for a in get_args(annotation) if a is not type(None)]
    base = args[0] if args else annotation
    name = getattr(base, "__name__", str(base))
    return f"{name}?" if args and len(get_args(annotation)) > len(args) else name


def rows(env: Mapping[str, str] | None = None) -> Iterator[SettingRow]:
    """Every setting with its effective value, group by group (an invalid value raises ConfigError)."""
    env = os.environ if env is None else env
    for group_name, cls in GROUPS.items():
        values = cls.from_env(env)
        for name, info in cls.model_fields.items():
            extra = info.json_schema_extra or {}
            yield SettingRow(
                group=group_name,
                env=str(info.validation_alias),
                type=_type_name(info.annotation),
                default=info.default,
                unit=str(extra.get("unit", "")),
                meaning=info.description or "",
                secret=bool(extra.get("secret")),
                value=getattr(values, name),
                is_set=str(info.validation_alias) in env,
            )


def mask(row: SettingRow) -> str:
    """The value as ``pigey config`` shows it: secrets as ``***`` (or ``(unset)``)."""
    if row.value is None:
        return "(unset)"
    if row.secret:
        return "***"
    return str(row.value)


def markdown_table() -> str:
    """The reference table of every setting (defaults, not the environment's values): docs/settings.md."""
    lines = [
        "# Settings",
        "",
        "Every variable Pigey reads, generated from `pigey/settings.py` by `pigey config --markdown`",
        "(`tests/test_settings.py` checks this file is current). `pigey config` prints the effective",
        "values of this machine, secrets masked. Flags override the variables where a command has them.",
    ]
    group = None
    for row in rows({}):
        if row.group != group:
            group = row.group
            lines += ["", f"## {GROUPS[group].title or group}", ""]
            lines += ["| variable | type | default | unit | meaning |", "|---|---|---|---|---|"]
        default = "(unset)" if row.default is None else f"`{row.default}`"
        lines.append(f"| `{row.env}` | {row.type} | {default} | {row.unit} | {row.meaning} |")
    return "\n".join(lines) + "\n"


def offline_knowledge() -> str:
    """``PIGEY_OFFLINE_KNOWLEDGE`` (:attr:`ReasonerSettings.offline_knowledge`), read cheaply: the offline
    reasoner looks its knowledge up many times per instruction."""
    return os.environ.get("PIGEY_OFFLINE_KNOWLEDGE") or ReasonerSettings.model_fields["offline_knowledge"].default


def use_offline_knowledge(value: str) -> None:
    """Set this process's ``PIGEY_OFFLINE_KNOWLEDGE`` (a harness running the orchestrator in-process)."""
    os.environ["PIGEY_OFFLINE_KNOWLEDGE"] = value


def use_headless_gl() -> str:
    """MuJoCo's GL backend ``MUJOCO_GL``, set to ``egl`` (headless) unless the environment chose one.

    MuJoCo reads it when first imported: call this before the first ``import mujoco``."""
    return os.environ.setdefault("MUJOCO_GL", "egl")


def forwarded_env(env: Mapping[str, str] | None = None) -> dict[str, str]:
    """The settings variables set in ``env`` (None: this process) that a worker on another machine
    takes from its driver (``pigey eval --ray``): every group but ``runtime`` (a worker's
    namespace, router and endpoints are its own) and no secret (API keys stay in each node's own
    environment rather than travel in the cluster's job description)."""
    env = os.environ if env is None else env
    out = {}
    for group_name, cls in GROUPS.items():
        if group_name == "runtime":
            continue
        for info in cls.model_fields.values():
            var = str(info.validation_alias)
            if var in env and not (info.json_schema_extra or {}).get("secret"):
                out[var] = env[var]
    return out


def subprocess_env(**overrides: str) -> dict[str, str]:
    """The process environment plus ``overrides``, for a child process."""
    return {**os.environ, **overrides}
