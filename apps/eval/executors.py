"""Where the workers of ``pigey eval`` run: one interface, two implementations, one registry.

A *worker* is one full backend stack (robot bridge, perception, TAMP, VLA server) in its own
``PIGEY_NAMESPACE`` plus the harness code that runs one episode on it and returns the record
``runs.jsonl`` keeps. What a stack is and how an episode runs is the suite's :class:`Recipe`
(probes: :class:`apps.eval.runner.ProbeRecipe`); where the stacks run is the :class:`Executor`:

- ``local`` (:class:`LocalExecutor`, ``--workers N``): child processes of this machine behind
  one zenoh router (``workers=1``: the recipe's own stack, e.g. the running one).
- ``ray`` (:class:`RayExecutor`, ``--ray ADDRESS``): one Ray actor per worker, anywhere in a Ray
  cluster; the actor starts the stack on its node and runs the recipe's episode there.

Either way the runner hands each worker one job at a time from its own driver thread
(:meth:`Worker.run` blocks until the record is back) and appends the records itself, so
resuming, ``--max-episodes``, scoring and the results files do not depend on the executor.
"""

from __future__ import annotations

import abc
import contextlib
import dataclasses
import logging
import os
import socket
from collections.abc import Iterator
from pathlib import Path
from typing import Any, ClassVar

from pigey_protocol.testing import free_port
from pigey_protocol.transport import ZenohConfig, open_session

from apps.up import LocalStack
from pigey.errors import ConfigError, PigeyError
from pigey.runtime.config import RuntimeConfig
from pigey.runtime.connections import ServiceConnections
from pigey.settings import forwarded_env

log = logging.getLogger("apps.eval.executors")

STACK_START_TIMEOUT_S = 300.0
STACK_STOP_TIMEOUT_S = 60.0
RAY_VERSION = "2.60.0"  # the version requirements-torch.lock pins (REFERENCES.md)
RAY_ROUTERS = ("per-worker", "shared")


class Recipe(abc.ABC):
    """How a suite builds one worker's stack and runs one job on it. Picklable (the Ray executor
    ships it to each actor) and free of driver state: a record comes back, nothing is written
    here but the episode's trace directory."""

    @abc.abstractmethod
    def stack(self, config: RuntimeConfig, index: int, router: str, *, start_router: bool) -> LocalStack:
        """Worker ``index``'s stack (not started), its services connecting to ``router``
        (``tcp/HOST:PORT``); ``start_router``: this stack opens that router itself."""

    @abc.abstractmethod
    def run(self, stack_config: RuntimeConfig, connections: ServiceConnections, job: Any) -> dict[str, Any]:
        """One job on a live stack: the record (a JSON object) for ``runs.jsonl``."""

    def check_worker(self) -> None:  # noqa: B027 - most recipes need nothing of a worker's machine
        """Refuse, on a worker's machine and before its stack starts, what that machine lacks (an API
        key in its environment). A local worker shares the driver's checks."""

    def solo(self, config: RuntimeConfig) -> contextlib.AbstractContextManager[RuntimeConfig] | None:
        """A single local worker's stack configuration (e.g. the running stack), or None to start one
        with :meth:`stack` like any other worker."""
        return None


class Worker(abc.ABC):
    """One live stack that runs jobs, one at a time."""

    name: str

    @abc.abstractmethod
    def run(self, job: Any) -> dict[str, Any]:
        """Run ``job``; returns its record. Raises only when the worker itself failed (an episode
        that failed is a record)."""


class Executor(abc.ABC):
    """Starts the workers of an evaluation and stops them afterwards."""

    name: ClassVar[str]

    def check(self) -> None:  # noqa: B027 - most executors have nothing to check
        """Refuse a bad configuration before any stack starts (ConfigError, one line)."""

    @abc.abstractmethod
    def workers(
        self, config: RuntimeConfig, recipe: Recipe, count: int
    ) -> contextlib.AbstractContextManager[list[Worker]]:
        """``count`` live workers (every stack answering health), stopped on exit."""


# -- local: child processes of this machine ---------------------------------------------------------


