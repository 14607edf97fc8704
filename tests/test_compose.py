"""The compose files validate (``docker-compose config -q``; no engine runs here) and keep the
deployment's promises: a "Run with:" line first, healthchecks, ordered start-up, published ports."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
import yaml

COMPOSE = Path(__file__).resolve().parents[1] / "compose"
BASE = COMPOSE / "docker-compose.yml"
OVERRIDES = [
    None,
    COMPOSE / "docker-compose.gpu.yml",
    COMPOSE / "docker-compose.robot.yml",
    COMPOSE / "docker-compose.libero.yml",
]
PIGEY_SERVICES = ("robot_bridge", "perception", "tamp", "vla_server", "orchestrator")


def env_file(tmp_path: Path) -> Path:
    """compose/.env.example with every required secret filled in, as a user would."""
    text = (COMPOSE / ".env.example").read_text()
    text = text.replace("GEMINI_API_KEY=\n", "GEMINI_API_KEY=test-key\n")
    path = tmp_path / ".env"
    path.write_text(text)
    return path


def _volumes(service: dict) -> list[str]:
    """Each volume as SOURCE:TARGET[:ro], whichever syntax docker-compose config printed."""
    out = []
    for v in service.get("volumes", []):
        if isinstance(v, str):
            out.append(v)
        else:
            out.append(f"{v['source']}:{v['target']}" + (":ro" if v.get("read_only") else ""))
    return out


def _ports(service: dict) -> list[tuple[str, str, str]]:
    """Each published port as (host_ip, published, target), whichever syntax docker-compose config printed."""
    out = []
    for p in service.get("ports", []):
        if isinstance(p, str):
            parts = p.split("/")[0].split(":")
            out.append((parts[0] if len(parts) == 3 else "", parts[-2], parts[-1]))
        else:
            out.append((str(p.get("host_ip", "")), str(p.get("published", "")), str(p["target"])))
    return out


def config(tmp_path: Path, override: Path | None) -> dict:
    assert shutil.which("docker-compose"), "docker-compose missing: run scripts/setup.sh --test (make test does)"
    files = ["-f", str(BASE)] + (["-f", str(override)] if override else [])
    cmd = ["docker-compose", *files, "--env-file", str(env_file(tmp_path))]
    check = subprocess.run([*cmd, "config", "-q"], capture_output=True, text=True, timeout=60)
    assert check.returncode == 0, check.stderr
    return yaml.safe_load(
        subprocess.run([*cmd, "config"], capture_output=True, text=True, timeout=60, check=True).stdout
    )


@pytest.mark.parametrize("override", OVERRIDES, ids=["base", "gpu", "robot", "libero"])
def test_every_compose_combination_validates(tmp_path, override):
    services = config(tmp_path, override)["services"]
    assert {"router", *PIGEY_SERVICES} <= set(services)
    assert services["router"]["image"].startswith("eclipse/zenoh:")
    for name in PIGEY_SERVICES:
        service = services[name]
        assert service["command"][:2] == ["serve", name]
        env = service["environment"]
        assert env["PIGEY_ZENOH_CONNECT"] == "tls/router:7447"  # the authenticated fabric
        assert env["PIGEY_ZENOH_CONFIG"] == f"/certs/{name}/zenoh.json5"  # this service's own certificate
        assert any(v.startswith(f"{COMPOSE / 'certs'}:/certs") for v in map(str, _volumes(service)))
        assert "pigey" in service["healthcheck"]["test"] and name in service["healthcheck"]["test"]
        assert "tls/router:7447" in service["healthcheck"]["test"]
    router = services["router"]
    assert router["command"] == ["-c", "/etc/zenoh/router.json5"]
    assert f"{COMPOSE / 'zenoh-router.json5'}:/etc/zenoh/router.json5:ro" in map(str, _volumes(router))
    for name in ("router", "vla_server"):  # published on loopback unless the .env says otherwise
        assert all(ip == "127.0.0.1" for ip, _, _ in _ports(services[name])), services[name]["ports"]
    assert services["vla_server"]["environment"]["PIGEY_VLA_API_KEY"]
    for name in ("perception", "tamp", "vla_server", "orchestrator"):
        needs = services[name]["depends_on"]
        assert needs["robot_bridge"]["condition"] == "service_healthy"
    assert {d["condition"] for d in services["orchestrator"]["depends_on"].values()} == {"service_healthy"}
    assert any(target == "8080" for _, _, target in _ports(services["orchestrator"]))
    if override is not None and override.name.endswith("robot.yml"):
        assert services["robot_bridge"]["environment"]["PIGEY_ROBOT_BACKEND"] == "droid"
    if override is not None and override.name.endswith("gpu.yml"):
        assert services["vla_server"]["environment"]["PIGEY_VLA_BACKEND"] == "openpi"
        assert services["openpi"]["deploy"]["resources"]["reservations"]["devices"][0]["driver"] == "nvidia"


def test_the_orchestrator_refuses_to_start_without_a_token_off_loopback(tmp_path):
    env = env_file(tmp_path)
    env.write_text(env.read_text().replace("PIGEY_API_TOKEN=change-me-to-a-long-random-string\n", ""))
    proc = subprocess.run(
        ["docker-compose", "-f", str(BASE), "--env-file", str(env), "config", "-q"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode != 0 and "PIGEY_API_TOKEN" in proc.stderr


def test_the_websocket_key_is_required_too(tmp_path):
    env = env_file(tmp_path)
    env.write_text("\n".join(line for line in env.read_text().splitlines() if not line.startswith("PIGEY_VLA_API_KEY")))
    proc = subprocess.run(
        ["docker-compose", "-f", str(BASE), "--env-file", str(env), "config", "-q"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode != 0 and "PIGEY_VLA_API_KEY" in proc.stderr


def test_the_compose_placeholders_are_refused_at_start_up():
    from pigey.errors import ConfigError
    from pigey.security import check_secret

    values = dict(
        line.split("=", 1)
        for line in (COMPOSE / ".env.example").read_text().splitlines()
        if "=" in line and line[0] != "#"
    )
    for variable in ("PIGEY_API_TOKEN", "PIGEY_VLA_API_KEY"):
        with pytest.raises(ConfigError, match="placeholder"):
            check_secret(variable, values[variable])


def test_each_file_starts_with_how_to_run_it_and_the_image_runs_the_readme_setup():
    for path in [*COMPOSE.glob("docker-compose*.yml"), COMPOSE / "Dockerfile", *COMPOSE.glob("*.json5")]:
        first = path.read_text().splitlines()[0]
        assert "Run with:" in first, path.name
    dockerfile = (COMPOSE / "Dockerfile").read_text()
    assert "bash scripts/setup.sh" in dockerfile and "requirements-torch.lock" in dockerfile


def test_the_image_never_contains_the_certificates_or_the_env_file():
    ignored = (COMPOSE.parent / ".dockerignore").read_text().splitlines()
    assert "compose/certs/" in ignored and "compose/.env" in ignored
