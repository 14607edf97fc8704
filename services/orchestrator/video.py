"""H.264 video in fragmented MP4, written so that a crash leaves a file players and browsers open.

:class:`Mp4Writer` encodes RGB frames with PyAV's bundled libx264 (``yuv420p``, constant frame
rate) into an MP4 whose ``moov`` comes first and empty (``movflags=frag_keyframe+empty_moov``):
every keyframe starts a new self-contained fragment, and each packet is flushed to the file as it
is muxed (``flush_packets``). A process killed mid-episode leaves every fragment before the last
keyframe decodable; :data:`KEYFRAME_EVERY_S` bounds what is lost. :meth:`Mp4Writer.close` writes the
trailer (fragment index), after which the duration is known to every player.

Frames must all have one size (the first frame's; odd sizes are padded to even, which yuv420p
needs): callers resize. Not thread-safe; :class:`~services.orchestrator.trace.TraceWriter` holds
its lock around every call.
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import numpy as np

from .errors import OrchestratorError

KEYFRAME_EVERY_S = 1.0  # a fragment per second of video: at most this much is lost when the writer dies
CRF = 23  # x264 constant quality (lower is better; 23 is x264's default)
PRESET = "veryfast"  # encode cost ~1-3 ms per 640x240 frame on one core
MOVFLAGS = "frag_keyframe+empty_moov+default_base_moof"


class Mp4Writer:
    """Append RGB frames (``(H, W, 3)`` uint8) to an H.264 MP4 at ``fps`` frames per second."""

    def __init__(self, path: Path | str, fps: float) -> None:
        try:
            import av  # start-up cost: FFmpeg loads only when an episode writes video
        except ImportError as exc:
            raise OrchestratorError(f"writing the trace video needs PyAV (`pip install av`): {exc}") from None
        self.path = Path(path)
        self.fps = fps
        self._av = av
        self._container = av.open(
            str(self.path), mode="w", format="mp4", options={"movflags": MOVFLAGS, "flush_packets": "1"}
        )
        self._stream = None
        self._size: tuple[int, int] | None = None  # (width, height) of the encoded frames, even
        self.frames = 0

    @property
    def size(self) -> tuple[int, int] | None:
        """(width, height) of the video once the first frame fixed it."""
        return self._size

    def write(self, rgb: np.ndarray, repeat: int = 1) -> None:
        """Encode ``rgb`` ``repeat`` times (a still held for ``repeat / fps`` s). The first frame fixes the size."""
        if self._container is None:
            raise OrchestratorError(f"{self.path} is closed")
        if self._stream is None:
            self._open_stream(rgb.shape[1], rgb.shape[0])
        assert self._size is not None and self._stream is not None
        w, h = self._size
        if rgb.shape[1] > w or rgb.shape[0] > h:
            raise OrchestratorError(f"frame {rgb.shape[1]}x{rgb.shape[0]} is larger than the video's {w}x{h}")
        if rgb.shape[:2] != (h, w):  # pad (odd sizes, or a smaller frame) with black at the right and bottom
            padded = np.zeros((h, w, 3), np.uint8)
            padded[: rgb.shape[0], : rgb.shape[1]] = rgb
            rgb = padded
        frame = self._av.VideoFrame.from_ndarray(np.ascontiguousarray(rgb, dtype=np.uint8), format="rgb24")
        for _ in range(repeat):
            frame.pts = self.frames
            for packet in self._stream.encode(frame):
                self._container.mux(packet)
            self.frames += 1

    def close(self) -> None:
        """Flush the encoder and write the trailer. Idempotent."""
        if self._container is None:
            return
        try:
            if self._stream is not None:
                for packet in self._stream.encode(None):
                    self._container.mux(packet)
        finally:
            self._container.close()
            self._container = None

    def _open_stream(self, width: int, height: int) -> None:
        w, h = width + width % 2, height + height % 2
        rate = Fraction(self.fps).limit_denominator(1001)
        stream = self._container.add_stream("libx264", rate=rate)
        stream.width, stream.height = w, h
        stream.pix_fmt = "yuv420p"
        stream.time_base = 1 / rate
        keyint = max(1, round(self.fps * KEYFRAME_EVERY_S))
        stream.codec_context.gop_size = keyint
        stream.options = {
            "preset": PRESET,
            "crf": str(CRF),
            "x264-params": f"keyint={keyint}:min-keyint={keyint}:scenecut=0",
        }
        self._stream, self._size = stream, (w, h)