class _LocalWorker(Worker):
    def __init__(self, name: str, recipe: Recipe, stack_config: RuntimeConfig) -> None:
        self.name = name
        self.recipe = recipe
        self.config = stack_config
        self.connections = ServiceConnections(stack_config)

    def run(self, job: Any) -> dict[str, Any]:
        return self.recipe.run(self.config, self.connections, job)


@dataclasses.dataclass(frozen=True)
class LocalExecutor(Executor):
    """``count`` stacks of child processes behind one zenoh router on loopback (the first stack
    owns it); one worker uses the recipe's :meth:`Recipe.solo` stack when it has one."""

    name: ClassVar[str] = "local"

    @contextlib.contextmanager
    def workers(self, config: RuntimeConfig, recipe: Recipe, count: int) -> Iterator[list[Worker]]:
        with contextlib.ExitStack() as stacks:  # exits in reverse: the router-owning stack 0 stops last
            solo = recipe.solo(config) if count == 1 else None
            if solo is not None:
                configs = [stacks.enter_context(solo)]
            else:
                router = f"tcp/127.0.0.1:{free_port()}"
                log.info("starting a router on %s and %d stacks", router, count)
                started = [
                    stacks.enter_context(recipe.stack(config, i, router, start_router=i == 0)) for i in range(count)
                ]
                for stack in started:
                    stack.wait_live(STACK_START_TIMEOUT_S)
                configs = [stack.config for stack in started]
            workers = [_LocalWorker(f"local-{i}", recipe, cfg) for i, cfg in enumerate(configs)]
            try:
                yield list(workers)
            finally:
                for w in workers:
                    w.connections.close()


# -- ray: one actor per worker ----------------------------------------------------------------------


class StackActor:
    """The body of a Ray actor: one worker's stack on the actor's node (``ray.remote`` wraps it
    lazily, so this module imports without Ray)."""

    def __init__(self) -> None:
        self.stack: LocalStack | None = None
        self.connections: ServiceConnections | None = None
        self.recipe: Recipe | None = None

    def start(
        self, config: RuntimeConfig, recipe: Recipe, index: int, router: str | None, cwd: str, timeout_s: float
    ) -> str:
        """Start the stack (its own router on loopback when ``router`` is None, else connect to
        ``router``) and wait until it is live; returns ``node-ip namespace``."""
        import ray  # noqa: PLC0415 - only inside a Ray worker

        if Path(cwd).is_dir():
            os.chdir(cwd)  # relative --out and task paths mean what they mean on the driver (a shared filesystem)
        recipe.check_worker()
        own_router = router is None
        endpoint = f"tcp/127.0.0.1:{free_port()}" if own_router else router
        self.recipe = recipe
        self.stack = recipe.stack(config, index, endpoint, start_router=own_router)
        self.stack.__enter__()
        self.stack.wait_live(timeout_s)
        self.connections = ServiceConnections(self.stack.config)
        return f"{ray.util.get_node_ip_address()} {self.stack.config.namespace}"

    def run(self, job: Any) -> dict[str, Any]:
        assert self.recipe is not None and self.stack is not None and self.connections is not None
        return self.recipe.run(self.stack.config, self.connections, job)

    def stop(self) -> None:
        if self.connections is not None:
            self.connections.close()
        if self.stack is not None:
            self.stack.stop()
        self.stack = self.connections = None


class _RayWorker(Worker):
    def __init__(self, name: str, actor: Any) -> None:
        self.name = name
        self.actor = actor

    def run(self, job: Any) -> dict[str, Any]:
        import ray  # noqa: PLC0415 - lazy: Ray is optional

        try:
            return ray.get(self.actor.run.remote(job))
        except ray.exceptions.RayTaskError as exc:  # the recipe raised: the same exception as a local worker's
            raise exc.as_instanceof_cause() from None
        except ray.exceptions.RayActorError as exc:
            raise PigeyError(f"ray worker {self.name} died (its node or process was lost): {exc}") from None


