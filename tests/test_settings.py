"""One typed settings list: every PIGEY_* variable is in it, invalid values name the variable,
``pigey config`` shows the effective values with secrets masked, and only the settings module
(and process spawning) reads the environment."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from pigey import settings
from pigey.errors import ConfigError
from pigey.runtime.config import load_config

ROOT = Path(__file__).resolve().parents[1]
CODE = ("services", "pigey", "protocol", "apps")
PIGEY = [sys.executable, "-m", "pigey"]


def _code_files():
    for top in CODE:
        for path in (ROOT / top).rglob("*.py"):
            if "tests" not in path.relative_to(ROOT).parts:
                yield path


def test_every_pigey_variable_the_code_reads_is_in_the_settings_list():
    listed = {row.env for row in settings.rows({})}
    used = set()
    for path in _code_files():
        used |= set(re.findall(r"PIGEY_[A-Z0-9_]+", path.read_text()))
    # Names ending in "_" are prefixes in prose (PIGEY_ENDPOINT_<SERVICE>, PIGEY_ZENOH_*).
    used = {name for name in used if not name.endswith("_")}
    assert used - listed == set(), "add these to pigey/settings.py"
    assert len({r for r in listed if r.startswith("PIGEY_")}) >= 55


def test_each_setting_has_a_type_a_default_and_a_meaning():
    for row in settings.rows({}):
        assert row.type and row.meaning, row.env
        assert row.default is None or not row.secret, f"{row.env}: a secret has no default"


def test_only_the_settings_module_reads_the_environment():
    allowed = {
        ROOT / "pigey" / "settings.py",
        # writes, not reads: variables third-party libraries read at import (HF_HUB_OFFLINE, OMP_NUM_THREADS)
        ROOT / "services" / "orchestrator" / "reasoners" / "embedding.py",
        # an app setting its own process's default before anything reads it (no model in the timing)
        ROOT / "apps" / "bench" / "parser.py",
    }
    offenders = [
        str(path.relative_to(ROOT))
        for path in _code_files()
        if path not in allowed and re.search(r"os\.environ|getenv", path.read_text())
    ]
    assert offenders == []


def test_an_invalid_value_names_the_variable_and_what_it_should_be():
    with pytest.raises(ConfigError, match=r"PIGEY_HTTP_PORT='eighty' is not an integer \(port\)"):
        settings.OrchestratorSettings.from_env({"PIGEY_HTTP_PORT": "eighty"})
    with pytest.raises(ConfigError, match=r"PIGEY_TAMP_TABLE_Z='low' is not a number \(m\)"):
        settings.TampServiceSettings.from_env({"PIGEY_TAMP_TABLE_Z": "low"})
    with pytest.raises(ConfigError, match="PIGEY_OPENAI_IMAGES='maybe': use 1 or 0"):
        settings.ReasonerSettings.from_env({"PIGEY_OPENAI_IMAGES": "maybe"})
    with pytest.raises(ConfigError, match="PIGEY_JSONL_PORT='x' is not an integer"):
        load_config(env={"PIGEY_JSONL_PORT": "x"})


def test_an_empty_number_is_unset_and_an_empty_string_is_kept():
    assert settings.VlaSettings.from_env({"PIGEY_VLA_WS_PORT": ""}).ws_port is None
    assert settings.RuntimeSettings.from_env({"PIGEY_MAX_PAYLOAD_BYTES": ""}).max_payload_bytes == 64 << 20
    assert settings.RuntimeSettings.from_env({"PIGEY_ZENOH_CONNECT": ""}).zenoh_connect == ""  # connect to none


def test_settings_are_read_when_asked_for():
    live = settings.Settings({"PIGEY_VLA_BACKEND": "torch"})
    assert live.vla_server.backend == "torch"
    assert settings.Settings({}).vla_server.backend == "scripted"


def test_pigey_config_lists_every_setting_and_masks_secrets():
    env = {"PIGEY_API_TOKEN": "sekrit-token", "PIGEY_HTTP_PORT": "9001", "PATH": "/usr/bin:/bin"}
    result = subprocess.run([*PIGEY, "config", "--json"], capture_output=True, text=True, env=env, timeout=60)
    assert result.returncode == 0, result.stderr
    table = json.loads(result.stdout)
    assert len(table) >= 55
    rows = {r["variable"]: r for r in table}
    assert rows["PIGEY_HTTP_PORT"]["value"] == "9001" and rows["PIGEY_HTTP_PORT"]["set"]
    assert rows["PIGEY_API_TOKEN"]["value"] == "***" and rows["PIGEY_API_TOKEN"]["secret"]
    assert "sekrit" not in result.stdout
    text = subprocess.run([*PIGEY, "config"], capture_output=True, text=True, env=env, timeout=60)
    assert text.returncode == 0 and "sekrit" not in text.stdout and "PIGEY_REASONER_TIMEOUT_S" in text.stdout


def test_pigey_config_refuses_an_invalid_value_with_exit_2():
    env = {"PIGEY_MAX_QUEUED": "lots", "PATH": "/usr/bin:/bin"}
    result = subprocess.run([*PIGEY, "config"], capture_output=True, text=True, env=env, timeout=60)
    assert result.returncode == 2 and "PIGEY_MAX_QUEUED='lots'" in result.stderr


def test_docs_settings_md_is_the_generated_table():
    assert (ROOT / "docs" / "settings.md").read_text() == settings.markdown_table(), (
        "regenerate: .venv/bin/pigey config --markdown > docs/settings.md"
    )


def test_defaults_agree_with_the_modules_that_own_them():
    from services.orchestrator.reasoners import anthropic_reasoner, api, embedding
    from services.perception import gemini

    perception = settings.PerceptionSettings.from_env({})
    assert (perception.gemini_model, perception.gemini_base_url) == (gemini.DEFAULT_MODEL, gemini.DEFAULT_BASE_URL)
    reasoners = settings.ReasonerSettings.from_env({})
    assert reasoners.anthropic_model == anthropic_reasoner.DEFAULT_MODEL
    assert reasoners.anthropic_max_tokens == anthropic_reasoner.DEFAULT_MAX_TOKENS
    assert reasoners.embeddings == embedding.DEFAULT
    retry = api.RetryPolicy()
    assert (reasoners.retries, reasoners.backoff_s, reasoners.max_backoff_s, reasoners.timeout_s) == (
        retry.retries,
        retry.backoff_s,
        retry.max_backoff_s,
        retry.timeout_s,
    )
