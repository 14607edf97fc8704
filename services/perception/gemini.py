"""Gemini Robotics-ER as perception's open-vocabulary detector, over the Gemini REST API.

One ``generateContent`` call per camera image: the image (PNG, inline) and a prompt asking for
every object on the table as JSON ``[{"box_2d": [ymin, xmin, ymax, xmax], "label": "...",
"mask": "data:image/png;base64,..."?}]`` with coordinates normalised to 0..1000 (the model's
documented convention). A box without a mask becomes a mask from depth: the pixels in the box
that stand above the table, at the depth of the nearest surface cluster.

Environment: ``GEMINI_API_KEY`` (or ``GOOGLE_API_KEY``; required), ``PIGEY_GEMINI_MODEL``
(default :data:`DEFAULT_MODEL`), ``PIGEY_GEMINI_BASE_URL`` (default the public endpoint; point
it at a proxy or a local server), ``PIGEY_GEMINI_TIMEOUT_S`` (default 30), ``PIGEY_TABLE_Z_M``.
The key travels in the ``x-goog-api-key`` header, never in a URL or a log line.
"""

from __future__ import annotations

import base64
import io
import json
import re
import urllib.error
import urllib.request
from collections.abc import Sequence
from typing import Any

import numpy as np
from pigey_protocol.messages.common import CameraFrame, Observation

from pigey.settings import PerceptionSettings

from .detector import Detector, InstanceMask
from .errors import DetectorError
from .geometry import pixel_heights

DEFAULT_MODEL = "gemini-robotics-er-2-preview"
DEFAULT_BASE_URL = "https://generativelanguage.googleapis.com"
PROMPT = (
    "Detect every distinct object on the table (not the table, not the robot). For each, give a short "
    "lower-case name a person would use, with its colour when that helps tell similar objects apart. "
    'Answer only a JSON list: [{"box_2d": [ymin, xmin, ymax, xmax], "label": <name>}], coordinates '
    "normalised to 0-1000."
)
ABOVE_TABLE_M = 0.006
SURFACE_CLUSTER_M = 0.12  # depth-derived masks keep pixels within this of the nearest surface's depth


def build_request(image_png: bytes, prompt: str = PROMPT) -> dict[str, Any]:
    """The JSON body of one ``generateContent`` call."""
    return {
        "contents": [
            {
                "parts": [
                    {"inline_data": {"mime_type": "image/png", "data": base64.b64encode(image_png).decode("ascii")}},
                    {"text": prompt},
                ]
            }
        ],
        "generationConfig": {"temperature": 0.2, "responseMimeType": "application/json"},
    }


def parse_response(body: dict[str, Any]) -> list[dict[str, Any]]:
    """The detections in a ``generateContent`` response: ``[{"box_2d", "label", "mask"?}]``.

    Tolerates the model wrapping its JSON in a Markdown fence. Raises :class:`DetectorError`
    when the response holds no candidate text or the text is not the expected JSON list.
    """
    try:
        parts = body["candidates"][0]["content"]["parts"]
        text = "".join(p.get("text", "") for p in parts)
    except (KeyError, IndexError, TypeError):
        reason = body.get("promptFeedback") or body.get("error") or "no candidates"
        raise DetectorError(f"Gemini returned no detections: {reason}") from None
    fenced = re.search(r"```(?:json)?\s*(.*?)```", text, re.S)
    try:
        items = json.loads(fenced.group(1) if fenced else text)
    except json.JSONDecodeError as exc:
        raise DetectorError(f"Gemini's answer is not JSON ({exc}): {text[:200]!r}") from None
    if not isinstance(items, list):
        raise DetectorError(f"Gemini's answer should be a JSON list of detections, got {type(items).__name__}")
    out = []
    for item in items:
        if not isinstance(item, dict) or "box_2d" not in item or "label" not in item:
            continue
        box = item["box_2d"]
        if not (isinstance(box, list) and len(box) == 4 and all(isinstance(v, int | float) for v in box)):
            continue
        out.append(
            {"box_2d": [float(v) for v in box], "label": str(item["label"]).strip().lower(), "mask": item.get("mask")}
        )
    return out


def box_pixels(box_2d: Sequence[float], width: int, height: int) -> tuple[int, int, int, int]:
    """(x0, y0, x1, y1) pixel box, exclusive ends, from a 0..1000 ``[ymin, xmin, ymax, xmax]``."""
    y0, x0, y1, x1 = (min(max(v, 0.0), 1000.0) / 1000.0 for v in box_2d)
    if y1 < y0:
        y0, y1 = y1, y0
    if x1 < x0:
        x0, x1 = x1, x0
    return (
        int(x0 * width),
        int(y0 * height),
        max(int(np.ceil(x1 * width)), int(x0 * width) + 1),
        max(int(np.ceil(y1 * height)), int(y0 * height) + 1),
    )


