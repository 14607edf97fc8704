"""Attribute vocabulary and measurement: colour names from pixels, size words from extents.

Colour is measured per pixel in HSV, which separates hue from shading: a pixel is chromatic
when saturated enough and then named by hue (orange vs brown by saturation, red vs pink by
saturation), otherwise achromatic (black by value; white vs grey decided per object by its lit
pixels, since a shaded white surface and a lit grey one overlap pixel by pixel). The object's
colour is the most frequent name among its pixels.
"""

from __future__ import annotations

import re

import numpy as np

COLOUR_NAMES = ("red", "orange", "yellow", "green", "blue", "purple", "pink", "white", "grey", "black", "brown")
COLOUR_SYNONYMS: dict[str, str] = {
    "gray": "grey",
    "violet": "purple",
    "magenta": "pink",
    "navy": "blue",
    "cyan": "blue",
    "teal": "green",
    "lime": "green",
    "golden": "yellow",
    "gold": "yellow",
    "silver": "grey",
    "tan": "brown",
    "beige": "brown",
    "crimson": "red",
    "scarlet": "red",
}
SIZE_WORDS = ("small", "medium", "large")
SIZE_SYNONYMS: dict[str, str] = {
    "tiny": "small",
    "little": "small",
    "smaller": "small",
    "smallest": "small",
    "mid": "medium",
    "big": "large",
    "bigger": "large",
    "biggest": "large",
    "larger": "large",
    "largest": "large",
    "huge": "large",
}

# hue bands in degrees [lo, hi) for saturated pixels; red wraps around 0
_HUE_BANDS = (
    ("red", 0.0, 15.0),
    ("orange", 15.0, 46.0),
    ("yellow", 46.0, 75.0),
    ("green", 75.0, 165.0),
    ("blue", 165.0, 255.0),
    ("purple", 255.0, 292.0),
    ("pink", 292.0, 345.0),
    ("red", 345.0, 360.1),
)
CHROMATIC_MIN_SATURATION = 0.15  # lit pink clips towards white: keep the threshold low
CHROMATIC_MIN_VALUE = 0.12  # darker pixels carry no reliable hue
CHROMATIC_MIN_SHARE = 0.3  # this share of saturated pixels makes the object chromatic
BROWN_MAX_SATURATION = 0.8  # orange hues less saturated than this are brown
PINK_MAX_SATURATION = 0.6  # red hues less saturated than this are pink
# grey levels relative to the table, measured over the library at several table positions:
WHITE_MIN_LEVEL = 0.92  # upper quartile: white objects >= 0.96, grey <= 0.89
BLACK_MAX_LEVEL = 0.41  # median: black objects <= 0.35 (a knife with a grey blade), grey >= 0.47
NOMINAL_TABLE_V = 0.85  # table brightness assumed when none is measured


def canonical_colour(word: str) -> str | None:
    """``"gray"`` -> ``"grey"``; ``None`` when ``word`` is not a colour."""
    word = word.lower()
    if word in COLOUR_NAMES:
        return word
    return COLOUR_SYNONYMS.get(word)


def canonical_size(word: str) -> str | None:
    word = word.lower()
    if word in SIZE_WORDS:
        return word
    return SIZE_SYNONYMS.get(word)


def words(text: str) -> list[str]:
    return re.findall(r"[a-z]+", text.lower())


def strip_attribute_words(phrase: str) -> str:
    """``"small blue bowl"`` -> ``"bowl"``: the phrase without colour and size words."""
    kept = [w for w in phrase.split() if canonical_colour(w) is None and canonical_size(w) is None]
    return " ".join(kept) or phrase


def rgb_to_hsv(rgb: np.ndarray) -> np.ndarray:
    """(N, 3) uint8 or [0, 1] float RGB -> (N, 3) HSV with hue in degrees [0, 360), S and V in [0, 1]."""
    x = rgb.astype(np.float32)
    if rgb.dtype == np.uint8:
        x /= 255.0
    v = x.max(axis=1)
    c = v - x.min(axis=1)
    s = np.where(v > 0, c / np.maximum(v, 1e-9), 0.0)
    r, g, b = x[:, 0], x[:, 1], x[:, 2]
    safe = np.maximum(c, 1e-9)
    h = np.where(
        v == r,
        ((g - b) / safe) % 6.0,
        np.where(v == g, (b - r) / safe + 2.0, (r - g) / safe + 4.0),
    )
    h = np.where(c > 0, h * 60.0, 0.0)
    return np.stack([h, s, v], axis=1)


def colour_name(rgb: np.ndarray, reference_v: np.ndarray | float | None = None) -> str | None:
    """The dominant colour name of (N, 3) RGB pixels of one object; ``None`` for no pixels.

    ``reference_v`` is the brightness (HSV value) of the bare table next to each pixel's view of
    the object (scalar or (N,)): grey levels are judged relative to it, which cancels most of the
    scene's uneven lighting. ``None``: :data:`NOMINAL_TABLE_V`.

    Chromatic names win when at least :data:`CHROMATIC_MIN_SHARE` of the pixels are saturated
    (people name a pink pair of scissors with a grey blade "pink"). Otherwise the grey level
    relative to the table decides: white when the upper quartile is about as bright as the table
    or brighter, black when the median is far darker, else grey.
    Known limit: a small part of a contrasting grey level seen large from above (a glue stick's
    white cap) can win over the body's colour.
    """
    if len(rgb) == 0:
        return None
    hsv = rgb_to_hsv(rgb.reshape(-1, 3))
    h, s, v = hsv[:, 0], hsv[:, 1], hsv[:, 2]
    chromatic = (s >= CHROMATIC_MIN_SATURATION) & (v >= CHROMATIC_MIN_VALUE)
    if chromatic.mean() >= CHROMATIC_MIN_SHARE:
        votes: dict[str, int] = {}
        for name, lo, hi in _HUE_BANDS:
            band = chromatic & (h >= lo) & (h < hi)
            if name == "orange":
                split, other = band & (s < BROWN_MAX_SATURATION), "brown"
            elif name == "red":
                split, other = band & (s < PINK_MAX_SATURATION), "pink"
            else:
                split, other = np.zeros_like(band), name
            votes[other] = votes.get(other, 0) + int(split.sum())
            votes[name] = votes.get(name, 0) + int((band & ~split).sum())
        return max(votes.items(), key=lambda kv: kv[1])[0]
    reference = np.broadcast_to(np.asarray(NOMINAL_TABLE_V if reference_v is None else reference_v), v.shape)
    grey = s < CHROMATIC_MIN_SATURATION
    levels = (v / np.maximum(reference, 0.05))[grey] if grey.any() else v / np.maximum(reference, 0.05)
    median, upper = np.percentile(levels, [50, 75])
    if upper >= WHITE_MIN_LEVEL:
        return "white"
    return "black" if median < BLACK_MAX_LEVEL else "grey"


def size_word(extents_m: tuple[float, float, float], peers: list[tuple[float, float, float]]) -> str:
    """``small``/``medium``/``large`` for an object among ``peers`` (same category, itself included).

    Sizes compare the largest footprint dimension; with one object the word is ``medium``.
    """
    mine = max(extents_m[0], extents_m[1])
    sizes = sorted(max(e[0], e[1]) for e in peers)
    if len(sizes) < 2 or sizes[-1] < 1.15 * sizes[0]:
        return "medium"
    if mine <= sizes[0] * 1.05:
        return "small"
    if mine >= sizes[-1] / 1.05:
        return "large"
    return "medium"
