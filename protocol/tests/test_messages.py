"""Every request and reply type of every service: examples round-trip; contracts are enforced."""

from __future__ import annotations

import numpy as np
import pytest
from pigey_protocol import JSON, MSGPACK, SERVICES, Message, NotFound, service_spec
from pigey_protocol.errors import ErrorCode, ErrorReply, RpcError, RpcTimeout, Unavailable
from pigey_protocol.messages.common import CameraFrame, CameraIntrinsics, FailureCode, Pose, Trajectory
from pigey_protocol.messages.robot_bridge import ResetRequest
from pigey_protocol.messages.tamp import ActionResult, DropAboveRequest
from pigey_protocol.services import HEALTH
from pigey_protocol.testing import messages_equal

ALL_TYPES = sorted(
    {t for spec in SERVICES.values() for m in spec.methods for t in (m.request, m.reply)}, key=lambda t: t.__name__
)


@pytest.mark.parametrize("codec", [MSGPACK, JSON], ids=lambda c: c.name)
@pytest.mark.parametrize("message_type", ALL_TYPES, ids=lambda t: t.__name__)
def test_every_message_type_round_trips(codec, message_type):
    example = message_type.example()
    assert messages_equal(codec.decode(codec.encode(example), message_type), example)


def test_every_service_of_the_design_is_defined_with_health():
    assert set(SERVICES) == {"robot_bridge", "perception", "tamp", "vla_server", "orchestrator"}
    for spec in SERVICES.values():
        assert spec.methods[0] is HEALTH
        for method in spec.methods:
            assert issubclass(method.request, Message) and issubclass(method.reply, Message)
            assert method.timeout_s > 0


def test_tool_backends_named_in_the_design_exist():
    wanted = {
        "tamp": {"pick", "drop_above", "release", "go_home", "look_away", "look_back"},
        "perception": {"perceive", "verify_candidate"},
        "vla_server": {"infer", "rollout"},
        "robot_bridge": {"reset", "observe", "execute_trajectory", "step_action", "gripper", "move_to_named", "stop"},
    }
    for service, methods in wanted.items():
        assert methods <= {m.name for m in SERVICES[service].methods}


def test_simulator_only_methods_are_marked():
    flagged = {m.name for m in SERVICES["robot_bridge"].methods if m.simulator_only}
    assert flagged == {"sim_segmentation", "sim_state", "sim_evaluate", "libero_task", "libero_success"}


def test_unknown_method_and_service_suggest_the_closest_name():
    with pytest.raises(NotFound, match="Did you mean 'pick'"):
        service_spec("tamp").method("pik")
    with pytest.raises(NotFound, match="Did you mean 'perception'"):
        service_spec("perceptoin")


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({}, "target_label .* or abs_x"),
        ({"abs_x": 0.5, "abs_y": 0.1}, "all of abs_x, abs_y, abs_z"),
    ],
)
def test_drop_above_needs_a_target_or_all_three_coordinates(kwargs, message):
    with pytest.raises(ValueError, match=message):
        DropAboveRequest(**kwargs)


def test_drop_above_modes():
    assert not DropAboveRequest(target_label="plate", dx_m=0.05).absolute
    assert DropAboveRequest(target_label="plate", abs_x=0.5, abs_y=0.0, abs_z=0.2).absolute


def test_reset_takes_exactly_one_scene_source():
    with pytest.raises(ValueError, match="exactly one"):
        ResetRequest()
    with pytest.raises(ValueError, match="exactly one"):
        ResetRequest(scene="a", scene_yaml="objects: []")


def test_action_result_failure_code_agrees_with_success():
    common = dict(is_grasped=False, gripper_width_m=0.0, elapsed_s=1.0)
    with pytest.raises(ValueError, match="needs a failure code"):
        ActionResult(success=False, **common)
    with pytest.raises(ValueError, match="no failure code"):
        ActionResult(success=True, failure=FailureCode.PLAN_FAILED, **common)


def test_camera_frame_sizes_must_agree():
    intr = CameraIntrinsics(width=6, height=4, fx=1, fy=1, cx=3, cy=2)
    pose = Pose(position=(0, 0, 1))
    with pytest.raises(ValueError, match="intrinsics say 6x4"):
        CameraFrame(rgb=np.zeros((5, 6, 3), np.uint8), intrinsics=intr, camera_to_base=pose)
    with pytest.raises(ValueError, match="depth shape"):
        CameraFrame(
            rgb=np.zeros((4, 6, 3), np.uint8), depth=np.zeros((4, 5), np.float32), intrinsics=intr, camera_to_base=pose
        )


def test_trajectory_lengths_must_agree():
    with pytest.raises(ValueError, match="times_s has 2 entries"):
        Trajectory(times_s=np.zeros(2), positions_rad=np.zeros((3, 7)))


def test_error_replies_map_to_typed_exceptions_and_back():
    err = RpcError.from_reply(ErrorReply(code=ErrorCode.TIMEOUT, message="slow", retryable=False))
    assert isinstance(err, RpcTimeout) and err.message == "slow" and not err.retryable
    assert Unavailable("x").retryable  # safe to retry: nothing ran
    assert not RpcTimeout("x").retryable  # may have run
    assert Unavailable("gone", retryable=False).to_reply().retryable is False
    assert str(err) == "timeout: slow"
