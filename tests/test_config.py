"""Runtime configuration: flags over environment over defaults, and clear errors."""

from __future__ import annotations

import argparse

import pytest

from pigey.errors import ConfigError
from pigey.runtime.config import Endpoint, add_runtime_arguments, load_config


def parse(*argv: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    add_runtime_arguments(parser)
    return parser.parse_args(list(argv))


def test_defaults_stay_on_loopback():
    config = load_config(parse(), env={})
    assert config.namespace == "default"
    assert config.zenoh.mode == "client" and config.zenoh.connect == ("tcp/127.0.0.1:7447",)
    assert config.zenoh.listen == () and not config.zenoh.multicast_scouting
    assert config.transports == ("zenoh",) and config.jsonl_host == "127.0.0.1"
    assert config.jsonl_port_for("tamp") == 7613


def test_environment_is_read():
    env = {
        "PIGEY_NAMESPACE": "robot2",
        "PIGEY_ZENOH_CONNECT": "tcp/10.0.0.5:7447, tcp/10.0.0.6:7447",
        "PIGEY_ZENOH_LISTEN": "tcp/0.0.0.0:7450",
        "PIGEY_ZENOH_MODE": "peer",
        "PIGEY_TRANSPORTS": "zenoh,jsonl",
        "PIGEY_JSONL_PORT": "0",
        "PIGEY_ENDPOINT_TAMP": "jsonl://gpu-box:7613",
        "PIGEY_LOG_FORMAT": "json",
    }
    config = load_config(parse(), env=env)
    assert config.namespace == "robot2"
    assert config.zenoh.connect == ("tcp/10.0.0.5:7447", "tcp/10.0.0.6:7447")
    assert config.zenoh.listen == ("tcp/0.0.0.0:7450",) and config.zenoh.mode == "peer"
    assert config.transports == ("zenoh", "jsonl") and config.jsonl_port_for("tamp") == 0
    assert config.endpoint_for("tamp") == Endpoint("jsonl", "gpu-box", 7613)
    assert config.endpoint_for("perception") == Endpoint("zenoh")


def test_flags_override_the_environment():
    env = {"PIGEY_NAMESPACE": "from-env", "PIGEY_ZENOH_CONNECT": "tcp/1.2.3.4:7447"}
    config = load_config(parse("--namespace", "from-flag", "--zenoh-connect", "tcp/127.0.0.1:9000"), env=env)
    assert config.namespace == "from-flag" and config.zenoh.connect == ("tcp/127.0.0.1:9000",)


def test_child_environment_reproduces_the_configuration():
    original = load_config(
        parse("--namespace", "n1", "--transport", "jsonl"), env={"PIGEY_ENDPOINT_TAMP": "jsonl://h:1"}
    )
    again = load_config(parse(), env=original.child_env())
    assert again == original


@pytest.mark.parametrize(
    "env, message",
    [
        ({"PIGEY_NAMESPACE": "a/b"}, "invalid namespace 'a/b'"),
        ({"PIGEY_NAMESPACE": "x*"}, "invalid namespace"),
        ({"PIGEY_ZENOH_CONNECT": "127.0.0.1:7447"}, "PROTOCOL/ADDRESS"),
        ({"PIGEY_ZENOH_MODE": "server"}, "mode 'server' unknown"),
        ({"PIGEY_ZENOH_CONNECT": "", "PIGEY_ZENOH_MODE": "client"}, "client mode needs"),
        ({"PIGEY_TRANSPORTS": "grpc"}, "transport 'grpc' unknown"),
        ({"PIGEY_JSONL_PORT": "seventy"}, "not an integer"),
        ({"PIGEY_JSONL_PORT": "70000"}, "out of range"),
        ({"PIGEY_ENDPOINT_TAMP": "http://x:1"}, "use 'zenoh' or 'jsonl://HOST:PORT'"),
        ({"PIGEY_LOG_LEVEL": "loud"}, "log level 'loud'"),
    ],
)
def test_bad_values_raise_config_errors_that_say_what_to_do(env, message):
    with pytest.raises(ConfigError, match=message):
        load_config(parse(), env=env)
