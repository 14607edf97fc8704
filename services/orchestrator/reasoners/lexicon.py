"""The instruction vocabulary (``lexicon.yaml``): verbs by frame, prepositions, colours, sizes,
superlatives, sides, quantity words, fillers, texting forms and apostrophe-less contractions, and
the real words the spelling tolerance must leave alone. Loaded once and checked like
``knowledge.yaml``: a malformed section, a word in two frames or a colour synonym that is itself a
colour fails loading with the file and the offending entry.

:func:`singular` is the one plural-to-singular rule of the reasoner (parser, knowledge, grounding).
"""

from __future__ import annotations

import dataclasses
import functools
import re
from pathlib import Path
from typing import Any

import yaml

from ..errors import ReasonerError

LEXICON_FILE = Path(__file__).with_name("lexicon.yaml")
FRAMES = ("hold", "place", "stack", "unsupported")
# words whose plural and singular are the same, or that end in -s without being plural
INVARIANT = frozenset({"scissors", "glass", "shears", "ratatouille", "bus", "lens", "species", "series", "tongs"})


def singular(word: str) -> str:
    """The singular of an English noun, by rule (``bowls`` -> ``bowl``, ``knives`` -> ``knife``)."""
    word = word.lower()
    if word in INVARIANT:
        return word
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "xes", "sses")):
        return word[:-2]
    if word.endswith("ves") and len(word) > 4:
        return word[:-3] + "fe" if word.endswith("ives") else word[:-3] + "f"
    if word.endswith("s") and not word.endswith(("ss", "us")) and len(word) > 3:
        return word[:-1]
    return word


@dataclasses.dataclass(frozen=True)
class Lexicon:
    verbs: dict[str, tuple[str, ...]]  # frame -> verb phrases, longest first
    prepositions: dict[str, frozenset[str]]  # "in" | "on" | "to" -> words
    colours: dict[str, str]  # any colour word -> canonical colour
    sizes: dict[str, str]  # size word -> small | medium | large
    superlatives: dict[str, str]  # word -> min | max
    sides: dict[str, str]  # side word -> left | right | front | back | middle
    generic: frozenset[str]
    universal: frozenset[str]
    existential: frozenset[str]
    numbers: dict[str, int]
    pronouns: frozenset[str]
    mass_nouns: tuple[str, ...]
    fillers: frozenset[str]
    texting: dict[str, str]
    contractions: dict[str, str]
    known_words: frozenset[str]
    skippable: frozenset[str]
    clause_openers: frozenset[str]
    hedges: tuple[str, ...]  # longest first

    @property
    def canonical_colours(self) -> frozenset[str]:
        return frozenset(self.colours.values())

    def verb_pattern(self, *frames: str) -> str:
        """A regex alternation of the verb phrases of ``frames`` (longest first, spaces as ``\\s+``)."""
        return _verb_pattern(tuple(tuple(self.verbs[f]) for f in frames))

    def words(self) -> frozenset[str]:
        """Every single word the lexicon names (for the spelling tolerance's vocabulary)."""
        out: set[str] = set()
        for group in (
            *self.verbs.values(),
            *self.prepositions.values(),
            self.colours,
            self.sizes,
            self.superlatives,
            self.sides,
            self.generic,
            self.universal,
            self.existential,
            self.numbers,
            self.pronouns,
            self.mass_nouns,
            self.fillers,
            self.texting.values(),
            self.contractions.values(),
            self.known_words,
            self.skippable,
            self.clause_openers,
            self.hedges,
        ):
            for phrase in group:
                out.update(re.findall(r"[a-z]+", phrase))
        return frozenset(out)


class _WordLoader(yaml.SafeLoader):
    """YAML 1.1 reads bare ``on``/``off``/``yes``/``no`` as booleans; in a word list they are words. A key
    given twice in one mapping is an error (PyYAML would keep the last silently)."""

    def construct_mapping(self, node, deep=False):
        keys = [self.construct_object(k, deep=deep) for k, _ in node.value]
        twice = sorted({str(k) for k in keys if keys.count(k) > 1})
        if twice:
            raise LexiconError(f"line {node.start_mark.line + 1}: {', '.join(twice)} given twice in one mapping")
        return super().construct_mapping(node, deep=deep)


_WordLoader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}


class LexiconError(ReasonerError):
    """``lexicon.yaml`` is malformed (the message names the file and the entry)."""


def _strings(value: Any, where: str) -> list[str]:
    if not isinstance(value, list) or not all(isinstance(v, str) and v.strip() for v in value):
        raise LexiconError(f"{where}: expected a list of words, got {value!r}")
    words = [" ".join(v.lower().split()) for v in value]
    return words


