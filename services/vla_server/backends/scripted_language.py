"""What the scripted policy understands of an instruction: a few verb patterns and label words.

It knows only the words of the segment labels in view (``blue bowl``, ``doll``), a handful of
verbs and spatial words. No world knowledge: "something you would put in ratatouille" names
no label word, so nothing is recognised and the policy does nothing useful (it holds still), as a
VLA without that concept would; it succeeds on such prompts only when a recognised word happens
to name the right object.

Understood (after lower-casing and dropping punctuation and politeness):

* ``pick up / pick / grab / grasp / take / lift / get the X``   -> pick X
* ``put / place / move / drop / set / stack / transfer the X in / into / inside / on / onto the Y``
  and ``pick up the X and put it in / on the Y`` -> put X in/on Y
* ``push / slide / shove the X to the left / right / forward / back``   -> push X that way
* ``open / release the gripper``, ``let go``   -> open the gripper
* anything else: the labels its words name. Those after "in"/"on" are destinations, the others
  things to move: a thing and a destination -> put it there; two things and a put-like first
  word -> put the first on the second; a thing -> pick it; nothing to move -> hold still.
"""

from __future__ import annotations

import dataclasses
import re
from typing import Literal

Action = Literal["pick", "put", "push", "open", "hold"]
Direction = Literal["left", "right", "forward", "back"]

_POLITE = re.compile(r"^(?:please |can you |could you |would you |now |then |robot,? )+")
_ARTICLES = {"the", "a", "an", "this", "that", "my", "your", "some", "of", "to", "and", "it", "one"}
_OPEN = re.compile(r"^(?:open|release)(?: the| your)? gripper\b|^let go\b|^release\b|^drop it\b")
_PUT = re.compile(
    r"^(?:put|place|move|drop|set|stack|transfer|lay)\s+(?P<x>.+?)\s+"
    r"(?P<rel>into|inside of|inside|in|onto|on top of|on|over|to)\s+(?P<y>.+)$"
)
_PICK = re.compile(r"^(?:pick up|pick|grab|grasp|take|lift up|lift|get|hold)\s+(?:up\s+)?(?P<x>.+)$")
_PICK_AND_PUT = re.compile(
    r"^(?:pick up|pick|grab|grasp|take|lift up|lift|get)\s+(?P<x>.+?)\s+(?:and\s+|then\s+)+"
    r"(?:put|place|move|drop|set|stack|transfer|lay)\s+(?:it\s+|them\s+)?"
    r"(?P<rel>into|inside of|inside|in|onto|on top of|on|over|to)\s+(?P<y>.+)$"
)
_PUSH = re.compile(
    r"^(?:push|slide|shove|nudge|move)\s+(?P<x>.+?)\s+(?:to(?:wards)?\s+)?(?:the\s+)?"
    r"(?P<dir>left|right|forward|forwards|back|backward|backwards|away|closer)\b.*$"
)
_DESTINATIONS = {"in": "in", "into": "in", "inside": "in", "on": "on", "onto": "on"}
_PUT_VERBS = {"put", "place", "move", "drop", "set", "stack", "transfer", "lay"}
_DIRECTIONS: dict[str, Direction] = {
    "left": "left",
    "right": "right",
    "forward": "forward",
    "forwards": "forward",
    "away": "forward",
    "back": "back",
    "backward": "back",
    "backwards": "back",
    "closer": "back",
}


@dataclasses.dataclass(frozen=True)
class Intent:
    """What to do: ``action`` on segment ``obj`` (and ``target``), ``relation`` in/on, push ``direction``."""

    action: Action
    obj: int | None = None
    target: int | None = None
    relation: Literal["in", "on"] | None = None
    direction: Direction | None = None


def words(text: str) -> list[str]:
    return re.findall(r"[a-z0-9]+", text.lower())


def _stem(word: str) -> str:
    if len(word) > 3 and word.endswith("es") and word[:-2].endswith(("sh", "ch", "x", "s")):
        return word[:-2]
    if len(word) > 3 and word.endswith("s") and not word.endswith("ss"):
        return word[:-1]
    return word