@dataclasses.dataclass(frozen=True)
class RayExecutor(Executor):
    """One Ray actor per worker; each starts its worker's stack on its node (docs/ray.md).

    ``address``: ``auto`` (``ray.init()``: ``RAY_ADDRESS``, else a cluster ``ray start`` runs on
    this machine, else a new local one), ``local`` (always a new local cluster), or a cluster's
    ``HOST:PORT`` (the head's GCS address). When Ray is already initialised in this process (a test,
    a notebook) that connection is used and left open. ``cpus_per_worker`` / ``gpus_per_worker``:
    each actor's resource request (``gpus_per_worker=1``: one VLA server per GPU; Ray sets
    ``CUDA_VISIBLE_DEVICES`` and the stack's services inherit it). ``router``: ``per-worker``
    (each actor's stack opens its own zenoh router on its node's loopback; nothing but Ray
    crosses nodes) or ``shared`` (the driver opens one router on ``router_listen``, default
    ``tcp/0.0.0.0:<free port>``, and every stack connects to it at the driver node's address)."""

    name: ClassVar[str] = "ray"

    address: str = "auto"
    cpus_per_worker: float = 1.0
    gpus_per_worker: float = 0.0
    router: str = "per-worker"
    router_listen: str | None = None

    def check(self) -> None:
        if self.router not in RAY_ROUTERS:
            raise ConfigError(f"--ray-router must be one of {', '.join(RAY_ROUTERS)}, got {self.router!r}")
        if self.router_listen is not None and self.router != "shared":
            raise ConfigError("--ray-router-listen needs --ray-router shared")
        if self.cpus_per_worker < 0 or self.gpus_per_worker < 0:
            raise ConfigError("--ray-cpus-per-worker and --ray-gpus-per-worker must be 0 or more")
        if not self.address.strip():
            raise ConfigError("--ray needs an address: auto, local or the head's HOST:PORT")
        if self.address.startswith("ray://"):
            raise ConfigError(
                "--ray ray://…: Ray Client needs ray[client], which is not installed; give the head's HOST:PORT "
                "(run pigey eval on a cluster node)"
            )
        if self.router_listen is not None:
            _split_endpoint(self.router_listen)
        if self.address not in ("auto", "local"):
            _reachable(self.address)  # ray.init waits minutes on an address nothing listens on
        _import_ray()

    @contextlib.contextmanager
    def workers(self, config: RuntimeConfig, recipe: Recipe, count: int) -> Iterator[list[Worker]]:
        ray = _import_ray()
        with contextlib.ExitStack() as cleanup:
            if not ray.is_initialized():
                address = None if self.address == "auto" else self.address
                log.info("connecting to Ray (%s)", self.address)
                try:
                    ray.init(address=address, namespace="pigey-eval", logging_level=logging.WARNING)
                except (ConnectionError, ValueError, RuntimeError) as exc:
                    raise PigeyError(
                        f"cannot start or reach a Ray cluster at --ray {self.address}: {one_line(exc)} "
                        "(is `ray start --head` running there, and this machine holding its auth token?)"
                    ) from None
                cleanup.callback(ray.shutdown)
            self._check_resources(ray, count)
            router = cleanup.enter_context(self._shared_router(ray)) if self.router == "shared" else None
            actor_class = ray.remote(StackActor)
            options: dict[str, Any] = {"num_cpus": self.cpus_per_worker, "num_gpus": self.gpus_per_worker}
            env = forwarded_env()
            if env:
                options["runtime_env"] = {"env_vars": env}
            actors = [actor_class.options(**options).remote() for _ in range(count)]
            cleanup.callback(_stop_actors, ray, actors)
            starts = [
                a.start.remote(config, recipe, i, router, os.getcwd(), STACK_START_TIMEOUT_S)
                for i, a in enumerate(actors)
            ]
            try:
                where = ray.get(starts, timeout=STACK_START_TIMEOUT_S + 60.0)
            except ray.exceptions.GetTimeoutError:
                raise PigeyError(
                    f"{count} Ray worker stacks did not start within {STACK_START_TIMEOUT_S + 60:.0f} s: does the "
                    "cluster have the resources (ray status) and this repository and its .venv on every node?"
                ) from None
            except ray.exceptions.RayError as exc:  # a stack that raised, or an actor that died starting
                cause = exc.cause if isinstance(exc, ray.exceptions.RayTaskError) and exc.cause else exc
                raise PigeyError(
                    f"a Ray worker's stack did not start: {one_line(cause)} (a worker reads secrets such as "
                    "API keys from its node's environment: set them where `ray start` runs)"
                ) from None
            for i, w in enumerate(where):
                log.info("ray worker %d: node %s namespace %s", i, *w.split(" ", 1))
            yield [_RayWorker(f"ray-{i}", a) for i, a in enumerate(actors)]

    def _check_resources(self, ray: Any, count: int) -> None:
        total = ray.cluster_resources()
        for resource, per in (("CPU", self.cpus_per_worker), ("GPU", self.gpus_per_worker)):
            have = total.get(resource, 0.0)
            if per * count > have:
                flag = f"--ray-{resource.lower()}s-per-worker"
                raise ConfigError(
                    f"{count} Ray workers x {flag} {per:g} need {per * count:g} {resource}, the cluster has {have:g}: "
                    f"use fewer --workers or a smaller {flag}"
                )

    @contextlib.contextmanager
    def _shared_router(self, ray: Any) -> Iterator[str]:
        listen = self.router_listen or f"tcp/0.0.0.0:{free_port('0.0.0.0')}"
        host, port = _split_endpoint(listen)
        try:
            session = open_session(ZenohConfig(mode="router", connect=(), listen=(listen,)))
        except Exception as exc:
            raise PigeyError(
                f"cannot open the shared zenoh router on {listen}: {exc}; pick another --ray-router-listen"
            ) from exc
        advertised = host if host not in ("0.0.0.0", "[::]") else ray.util.get_node_ip_address()
        endpoint = f"tcp/{advertised}:{port}"
        log.info("shared zenoh router listening on %s, workers connect to %s", listen, endpoint)
        try:
            yield endpoint
        finally:
            session.close()


