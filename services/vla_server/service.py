"""Factory the runtime calls to build the vla_server core; policy backends are entry points.

Backends: group ``pigey.vla_backends`` in ``pyproject.toml`` (``scripted``, ``scripted_libero``, ``openpi``,
``torch``, ``lerobot``).

Settings (:class:`pigey.settings.VlaSettings`; ``pigey config`` lists them):

* ``PIGEY_VLA_BACKEND``: ``scripted`` (default, the embedded sim policy), ``scripted_libero`` (the
  scripted policy for the robot_bridge ``libero`` backend, LIBERO's 7-D actions), ``openpi``, ``torch`` or
  ``lerobot``.
* ``PIGEY_OPENPI_URL``: the openpi server for the ``openpi`` backend (default ``ws://127.0.0.1:8000``;
  use another port than our own websocket's when both run on one machine), ``PIGEY_OPENPI_API_KEY``
  its key, ``PIGEY_OPENPI_FORMAT`` ``droid`` (default) or ``libero``.
* ``PIGEY_VLA_TORCH_PATH``: the policy file for the ``torch`` backend; ``PIGEY_VLA_TORCH_CONFIG``
  its JSON config (default: next to the file); ``PIGEY_VLA_TORCH_DEVICE`` (default ``cpu``; also the
  ``lerobot`` backend's).
* ``PIGEY_VLA_LEROBOT_PATH``: the LeRobot checkpoint folder (``pretrained_model``) of the ``lerobot``
  backend; ``PIGEY_VLA_LEROBOT_IMAGES`` its camera mapping, ``PIGEY_VLA_LEROBOT_ACTION_SPACE`` and
  ``PIGEY_VLA_LEROBOT_CONTROL_HZ`` what its actions are (:mod:`.backends.lerobot_policy`).
* ``PIGEY_VLA_WS_PORT``: the openpi websocket port we serve on (default 8000; 0 = none);
  ``pigey serve vla_server --ws-port N`` overrides it. ``PIGEY_VLA_WS_HOST`` (default ``0.0.0.0``).
  ``PIGEY_VLA_API_KEY``: when set, websocket clients must send ``Authorization: Api-Key <key>``.

The websocket server runs on its own threads beside the zenoh transports and stops with the core.
"""

from __future__ import annotations

import errno
import logging

from pigey_protocol.services import robot_bridge

from pigey.errors import ConfigError
from pigey.runtime.registry import VLA_BACKENDS, ServiceContext, build_backend
from pigey.security import check_secret

from .core import VlaServerCore
from .policy import LockedPolicy, Policy
from .websocket_server import InsecureWebsocket, PolicyWebsocketServer

log = logging.getLogger("pigey.vla_server")

DEFAULT_WS_PORT = 8000


def build_scripted(context: ServiceContext) -> Policy:
    # Each backend module is imported by its builder: only the chosen one loads (torch is optional).
    from .backends.scripted import ScriptedPolicy

    return ScriptedPolicy()


def build_scripted_libero(context: ServiceContext) -> Policy:
    from .backends.scripted_libero import ScriptedLiberoPolicy

    return ScriptedLiberoPolicy()


def build_openpi(context: ServiceContext) -> Policy:
    from .backends.openpi_proxy import OpenpiPolicy

    settings = context.settings.vla_server
    return OpenpiPolicy(settings.openpi_url, api_key=settings.openpi_api_key, observation_format=settings.openpi_format)


def build_torch(context: ServiceContext) -> Policy:
    from .backends.torch_file import TorchPolicy

    settings = context.settings.vla_server
    path = settings.torch_path
    if not path:
        raise ConfigError("the torch backend needs PIGEY_VLA_TORCH_PATH: a TorchScript .pt or a .safetensors file")
    return TorchPolicy(
        path,
        config_path=settings.torch_config or None,
        device=settings.torch_device,
    )


def build_lerobot(context: ServiceContext) -> Policy:
    from .backends.lerobot_policy import LerobotPolicy

    settings = context.settings.vla_server
    if not settings.lerobot_path:
        raise ConfigError(
            "the lerobot backend needs PIGEY_VLA_LEROBOT_PATH: a LeRobot checkpoint folder (pretrained_model)"
        )
    return LerobotPolicy(
        settings.lerobot_path,
        device=settings.torch_device,
        image_keys=settings.lerobot_images,
        action_space=settings.lerobot_action_space,
        control_hz=settings.lerobot_control_hz,
    )


def build_policy(context: ServiceContext) -> Policy:
    """The policy named by ``context.options["backend"]`` or ``PIGEY_VLA_BACKEND`` (default ``scripted``)."""
    return build_backend(context, VLA_BACKENDS, context.settings.vla_server.backend, "vla backend")


def _ws_port(context: ServiceContext) -> tuple[int, bool]:
    """(port, explicit): the websocket port, and whether the user asked for it (vs the default)."""
    if context.options.get("ws_port") is not None:
        return int(context.options["ws_port"]), True
    port = context.settings.vla_server.ws_port
    return (DEFAULT_WS_PORT, False) if port is None else (port, True)


class ServedVlaCore(VlaServerCore):
    """The core plus the websocket server it owns (stopped when the runtime closes the core)."""

    websocket: PolicyWebsocketServer | None = None

    def close(self) -> None:
        if self.websocket is not None:
            self.websocket.stop()
            self.websocket = None
        super().close()


def build(context: ServiceContext) -> VlaServerCore:
    settings = context.settings.vla_server
    policy = LockedPolicy(build_policy(context))
    core = ServedVlaCore(policy, lambda: context.connections.client(robot_bridge.SPEC))
    port, explicit = _ws_port(context)
    if port:
        host = settings.ws_host  # loopback unless configured (compose: 0.0.0.0)
        try:
            api_key = check_secret("PIGEY_VLA_API_KEY", settings.api_key)
            core.websocket = PolicyWebsocketServer(policy, host, port, api_key=api_key).start()
        except (ConfigError, InsecureWebsocket) as exc:
            policy.close()
            raise ConfigError(str(exc)) from None
        except OSError as exc:
            if explicit or exc.errno != errno.EADDRINUSE:
                policy.close()
                raise ConfigError(
                    f"cannot serve the openpi websocket on {host}:{port} ({exc.strerror}); "
                    "pick another port with --ws-port or PIGEY_VLA_WS_PORT (0 = no websocket)"
                ) from None
            log.warning(
                "port %d is in use: serving zenoh only, no openpi websocket (set PIGEY_VLA_WS_PORT to choose one)",
                port,
            )
    return core
