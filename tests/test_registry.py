"""Services and backends are found by entry points; the library names none of them."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from pigey_protocol.services import SERVICES

from pigey.errors import ConfigError
from pigey.runtime import registry
from services.orchestrator.errors import OrchestratorError
from services.orchestrator.reasoners import base as reasoners_base
from services.orchestrator.reasoners import embedding

ROOT = Path(__file__).resolve().parents[1]


def test_every_service_in_the_protocol_has_a_factory_entry_point():
    assert set(registry.registered(registry.SERVICES_GROUP)) == set(SERVICES)
    for name in SERVICES:
        assert callable(registry.factory_for(name))


@pytest.mark.parametrize("group", registry.GROUPS)
def test_every_entry_point_loads(group):
    for name, entry_point in registry.registered(group).items():
        assert callable(entry_point.load()), f"{group}:{name} -> {entry_point.value} is not callable"


def test_an_unknown_service_gets_a_did_you_mean():
    with pytest.raises(ConfigError, match="unknown service 'robot_bidge'. Did you mean 'robot_bridge'"):
        registry.factory_for("robot_bidge")


def test_an_empty_group_says_to_reinstall():
    with pytest.raises(ConfigError, match="reinstall"):
        registry.registered("pigey.no_such_group")


def test_reasoners_and_embedders_are_found_by_their_entry_points():
    assert set(reasoners_base.REASONERS) == {"offline", "anthropic", "openai", "scripted"}
    assert set(embedding.EMBEDDERS) == {"auto", "minilm", "none"}
    assert type(reasoners_base.build_reasoner("offline")).__name__ == "OfflineReasoner"
    with pytest.raises(OrchestratorError, match="Did you mean 'offline'"):
        reasoners_base.build_reasoner("ofline")


def test_the_library_names_no_service_even_in_a_string():
    # The import contract sees imports; this catches "services.x.service:build"-style targets.
    quoted = re.compile(r"""["']services\.""")
    for path in (ROOT / "pigey").rglob("*.py"):
        assert not quoted.search(path.read_text()), f"{path.relative_to(ROOT)} names a service"
