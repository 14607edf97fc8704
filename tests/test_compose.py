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
        assert service["environment"]["PIGEY_ZENOH_CONNECT"] == "tcp/router:7447"
        assert "pigey" in service["healthcheck"]["test"] and name in service["healthcheck"]["test"]
    for name in ("perception", "tamp", "vla_server", "orchestrator"):
        needs = services[name]["depends_on"]
        assert needs["robot_bridge"]["condition"] == "service_healthy"
    assert {d["condition"] for d in services["orchestrator"]["depends_on"].values()} == {"service_healthy"}
    assert any(str(p["target"]) == "8080" for p in services["orchestrator"]["ports"])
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


def test_each_file_starts_with_how_to_run_it_and_the_image_runs_the_readme_setup():
    for path in [*COMPOSE.glob("docker-compose*.yml"), COMPOSE / "Dockerfile", *COMPOSE.glob("*.json5")]:
        first = path.read_text().splitlines()[0]
        assert "Run with:" in first, path.name
    dockerfile = (COMPOSE / "Dockerfile").read_text()
    assert "bash scripts/setup.sh" in dockerfile and "requirements-torch.lock" in dockerfile
