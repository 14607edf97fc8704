"""The detector contract, passed by every detector, and the Gemini Robotics-ER mapping.

Gemini runs against a local fake of its REST API (``tests/fakes/fake_gemini_server.py``) that
answers, for each image it receives, the boxes of the objects the simulator's segmentation shows
in that image (computed here, in the test), in Gemini's documented format.
"""

from __future__ import annotations

import base64
import contextlib
import io
import json
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from fakes.fake_gemini_server import FakeGemini, generate_content_response
from pigey_protocol import Unavailable
from pigey_protocol.messages.common import Observation
from pigey_protocol.messages.perception import PerceiveRequest
from PIL import Image

from pigey.settings import PerceptionSettings
from pigey.task import load_scene, place
from services.perception.core import PerceptionCore
from services.perception.detector import Detector, build_detector, detector_names
from services.perception.errors import DetectorError, PerceptionError
from services.perception.gemini import GeminiDetector, box_pixels, build_request, parse_response
from services.perception.sim_detector import SimDetector
from services.robot_bridge.sim.mujoco_robot import MujocoRobot
from services.robot_bridge.sim.world import build_world

FIXTURE = Path(__file__).parent / "fixtures" / "gemini_robotics_er_response.json"


def sim(scene: str) -> MujocoRobot:
    placements = place(load_scene(scene), 0)
    return MujocoRobot(build_world(placements), placements)


def boxes_answer(observation: Observation):
    """A fake Gemini that boxes what the segmentation shows in whichever camera image it is sent."""
    names = {s.segment_id: s.label for s in observation.segments}
    by_image = {frame.rgb.tobytes(): frame for frame in observation.cameras.values()}

    def answer(body):
        png = base64.b64decode(body["contents"][0]["parts"][0]["inline_data"]["data"])
        frame = by_image[np.asarray(Image.open(io.BytesIO(png))).tobytes()]
        h, w = frame.rgb.shape[:2]
        items = []
        for sid in np.unique(frame.segmentation[frame.segmentation >= 0]):
            v, u = np.nonzero(frame.segmentation == sid)
            if len(v) < 12:
                continue
            box = [
                int(v.min() * 1000 / h),
                int(u.min() * 1000 / w),
                int((v.max() + 1) * 1000 / h),
                int((u.max() + 1) * 1000 / w),
            ]
            items.append({"box_2d": box, "label": names[int(sid)]})
        return 200, generate_content_response("```json\n" + json.dumps(items) + "\n```")

    return answer


@contextlib.contextmanager
def detector_for(name: str, observation: Observation) -> Iterator[Detector]:
    if name == "sim":
        yield SimDetector()
        return
    fake = FakeGemini(boxes_answer(observation))
    with fake.serve() as url:
        yield GeminiDetector("test-key", base_url=url)


@pytest.mark.parametrize("name", detector_names())
def test_every_detector_meets_the_contract(name):
    robot = sim("tabletop")
    observation = robot.observe(None, depth=True, segmentation=True)
    with detector_for(name, observation) as detector:
        cameras = ["exterior_1", "exterior_2"]
        masks = detector.detect(observation, cameras)
        core = PerceptionCore(detector, lambda request: observation)
        detections = core.perceive(PerceiveRequest(observation=observation, cameras=cameras)).detections
    assert masks and all(m.camera in cameras for m in masks)
    for m in masks:
        assert m.mask.dtype == bool and m.mask.shape == (240, 320) and m.mask.any()
        assert m.phrase == m.phrase.strip().lower() and m.phrase and 0.0 <= m.score <= 1.0
    assert {d.label for d in detections} == {"cup", "plate", "doll", "blue bowl"}
    labels = {v: k for k, v in robot.labels.items()}
    for d in detections:
        lo, hi = robot.object_aabb(labels[d.label])
        assert np.linalg.norm(np.array(d.centroid_m) - (lo + hi) / 2) < 0.03, d.label


def test_an_unknown_detector_name_says_what_exists():
    with pytest.raises(PerceptionError, match="unknown detector 'gemeni'. Did you mean 'gemini'"):
        build_detector("gemeni")


def test_a_recorded_gemini_response_maps_to_detections():
    items = parse_response(json.loads(FIXTURE.read_text()))
    assert [i["label"] for i in items] == ["blue bowl", "white cup", "plate"]  # malformed entries skipped
    assert items[0]["box_2d"] == [412.0, 301.0, 590.0, 447.0]
    assert box_pixels(items[0]["box_2d"], 320, 240) == (96, 98, 144, 142)


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ({"promptFeedback": {"blockReason": "SAFETY"}}, "no detections"),
        (generate_content_response("I see a cup"), "not JSON"),
        (generate_content_response('{"box_2d": [1, 2, 3, 4]}'), "JSON list"),
    ],
)
def test_unusable_gemini_answers_raise_detector_errors(body, message):
    with pytest.raises(DetectorError, match=message):
        parse_response(body)


def test_the_request_carries_the_image_and_the_key_only_in_a_header():
    robot = sim("tabletop")
    observation = robot.observe(["exterior_1"], depth=True, segmentation=True)
    fake = FakeGemini(boxes_answer(observation))
    with fake.serve() as url:
        detector = GeminiDetector("secret-key-123", base_url=url, model="gemini-robotics-er-2-preview")
        detector.detect(observation, ["exterior_1"])
    (request,) = fake.requests
    assert request["path"] == "/v1beta/models/gemini-robotics-er-2-preview:generateContent"
    headers = {k.lower(): v for k, v in request["headers"].items()}
    assert headers["x-goog-api-key"] == "secret-key-123" and "secret" not in request["path"]
    image = request["body"]["contents"][0]["parts"][0]["inline_data"]
    assert image["mime_type"] == "image/png"
    assert np.asarray(Image.open(io.BytesIO(base64.b64decode(image["data"])))).shape == (240, 320, 3)
    assert "secret" not in repr(detector)
    assert build_request(b"png")["contents"][0]["parts"][1]["text"].startswith("Detect every distinct object")


def test_gemini_api_failures_answer_unavailable_and_a_missing_key_is_a_clear_error(monkeypatch):
    robot = sim("tabletop")
    observation = robot.observe(["exterior_1"], depth=True)
    fake = FakeGemini(lambda body: (429, {"error": {"code": 429, "message": "Resource has been exhausted"}}))
    with fake.serve() as url:
        core = PerceptionCore(GeminiDetector("k", base_url=url))
        with pytest.raises(Unavailable, match="HTTP 429.*exhausted"):
            core.perceive(PerceiveRequest(observation=observation))
    monkeypatch.delenv("GEMINI_API_KEY", raising=False)
    monkeypatch.delenv("GOOGLE_API_KEY", raising=False)
    with pytest.raises(DetectorError, match="set GEMINI_API_KEY"):
        GeminiDetector.from_settings(PerceptionSettings.from_env({}))