def _synonyms(section: Any, where: str, allowed: tuple[str, ...] | None = None) -> dict[str, str]:
    """``canonical: [words]`` -> ``{word: canonical}`` (the canonical word maps to itself)."""
    if not isinstance(section, dict):
        raise LexiconError(f"{where}: expected a mapping of canonical word -> list of words")
    out: dict[str, str] = {}
    for canonical, words in section.items():
        if allowed is not None and canonical not in allowed:
            raise LexiconError(f"{where}: {canonical!r} is not one of {', '.join(allowed)}")
        for w in [canonical, *_strings(words, f"{where}.{canonical}")]:
            if out.get(w, canonical) != canonical:
                raise LexiconError(f"{where}: {w!r} is listed under both {out[w]!r} and {canonical!r}")
            out[w] = canonical
    return out


def _mapping(section: Any, where: str) -> dict[str, str]:
    if not isinstance(section, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in section.items()):
        raise LexiconError(f"{where}: expected a mapping of word -> replacement")
    return {k.lower(): v.lower() for k, v in section.items()}


@functools.lru_cache(maxsize=64)
def _verb_pattern(groups: tuple[tuple[str, ...], ...]) -> str:
    phrases = sorted({v for group in groups for v in group}, key=lambda v: (-len(v), v))
    return "(?:" + "|".join(r"\s+".join(map(re.escape, v.split())) for v in phrases) + ")"


@functools.lru_cache(maxsize=4)
def load(path: str | None = None) -> Lexicon:
    """The lexicon, checked. Raises :class:`LexiconError` naming the file and entry that is wrong."""
    where = str(path or LEXICON_FILE.name)
    data = yaml.load(Path(path or LEXICON_FILE).read_text(), Loader=_WordLoader)  # noqa: S506 (a SafeLoader)
    if not isinstance(data, dict):
        raise LexiconError(f"{where}: expected a mapping of sections")
    verbs_section = data.get("verbs")
    if not isinstance(verbs_section, dict) or set(verbs_section) != set(FRAMES):
        raise LexiconError(f"{where}: `verbs:` needs exactly the frames {', '.join(FRAMES)}")
    verbs = {
        f: tuple(sorted(_strings(verbs_section[f], f"{where}.verbs.{f}"), key=lambda v: (-len(v), v))) for f in FRAMES
    }
    seen: dict[str, str] = {}
    for frame, phrases in verbs.items():
        for v in phrases:
            if v in seen:
                raise LexiconError(f"{where}: verb {v!r} is in both frames {seen[v]!r} and {frame!r}")
            seen[v] = frame
    preps = data.get("prepositions")
    if not isinstance(preps, dict) or set(preps) != {"in", "on", "to"}:
        raise LexiconError(f"{where}: `prepositions:` needs exactly in, on, to")
    numbers = data.get("numbers")
    if not isinstance(numbers, dict) or not all(isinstance(v, int) and v > 0 for v in numbers.values()):
        raise LexiconError(f"{where}: `numbers:` maps number words to positive whole numbers")
    superlatives = _synonyms(data.get("superlatives"), f"{where}.superlatives", ("min", "max"))
    superlatives = {w: c for w, c in superlatives.items() if w not in ("min", "max")}
    lexicon = Lexicon(
        verbs=verbs,
        prepositions={k: frozenset(_strings(v, f"{where}.prepositions.{k}")) for k, v in preps.items()},
        colours=_synonyms(data.get("colours"), f"{where}.colours"),
        sizes=_synonyms(data.get("sizes"), f"{where}.sizes", ("small", "medium", "large")),
        superlatives=superlatives,
        sides=_synonyms(data.get("sides"), f"{where}.sides", ("left", "right", "front", "back", "middle")),
        generic=frozenset(_strings(data.get("generic"), f"{where}.generic")),
        universal=frozenset(_strings(data.get("universal"), f"{where}.universal")),
        existential=frozenset(_strings(data.get("existential"), f"{where}.existential")),
        numbers={str(k): int(v) for k, v in numbers.items()},
        pronouns=frozenset(_strings(data.get("pronouns"), f"{where}.pronouns")),
        mass_nouns=tuple(_strings(data.get("mass_nouns"), f"{where}.mass_nouns")),
        fillers=frozenset(_strings(data.get("fillers"), f"{where}.fillers")),
        texting=_mapping(data.get("texting"), f"{where}.texting"),
        contractions=_mapping(data.get("contractions"), f"{where}.contractions"),
        known_words=frozenset(_strings(data.get("known_words"), f"{where}.known_words")),
        skippable=frozenset(_strings(data.get("skippable"), f"{where}.skippable")),
        clause_openers=frozenset(_strings(data.get("clause_openers"), f"{where}.clause_openers")),
        hedges=tuple(sorted(set(_strings(data.get("hedges"), f"{where}.hedges")), key=lambda h: (-len(h), h))),
    )
    clash = sorted(set(lexicon.texting) & set(lexicon.contractions))
    if clash:
        raise LexiconError(f"{where}: {', '.join(clash)} listed under both `texting:` and `contractions:`")
    return lexicon