def match_label(phrase: str, labels: dict[int, str]) -> int | None:
    """The segment whose label the phrase names best, or None when no label word occurs in it.

    Score: 2 for the label's last word (its noun), 1 for each other label word; ties go to the
    label with fewer words that are not in the phrase (``bowl`` -> ``bowl`` over ``blue bowl``).
    """
    said = {_stem(w) for w in words(phrase)} - _ARTICLES
    best: tuple[int, int, int] | None = None
    chosen = None
    for segment_id, label in sorted(labels.items()):
        label_words = [_stem(w) for w in words(label)]
        if not label_words:
            continue
        score = sum((2 if i == len(label_words) - 1 else 1) for i, w in enumerate(label_words) if w in said)
        if score == 0:
            continue
        key = (score, -sum(1 for w in label_words if w not in said), -segment_id)
        if best is None or key > best:
            best, chosen = key, segment_id
    return chosen


def mentioned(text: str, labels: dict[int, str]) -> list[tuple[int, str | None]]:
    """(segment, preposition) for each label noun in ``text``, in order of appearance.

    ``preposition`` is ``in`` / ``on`` when one of the three words before the noun says so
    ("... on the blue plate": a destination), else None.
    """
    tokens = [_stem(w) for w in words(text)]
    found: dict[int, tuple[int, int, str | None]] = {}  # position -> (-score, segment, preposition)
    for segment_id, label in labels.items():
        label_words = [_stem(w) for w in words(label)]
        positions = [i for i, t in enumerate(tokens) if label_words and t == label_words[-1]]
        if not positions:
            continue
        at = positions[0]
        before = tokens[max(0, at - 3) : at]
        preposition = next((_DESTINATIONS[t] for t in reversed(before) if t in _DESTINATIONS), None)
        # Labels sharing a noun ("blue bowl", "large bowl") compete: the one whose words precede it wins.
        candidate = (-sum(1 for w in label_words[:-1] if w in before), segment_id, preposition)
        if at not in found or candidate < found[at]:
            found[at] = candidate
    return [(segment_id, preposition) for _, (_, segment_id, preposition) in sorted(found.items())]


def parse(prompt: str, labels: dict[int, str]) -> Intent:
    """The intent of ``prompt`` over the segments ``labels`` (id -> label). Never raises."""
    text = " ".join(words(prompt))
    text = _POLITE.sub("", text)
    if _OPEN.match(text):
        return Intent("open")
    m = _PUSH.match(text)
    if m:
        obj = match_label(m["x"], labels)
        if obj is not None:
            return Intent("push", obj=obj, direction=_DIRECTIONS[m["dir"]])
    m = _PUT.match(text) or _PICK_AND_PUT.match(text)
    if m:
        obj, target = match_label(m["x"], labels), match_label(m["y"], labels)
        if obj is not None and target is not None and obj != target:
            relation = "in" if m["rel"] in ("in", "into", "inside", "inside of") else "on"
            return Intent("put", obj=obj, target=target, relation=relation)
    m = _PICK.match(text)
    if m:
        obj = match_label(m["x"], labels)
        if obj is not None:
            return Intent("pick", obj=obj)
    # Best guess from recognised words: things named after "in"/"on" are destinations, the others
    # things to move. A destination alone gives nothing to move: hold still.
    named = mentioned(text, labels)
    movers = [segment for segment, preposition in named if preposition is None]
    destinations = [(segment, preposition) for segment, preposition in named if preposition is not None]
    first_word = text.split(" ", 1)[0] if text else ""
    if movers and destinations and destinations[0][0] != movers[0]:
        return Intent("put", obj=movers[0], target=destinations[0][0], relation=destinations[0][1])  # type: ignore[arg-type]
    if len(movers) >= 2 and first_word in _PUT_VERBS:
        return Intent("put", obj=movers[0], target=movers[1], relation="on")
    if movers:
        return Intent("pick", obj=movers[0])
    return Intent("hold")