def mask_from_box(frame: CameraFrame, box: tuple[int, int, int, int], table_z_m: float) -> np.ndarray:
    """Pixels inside ``box`` standing above the table, at the depth of the nearest surface cluster."""
    assert frame.depth is not None
    x0, y0, x1, y1 = box
    h, w = frame.depth.shape
    mask = np.zeros((h, w), dtype=bool)
    depth = frame.depth[y0:y1, x0:x1]
    above = (depth > 0) & (pixel_heights(frame)[y0:y1, x0:x1] > table_z_m + ABOVE_TABLE_M)
    if not above.any():
        return mask
    near = np.percentile(depth[above], 10)
    mask[y0:y1, x0:x1] = above & (depth < near + SURFACE_CLUSTER_M)
    return mask


def decode_mask(data_url: str, box: tuple[int, int, int, int], shape: tuple[int, int]) -> np.ndarray | None:
    """A mask given as a PNG probability map of the box region (``data:image/png;base64,...``)."""
    from PIL import Image  # pillow: only when a response carries masks

    try:
        payload = data_url.split(",", 1)[1] if data_url.startswith("data:") else data_url
        image = Image.open(io.BytesIO(base64.b64decode(payload))).convert("L")
    except Exception:  # noqa: BLE001 - any undecodable mask falls back to the depth mask
        return None
    x0, y0, x1, y1 = box
    resized = np.asarray(image.resize((x1 - x0, y1 - y0)), dtype=np.uint8) >= 128
    mask = np.zeros(shape, dtype=bool)
    mask[y0:y1, x0:x1] = resized
    return mask


def encode_png(rgb: np.ndarray) -> bytes:
    from PIL import Image  # start-up cost: pillow only when the gemini detector runs

    buffer = io.BytesIO()
    Image.fromarray(rgb).save(buffer, format="PNG")
    return buffer.getvalue()


class GeminiDetector(Detector):
    name = "gemini"
    needs_segmentation = False

    def __init__(
        self,
        api_key: str,
        *,
        model: str = DEFAULT_MODEL,
        base_url: str = DEFAULT_BASE_URL,
        timeout_s: float = 30.0,
        table_z_m: float = 0.0,
    ) -> None:
        if not api_key:
            raise DetectorError("the gemini detector needs an API key: set GEMINI_API_KEY")
        self._api_key = api_key
        self.model = model
        self.base_url = base_url.rstrip("/")
        self.timeout_s = timeout_s
        self.table_z_m = table_z_m

    def __repr__(self) -> str:  # never print the key
        return f"GeminiDetector(model={self.model!r}, base_url={self.base_url!r})"

    @classmethod
    def from_settings(cls, settings: PerceptionSettings) -> GeminiDetector:
        return cls(
            settings.gemini_api_key or settings.google_api_key or "",
            model=settings.gemini_model,
            base_url=settings.gemini_base_url,
            timeout_s=settings.gemini_timeout_s,
            table_z_m=settings.table_z_m,
        )

    def detect(self, observation: Observation, cameras: Sequence[str]) -> list[InstanceMask]:
        out: list[InstanceMask] = []
        for camera in cameras:
            frame = observation.cameras[camera]
            items = parse_response(self._call(build_request(encode_png(frame.rgb))))
            out.extend(self.masks_for(camera, frame, items))
        return out

    def masks_for(self, camera: str, frame: CameraFrame, items: list[dict[str, Any]]) -> list[InstanceMask]:
        """Instance masks for one camera's parsed detections (see :func:`parse_response`)."""
        h, w = frame.rgb.shape[:2]
        out = []
        for item in items:
            box = box_pixels(item["box_2d"], w, h)
            mask = decode_mask(item["mask"], box, (h, w)) if item.get("mask") else None
            if mask is None:
                mask = mask_from_box(frame, box, self.table_z_m)
            if mask.any():
                out.append(InstanceMask(camera, item["label"], mask, 1.0, None))
        return out

    def _call(self, body: dict[str, Any]) -> dict[str, Any]:
        url = f"{self.base_url}/v1beta/models/{self.model}:generateContent"
        request = urllib.request.Request(
            url,
            data=json.dumps(body).encode(),
            headers={"Content-Type": "application/json", "x-goog-api-key": self._api_key},
            method="POST",
        )
        try:
            with urllib.request.urlopen(request, timeout=self.timeout_s) as response:
                return json.loads(response.read())
        except urllib.error.HTTPError as exc:
            detail = exc.read()[:300].decode(errors="replace")
            raise DetectorError(f"Gemini API answered HTTP {exc.code} for model {self.model!r}: {detail}") from None
        except (urllib.error.URLError, TimeoutError, json.JSONDecodeError) as exc:
            raise DetectorError(f"Gemini API at {self.base_url} unreachable or malformed: {exc}") from None