def _reachable(address: str, timeout_s: float = 10.0) -> None:
    host, _, port = address.rpartition(":")
    if not host or not port.isdigit():
        raise ConfigError(f"--ray takes auto, local or the head's HOST:PORT, got {address!r}")
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=timeout_s).close()
    except OSError as exc:
        raise PigeyError(
            f"no Ray head answers at {address} ({exc}): start one there with `ray start --head --port {port}`"
        ) from None


def _split_endpoint(endpoint: str) -> tuple[str, str]:
    host, _, port = endpoint.removeprefix("tcp/").rpartition(":")
    if not endpoint.startswith("tcp/") or not port.isdigit() or not host:
        raise ConfigError(f"--ray-router-listen takes tcp/HOST:PORT, got {endpoint!r}")
    return host, port


def one_line(exc: BaseException) -> str:
    return " | ".join(line.strip() for line in str(exc).splitlines() if line.strip()) or type(exc).__name__


def _stop_actors(ray: Any, actors: list[Any]) -> None:
    """Stop each actor's stack (its services exit), then the actors themselves."""
    try:
        ray.get([a.stop.remote() for a in actors], timeout=STACK_STOP_TIMEOUT_S)
    except Exception as exc:  # noqa: BLE001 - the actors go anyway; their services follow their parent
        log.warning("stopping the Ray workers' stacks: %s", exc)
    for a in actors:
        with contextlib.suppress(Exception):
            ray.kill(a)


def _import_ray() -> Any:
    try:
        import ray  # noqa: PLC0415 - optional dependency
    except ImportError:
        raise ConfigError(
            f"--ray needs Ray, which is not installed: .venv/bin/python -m pip install ray=={RAY_VERSION} "
            "(or scripts/setup.sh --test, which installs requirements-torch.lock)"
        ) from None
    return ray


EXECUTORS: dict[str, type[Executor]] = {cls.name: cls for cls in (LocalExecutor, RayExecutor)}
"""Every executor by name (``pigey eval``: ``--workers`` alone is ``local``, ``--ray`` is ``ray``)."""
