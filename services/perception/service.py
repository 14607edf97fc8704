"""Factory the runtime calls to build the perception core.

Settings (:class:`pigey.settings.PerceptionSettings`): ``PIGEY_DETECTOR`` (``sim`` default, or ``gemini``;
entry-point group ``pigey.detectors``),
``PIGEY_SIM_DETECTOR_NAMING`` (``scene`` default: the scene's labels; ``category``: the category
only, perception then tells duplicates apart itself), ``PIGEY_PERCEPTION_LABEL_NOISE`` (synonym
drift rate in [0, 1], default 0 = off) with ``PIGEY_PERCEPTION_NOISE_SEED`` (default 0), and
``PIGEY_TABLE_Z_M`` (the table plane's height in the base frame, default 0).
"""

from __future__ import annotations

from pigey_protocol.messages.common import Observation
from pigey_protocol.messages.robot_bridge import ObserveRequest
from pigey_protocol.services import robot_bridge

from pigey.errors import ConfigError
from pigey.runtime.registry import ServiceContext
from pigey.settings import PerceptionSettings

from .core import PerceptionCore
from .detector import Detector, build_detector
from .errors import PerceptionError
from .noise import SynonymDrift


def detector_from_settings(settings: PerceptionSettings) -> Detector:
    try:
        detector = build_detector(settings.detector, settings)
        if settings.label_noise > 0:
            detector = SynonymDrift(detector, settings.label_noise, settings.noise_seed)
    except (PerceptionError, ValueError) as exc:
        raise ConfigError(f"perception: {exc}") from None
    return detector


def build(context: ServiceContext) -> PerceptionCore:
    robot = context.connections.client(robot_bridge.SPEC)

    def observe(request: ObserveRequest) -> Observation:
        return robot.call(robot_bridge.OBSERVE, request)

    settings = context.settings.perception
    return PerceptionCore(detector_from_settings(settings), observe, table_z_m=settings.table_z_m)
