"""The ``pigey`` command line.

Exit codes: 0 success, 1 the work itself failed, 2 a usage, configuration or system error.
Results go to stdout (one JSON object with ``--json`` or for ``bench``); logs go to stderr.
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import json
import logging
import signal
import sys
import threading
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, NoReturn

from pigey_protocol.errors import PigeyProtocolError
from pigey_protocol.services import SERVICES

from pigey import settings
from pigey.errors import ConfigError, PigeyError
from pigey.runtime.config import DEFAULT_ROUTER_ENDPOINT, add_runtime_arguments, load_config
from pigey.runtime.logs import setup_logging
from pigey.runtime.registry import choose

if TYPE_CHECKING:
    from .eval.executors import Executor

EXIT_OK, EXIT_FAILED, EXIT_USAGE = 0, 1, 2

# Each command imports what it needs inside its handler, for start-up cost: `pigey config`,
# `pigey tasks` or `pigey serve perception` must not load MuJoCo, OMPL, torch or the orchestrator.


def _cmd_serve(args: argparse.Namespace) -> int:
    from pigey.runtime.host import run_service

    options = {"ws_port": args.ws_port} if args.ws_port is not None else {}
    if args.http_port is not None:
        options["http_port"] = args.http_port
    return run_service(args.service, load_config(args), options=options)


def _cmd_up(args: argparse.Namespace) -> int:
    from apps.up import STACK_ORDER, run_up

    config = load_config(args)
    setup_logging(config.log_level, config.log_format, service="up")
    services = [s.strip() for s in args.services.split(",") if s.strip()] if args.services else list(STACK_ORDER)
    for name in services:  # before the router starts
        choose(SERVICES, name, "service", ConfigError)
    return run_up(
        config,
        services,
        router_listen=args.router_listen,
        start_router=not args.no_router,
        startup_timeout_s=args.startup_timeout,
        extra_env={"PIGEY_HTTP_PORT": str(args.http_port)} if args.http_port is not None else None,
    )


def _cmd_router(args: argparse.Namespace) -> int:
    from pigey_protocol.transport import ZenohConfig, open_session

    config = load_config(args)
    setup_logging(config.log_level, config.log_format, service="router")
    router = open_session(
        ZenohConfig(mode="router", connect=(), listen=tuple(args.listen), config_file=config.zenoh.config_file)
    )
    logging.getLogger("pigey.router").info("zenoh router listening on %s", ", ".join(args.listen))
    stop = threading.Event()
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    while not stop.wait(0.5):
        pass
    router.close()
    return EXIT_OK


def _cmd_health(args: argparse.Namespace) -> int:
    """Exit 0 when every named service answers health (compose healthchecks run this)."""
    from pigey_protocol.errors import RpcError

    from pigey.runtime.connections import ServiceConnections

    for name in args.services:
        choose(SERVICES, name, "service", ConfigError)
    config = load_config(args)
    connections = ServiceConnections(config)
    failed = False
    try:
        for name in args.services or list(SERVICES):
            try:
                reply, seconds = connections.client(SERVICES[name]).health(timeout_s=args.timeout)
                print(f"{name:13s} live  {seconds * 1e3:7.1f} ms  {reply.backend}  ready={reply.ready}")
                failed |= not reply.ready
            except RpcError as exc:
                print(f"{name:13s} DOWN  {exc.code.value}: {exc.message}")
                failed = True
    finally:
        connections.close()
    return EXIT_FAILED if failed else EXIT_OK


def _cmd_smoke(args: argparse.Namespace) -> int:
    from apps.smoke import run_smoke

    config = load_config(args)
    setup_logging(config.log_level, config.log_format, service="smoke")
    return run_smoke(config, router_listen=args.router_listen, as_json=args.json)


def _cmd_scenes(args: argparse.Namespace) -> int:
    from apps.run import check_scene
    from pigey.task import BUILTIN_SCENES, load_scene, scene_names

    names = args.names or list(scene_names())
    for name in names:
        if not Path(name).exists():
            check_scene(name)
    if not args.render:
        for name in names:
            ids = load_scene(name).ids if name in BUILTIN_SCENES else ()
            print(f"{name:14} {', '.join(ids)}")
        return EXIT_OK
    from services.robot_bridge.sim.snapshot import render_scene

    for name in names:
        out = render_scene(name, Path(args.render) / f"{Path(name).stem}.png", seed=args.seed)
        print(out)
    return EXIT_OK


# One entry per benchmark: name -> "module:function" returning a JSON-able dict (imported lazily).
BENCHMARKS: dict[str, str] = {
    "rpc": "apps.bench.rpc:run_rpc_bench",
    "sim": "apps.bench.sim:run_sim_bench",
    "perception": "apps.bench.perception:run_perception_bench",
    "tamp": "apps.bench.tamp:run_tamp_bench",
    "vla": "apps.bench.vla:run_vla_bench",
    "episode": "apps.bench.episode:run_episode_bench",
    "parser": "apps.bench.parser:run_parser_bench",
    "libero": "apps.bench.libero:run_libero_bench",
}


def _cmd_run(args: argparse.Namespace) -> int:
    from apps.run import check_spec, exit_code, find_task, run_episode, scene_spec, spec_from_task

    config = load_config(args)
    setup_logging(config.log_level, config.log_format, service="run")
    options = {
        "seed": args.seed,
        "reasoner": args.reasoner,
        "condition": args.condition,
        "max_steps": args.max_steps,
        "trace_dir": args.trace_dir,
        "rerun": args.rerun,
    }
    if args.task or args.task_file:
        if args.instruction:
            raise ConfigError("give an INSTRUCTION or --task/--task-file, not both")
        path = Path(args.task_file) if args.task_file else find_task(args.task)
        spec = spec_from_task(path, **options)
    elif args.instruction:
        spec = scene_spec(args.scene, args.instruction, **options)
    else:
        raise ConfigError("give an INSTRUCTION, --task ID or --task-file FILE")
    check_spec(spec)  # before any stack is looked for or started
    result = run_episode(config, spec)
    if args.json:
        print(json.dumps({k: v for k, v in result.items() if k not in ("message", "video")}))
    else:
        print(f"episode {result['episode_id']}: {result['final_status']} ({result['message']})")
        print(f"  success: {result['success']}  steps: {result['steps']}  wall: {result['wall_s']:.1f} s")
        for call in result["tool_calls"]:
            mark = "ok" if call["ok"] else f"FAILED {call['failure']}"
            print(f"  - {call['name']}({json.dumps(call['args'])}) {mark}")
        print(f"  trace: {result['trace_dir']}")
        print(f"  video: {result['video']}")
    return exit_code(result)


def _cmd_tasks(args: argparse.Namespace) -> int:
    import yaml

    from apps.run import task_files

    for task_id, path in task_files().items():
        data = yaml.safe_load(path.read_text())
        print(f"{task_id:6s} {data.get('category', ''):24s} {data.get('instruction', '')}")
    return EXIT_OK


def _cmd_eval_libero(args: argparse.Namespace, executor: Executor) -> int:
    from .eval.libero import CONDITIONS, DEFAULT_PYTHON, SUITES, LiberoOptions, run_libero_eval

    config = load_config(args)
    setup_logging(config.log_level, config.log_format, service="eval")
    conditions = args.conditions if args.conditions != "agentic,direct,open_loop" else ",".join(CONDITIONS)
    try:
        tasks = [int(t) for t in args.libero_tasks.split(",")] if args.libero_tasks else list(range(10))
    except ValueError:
        raise ConfigError(f"--libero-tasks takes task indices 0-9, got {args.libero_tasks!r}") from None
    options = LiberoOptions(
        suites=[s.strip() for s in args.suites.split(",")] if args.suites else list(SUITES),
        tasks=tasks,
        conditions=[c.strip() for c in conditions.split(",") if c.strip()],
        trials=args.trials,
        out=Path(args.out if args.out != "runs/eval" else "runs/libero-pro"),
        reasoner=args.reasoner,
        vla_backend=args.vla_backend,
        workers=args.workers,
        max_steps=args.max_steps,
        max_episodes=args.max_episodes,
        libero_python=Path(args.libero_python) if args.libero_python else DEFAULT_PYTHON,
        progress=not args.no_progress,
        rerun=args.rerun,
        executor=executor,
    )
    results = run_libero_eval(config, options)
    if args.json:
        print(json.dumps(results))
    else:
        sys.stdout.write(Path(options.out, "results.md").read_text(encoding="utf-8"))
    return EXIT_OK if results["complete"] else EXIT_FAILED


def _cmd_eval(args: argparse.Namespace) -> int:
    executor = _eval_executor(args)
    if args.suite == "libero-pro":
        return _cmd_eval_libero(args, executor)
    from .eval import EvalOptions, run_eval
    from .eval.report import CONDITION_TITLES, column_order

    config = load_config(args)
    setup_logging(config.log_level, config.log_format, service="eval")
    options = EvalOptions(
        tasks=args.tasks,
        task_files=args.task_file or (),
        conditions=[c.strip() for c in args.conditions.split(",") if c.strip()],
        trials=args.trials,
        out=Path(args.out),
        reasoner=args.reasoner,
        workers=args.workers,
        max_steps=args.max_steps,
        max_episodes=args.max_episodes,
        progress=not args.no_progress,
        rerun=args.rerun,
        record_steps=args.record_steps,
        executor=executor,
    )
    results = run_eval(config, options)
    if args.json:
        print(json.dumps(results))
    else:
        for cond in column_order(list(results["conditions"])):
            row = results["conditions"][cond]
            rate = "-" if row["success_rate"] is None else f"{100 * row['success_rate']:.1f} %"
            print(
                f"{CONDITION_TITLES.get(cond, cond):24s} {row['successes']:3d}/{row['episodes']:<3d} episodes "
                f"({rate}), {row['tasks_solved']}/{len(row['tasks'])} tasks solved in every trial"
            )
        print(f"results: {Path(args.out) / 'results.md'}  {Path(args.out) / 'results.json'}")
    return EXIT_OK if results["complete"] else EXIT_FAILED


def _eval_executor(args: argparse.Namespace) -> Executor:
    """``--ray`` and its options as an executor (``local`` without ``--ray``)."""
    from .eval.executors import EXECUTORS

    ray_flags = {
        "--ray-cpus-per-worker": args.ray_cpus_per_worker,
        "--ray-gpus-per-worker": args.ray_gpus_per_worker,
        "--ray-router": args.ray_router,
        "--ray-router-listen": args.ray_router_listen,
    }
    if args.ray is None:
        given = [flag for flag, value in ray_flags.items() if value is not None]
        if given:
            raise ConfigError(f"{', '.join(given)} needs --ray ADDRESS (auto for a local cluster)")
        return EXECUTORS["local"]()
    fields = {
        "address": args.ray,
        "cpus_per_worker": args.ray_cpus_per_worker,
        "gpus_per_worker": args.ray_gpus_per_worker,
        "router": args.ray_router,
        "router_listen": args.ray_router_listen,
    }
    return EXECUTORS["ray"](**{k: v for k, v in fields.items() if v is not None})


def _cmd_bench(args: argparse.Namespace) -> int:
    target = BENCHMARKS.get(args.target)
    module_name, _, attr = (target or "").partition(":")
    if target is None or importlib.util.find_spec(module_name) is None:
        known = ", ".join(name for name, t in BENCHMARKS.items() if importlib.util.find_spec(t.split(":")[0]))
        print(f"pigey bench: {args.target!r} is not built yet; available: {known}", file=sys.stderr)
        return EXIT_USAGE
    config = load_config(args)
    setup_logging(config.log_level, config.log_format, service="bench")
    run: Callable[[], dict] = getattr(importlib.import_module(module_name), attr)
    result = run()
    print(json.dumps(result, indent=2 if not args.json else None))
    return EXIT_OK


_RERUN_HELP = "also write episode.rrd (a Rerun recording) in each trace folder; needs rerun-sdk [$PIGEY_RERUN]"
_HTTP_PORT_HELP = "orchestrator: HTTP API and viewer port (default $PIGEY_HTTP_PORT or 8080; 0 = any free port)"


def _cmd_calibrate(args: argparse.Namespace) -> int:
    from apps.calibrate import run

    return run(args)


def _cmd_export_lerobot(args: argparse.Namespace) -> int:
    """Traces as a LeRobotDataset; one JSON summary on stdout. Errors (no lerobot, no steps) exit 2."""
    from apps.export import export_lerobot

    summary = export_lerobot(args.traces, args.out, repo_id=args.repo_id, fps=args.fps)
    print(json.dumps(summary))
    return EXIT_OK


def _cmd_config(args: argparse.Namespace) -> int:
    """Every setting with its effective value (secrets masked), type, default, unit and meaning."""
    try:
        table = list(settings.rows())
    except ConfigError as exc:
        print(f"pigey config: {exc}", file=sys.stderr)
        return EXIT_USAGE
    if args.markdown:
        print(settings.markdown_table(), end="")
        return EXIT_OK
    if args.json:
        print(
            json.dumps(
                [
                    {
                        "group": r.group,
                        "variable": r.env,
                        "type": r.type,
                        "default": None if r.secret and r.default is not None else r.default,
                        "unit": r.unit,
                        "meaning": r.meaning,
                        "secret": r.secret,
                        "set": r.is_set,
                        "value": settings.mask(r),
                    }
                    for r in table
                ],
                indent=2,
            )
        )
        return EXIT_OK
    group = None
    for r in table:
        if r.group != group:
            group = r.group
            print(f"[{settings.GROUPS[group].title or group}]")
        where = "set" if r.is_set else "default"
        unit = f" [{r.unit}]" if r.unit else ""
        print(f"  {r.env:30} {settings.mask(r):28} {where:7} {r.type}{unit}: {r.meaning}")
    return EXIT_OK


class _Parser(argparse.ArgumentParser):
    """argparse with its usage errors on one line (``pigey run: argument --condition: ...; see --help``), exit 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USAGE, f"{self.prog}: {message} (see `{self.prog} --help`)\n")


def build_parser() -> argparse.ArgumentParser:
    defaults = settings.AppSettings.from_env()
    parser = _Parser(prog="pigey", description="Pigey: a closed-loop physical agent orchestrator.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("config", help="print every PIGEY_* setting: effective value, type, default, meaning")
    p.add_argument("--json", action="store_true", help="print a JSON list")
    p.add_argument("--markdown", action="store_true", help="print the reference table (defaults) as Markdown")
    p.set_defaults(func=_cmd_config)

    p = sub.add_parser("up", help="start a zenoh router and every service locally (foreground)")
    add_runtime_arguments(p)
    p.add_argument("--router-listen", default=DEFAULT_ROUTER_ENDPOINT, help="router endpoint [%(default)s]")
    p.add_argument("--no-router", action="store_true", help="use the router in --zenoh-connect instead of starting one")
    p.add_argument("--services", help=f"comma-separated subset of: {', '.join(SERVICES)}")
    p.add_argument(
        "--startup-timeout", type=float, default=120.0, help="seconds to wait for every service [%(default)s]"
    )
    p.add_argument("--http-port", type=int, metavar="PORT", help=_HTTP_PORT_HELP)
    p.set_defaults(func=_cmd_up)

    p = sub.add_parser("serve", help="run one service (for compose or another machine)")
    p.add_argument("service", choices=list(SERVICES))
    p.add_argument(
        "--ws-port",
        type=int,
        metavar="PORT",
        help="vla_server: openpi websocket port (default $PIGEY_VLA_WS_PORT or 8000; 0 = no websocket)",
    )
    p.add_argument("--http-port", type=int, metavar="PORT", help=_HTTP_PORT_HELP)
    add_runtime_arguments(p)
    p.set_defaults(func=_cmd_serve)

    p = sub.add_parser("router", help="run a zenoh router (what the eclipse/zenoh image does in compose)")
    add_runtime_arguments(p)
    p.add_argument("--listen", action="append", default=None, metavar="ENDPOINT", help="repeatable")
    p.set_defaults(func=_cmd_router)

    p = sub.add_parser("certs", help="make the CA and per-service certificates of the TLS fabric (compose/certs)")
    from apps import certs  # the command lives in apps/certs.py

    certs.add_arguments(p)

    p = sub.add_parser("smoke", help="bring the local stack up, check every service over the protocol, stop it")
    add_runtime_arguments(p)
    p.add_argument("--router-listen", default=None, help="router endpoint [a free loopback port]")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(func=_cmd_smoke)

    p = sub.add_parser("scenes", help="list the built-in scenes, or render them to PNG files")
    p.add_argument("names", nargs="*", help="built-in scene names or scene/task files [all built-in scenes]")
    p.add_argument("--render", metavar="DIR", help="write DIR/<scene>.png with every camera side by side")
    p.add_argument("--seed", type=int, default=0, help="placement seed [%(default)s]")
    p.set_defaults(func=_cmd_scenes)

    p = sub.add_parser("run", help="run one episode (starts an embedded stack when none is running)")
    p.add_argument("instruction", nargs="?", help="what the robot should do, in words")
    p.add_argument("--task", metavar="ID", help="a task of the suite (`pigey tasks` lists them)")
    p.add_argument("--task-file", metavar="FILE", help="any task file (scene, instruction, success predicate)")
    p.add_argument("--scene", default="tabletop", help="built-in scene for an INSTRUCTION [%(default)s]")
    p.add_argument(
        "--reasoner",
        default=defaults.reasoner,
        help="offline, anthropic, openai [%(default)s]",
    )
    p.add_argument("--condition", default="agentic", choices=["agentic", "direct", "open_loop"])
    p.add_argument("--seed", type=int, default=0, help="pose randomisation seed [%(default)s]")
    p.add_argument("--max-steps", type=int, default=40, help="tool-call budget T_max [%(default)s]")
    p.add_argument("--trace-dir", default=defaults.trace_dir, help="where traces go [%(default)s]")
    p.add_argument("--rerun", action="store_true", default=None, help=_RERUN_HELP)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    add_runtime_arguments(p)
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("health", help="check that services answer health (exit 1 if one does not)")
    p.add_argument("services", nargs="*", metavar="SERVICE", help=f"services to check: {', '.join(SERVICES)} [all]")
    p.add_argument("--timeout", type=float, default=3.0, help="seconds per service [%(default)s]")
    add_runtime_arguments(p)
    p.set_defaults(func=_cmd_health)

    p = sub.add_parser("tasks", help="list the tasks of the suite")
    p.set_defaults(func=_cmd_tasks)

    p = sub.add_parser(
        "eval", help="run the task suite: tasks x conditions x trials; writes results.json and results.md"
    )
    p.add_argument("--tasks", metavar="IDS", help="comma list of task ids, id prefixes (ER) or categories [all]")
    p.add_argument(
        "--task-file", action="append", metavar="FILE", help="an external task file, repeatable (run like the suite)"
    )
    p.add_argument(
        "--conditions",
        default="agentic,direct,open_loop",
        help="comma list of agentic, direct, open_loop [%(default)s]",
    )
    p.add_argument("--trials", type=int, default=1, help="trials per task and condition; seed = trial [%(default)s]")
    p.add_argument(
        "--out", default="runs/eval", metavar="DIR", help="runs.jsonl, results.json, results.md, traces/ [%(default)s]"
    )
    p.add_argument(
        "--reasoner",
        default=defaults.reasoner,
        help="offline, anthropic, openai [%(default)s]",
    )
    p.add_argument("--workers", type=int, default=1, help="parallel simulated stacks, one namespace each [%(default)s]")
    p.add_argument(
        "--ray",
        metavar="ADDRESS",
        help="run each worker's stack as a Ray actor: auto (ray.init(): RAY_ADDRESS, a `ray start` cluster "
        "here, else a new local one), local, or a head's HOST:PORT (docs/ray.md)",
    )
    p.add_argument(
        "--ray-cpus-per-worker", type=float, metavar="N", help="--ray: CPUs each worker's actor reserves [1]"
    )
    p.add_argument(
        "--ray-gpus-per-worker",
        type=float,
        metavar="N",
        help="--ray: GPUs each worker's actor reserves; 1 = one VLA server per GPU [0]",
    )
    p.add_argument(
        "--ray-router",
        choices=("per-worker", "shared"),
        help="--ray: a zenoh router per worker on its node's loopback, or one shared router in this process "
        "[per-worker]",
    )
    p.add_argument(
        "--ray-router-listen",
        metavar="ENDPOINT",
        help="--ray-router shared: where the router listens, reachable from every node [tcp/0.0.0.0:<free port>]",
    )
    p.add_argument("--max-steps", type=int, default=40, help="tool-call budget T_max [%(default)s]")
    p.add_argument("--max-episodes", type=int, metavar="N", help="run at most N new episodes, then stop (resumable)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p.add_argument("--json", action="store_true", help="print the results object as JSON")
    p.add_argument("--rerun", action="store_true", default=None, help=_RERUN_HELP)
    p.add_argument(
        "--record-steps",
        action="store_true",
        help="probes: record per-step states, actions and motion frames in each trace (for pigey export lerobot; "
        "~2-3x slower episodes on a CPU)",
    )
    p.add_argument(
        "--suite",
        choices=("probes", "libero-pro"),
        default="probes",
        help="probes: our task files; libero-pro: the paper's six LIBERO-PRO suites [%(default)s]",
    )
    p.add_argument(
        "--suites",
        metavar="NAMES",
        help="libero-pro: comma list of object_swap, object_task, spatial_swap, spatial_task, goal_swap, "
        "goal_task [all]",
    )
    p.add_argument("--libero-tasks", metavar="INDICES", help="libero-pro: comma list of task indices 0-9 [all]")
    p.add_argument("--libero-python", metavar="PATH", help="libero-pro: the interpreter of .venv-libero [the repo's]")
    p.add_argument(
        "--vla-backend", default="scripted_libero", help="libero-pro: the VLA server's backend [%(default)s]"
    )
    add_runtime_arguments(p)
    p.set_defaults(func=_cmd_eval)

    p = sub.add_parser(
        "calibrate", help="hand-eye calibrate a camera's extrinsic with a ChArUco board (docs/cameras.md)"
    )
    p.add_argument("--camera", help="the camera's name in PIGEY_CAMERA_CONFIG (e.g. wrist, exterior_1)")
    p.add_argument(
        "--mount",
        choices=("gripper", "base"),
        default="gripper",
        help="gripper: a wrist camera, board still on the table; base: an exterior camera, board fixed to the gripper",
    )
    p.add_argument("--out", help="the calibration file to write (YAML)")
    p.add_argument(
        "--board",
        default="7x5:0.04:0.03:DICT_5X5_100",
        help="ChArUco board SQUARESxSQUARES:SQUARE_M:MARKER_M[:DICTIONARY] (metres, as printed and measured)",
    )
    p.add_argument("--samples", type=int, default=15, help="captures to collect (at least 3; 10-20 recommended)")
    p.add_argument(
        "--method",
        choices=("park", "tsai", "horaud", "andreff", "daniilidis"),
        default="park",
        help="cv2.calibrateHandEye method",
    )
    p.add_argument("--intrinsics", action="store_true", help="also solve intrinsics + distortion (opencv cameras)")
    p.add_argument("--save-samples", metavar="DIR", help="keep the images and poses collected")
    p.add_argument("--from-samples", metavar="DIR", help="solve from saved samples, without a robot")
    p.add_argument("--print-board", metavar="PNG", help="write the board image to print, and exit")
    add_runtime_arguments(p)
    p.set_defaults(func=_cmd_calibrate)

    p = sub.add_parser("export", help="export episode traces (lerobot: a LeRobotDataset)")
    formats = p.add_subparsers(dest="format", required=True, metavar="FORMAT")
    q = formats.add_parser("lerobot", help="recorded steps of episode traces as a LeRobotDataset (lerobot 0.4.4, v3.0)")
    q.add_argument("traces", nargs="+", metavar="TRACE_DIR", help="episode trace folders, one episode each")
    q.add_argument("--out", required=True, help="the dataset folder to create (must not exist)")
    q.add_argument("--repo-id", default="pigey/traces", help="the dataset's repo id (default pigey/traces)")
    q.add_argument("--fps", type=int, default=15, help="the dataset's frame rate (default 15, the rows' rate)")
    q.set_defaults(func=_cmd_export_lerobot)

    p = sub.add_parser("bench", help="benchmarks; each prints one JSON object on stdout")
    p.add_argument("target", help=f"one of: {', '.join(BENCHMARKS)}")
    p.add_argument("--json", action="store_true", help="compact JSON (always JSON)")
    add_runtime_arguments(p)
    p.set_defaults(func=_cmd_bench)
    return parser


def typed_errors() -> tuple[type[Exception], ...]:
    """The root exception of every package the CLI reaches (each error the code raises on purpose): these
    print one line and exit 2; anything else is a bug and keeps its traceback.

    A package that does not import here (the LIBERO environment has no pinocchio or OMPL) cannot raise
    either, so it is left out rather than stopping ``pigey serve robot_bridge`` there."""
    roots: list[type[Exception]] = [PigeyError, PigeyProtocolError]
    for module, name in (
        ("pigey.task", "SceneError"),
        ("pigey.task", "PredicateError"),
        ("pigey.kinematics.errors", "KinematicsError"),
        ("services.orchestrator.errors", "OrchestratorError"),
        ("services.perception.errors", "PerceptionError"),
        ("services.tamp.errors", "TampError"),
    ):
        try:
            roots.append(getattr(importlib.import_module(module), name))
        except ImportError:
            continue
    return tuple(roots)


def one_line(exc: BaseException) -> str:
    """``exc``'s message on one line (a multi-line message joined with ' | ')."""
    return " | ".join(line.strip() for line in str(exc).splitlines() if line.strip()) or type(exc).__name__


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command == "router" and not args.listen:
        args.listen = [DEFAULT_ROUTER_ENDPOINT]
    errors = typed_errors()
    try:
        return args.func(args)
    except errors as exc:
        print(f"pigey {args.command}: {one_line(exc)}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        return EXIT_FAILED
