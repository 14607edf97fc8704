"""Object knowledge (``knowledge.yaml``): kinds, synonyms, categories, properties, and the rules
that map words of an instruction onto knowledge predicates.

A perception label ("small blue bowl", "toy figure", "cleaner bottle") names a kind by its
longest known noun phrase at its end; the kind's entry says what a person knows about it. The
phrase rules turn a descriptive clause ("something you would put in ratatouille") into predicates
("cooking_ingredient") by keywords, so new wordings with the same keywords work too.
"""

from __future__ import annotations

import dataclasses
import functools
import re
from pathlib import Path
from typing import Any

import yaml

KNOWLEDGE_FILE = Path(__file__).with_name("knowledge.yaml")
STRONG = 0.5  # a property at least this strong makes an object a member
FOOTPRINTS = ("box", "round")


@dataclasses.dataclass(frozen=True)
class Kind:
    name: str
    synonyms: tuple[str, ...]
    categories: tuple[str, ...]
    properties: dict[str, float]
    receptacle: str | None  # "in", "on" or None
    cover: bool
    capacity: int
    graspable: bool
    size_class: str
    footprint: str = "box"  # "round" (seen from above: a disc or ellipse) or "box"

    def has(self, predicate: str) -> float:
        return self.properties.get(predicate, 0.0)


@dataclasses.dataclass(frozen=True)
class PhraseRule:
    words: tuple[tuple[str, ...], ...]  # alternatives; each needs all its words
    predicates: tuple[str, ...]


@dataclasses.dataclass(frozen=True)
class Knowledge:
    kinds: dict[str, Kind]
    rules: tuple[PhraseRule, ...]
    nouns: dict[tuple[str, ...], str]  # noun phrase (words, singular) -> kind name
    categories: dict[str, set[str]]  # category noun -> kind names

    def kind_of(self, label: str) -> Kind | None:
        """The kind a label names: its longest known noun phrase at the end (``small blue bowl`` -> bowl)."""
        ws = [singular(w) for w in re.findall(r"[a-z]+", label.lower())]
        for n in range(min(3, len(ws)), 0, -1):
            name = self.nouns.get(tuple(ws[-n:]))
            if name is not None:
                return self.kinds[name]
        # a trailing index or side word ("bowl 2", "cup left")
        ws = [w for w in ws if w not in {"left", "right", "front", "back"}]
        for n in range(min(3, len(ws)), 0, -1):
            name = self.nouns.get(tuple(ws[-n:]))
            if name is not None:
                return self.kinds[name]
        return None

    def noun(self, phrase_words: list[str]) -> str | None:
        """The kind a noun phrase names (its longest known ending), or None."""
        ws = [singular(w) for w in phrase_words]
        for n in range(min(3, len(ws)), 0, -1):
            name = self.nouns.get(tuple(ws[-n:]))
            if name is not None:
                return name
        return None

    def category_members(self, word: str) -> set[str] | None:
        return self.categories.get(singular(word))

    def predicates_for(self, text: str) -> tuple[str, ...]:
        """Knowledge predicates a descriptive clause asks for, by the phrase rules."""
        ws = {singular(w) for w in re.findall(r"[a-z]+", text.lower())} | set(re.findall(r"[a-z]+", text.lower()))
        found: list[str] = []
        for rule in self.rules:
            if any(all(w in ws for w in alt) for alt in rule.words):
                found.extend(p for p in rule.predicates if p not in found)
        return tuple(found)


def singular(word: str) -> str:
    word = word.lower()
    if word in {"scissors", "glass", "shears", "ratatouille", "bus", "lens"}:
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


def _words(text: str) -> tuple[str, ...]:
    return tuple(singular(w) for w in re.findall(r"[a-z]+", text.lower()))


@functools.lru_cache(maxsize=4)
def load(path: str | None = None) -> Knowledge:
    data: dict[str, Any] = yaml.safe_load(Path(path or KNOWLEDGE_FILE).read_text())
    kinds: dict[str, Kind] = {}
    nouns: dict[tuple[str, ...], str] = {}
    categories: dict[str, set[str]] = {}
    for name, entry in data["kinds"].items():
        kind = Kind(
            name=name,
            synonyms=tuple(entry.get("synonyms", ())),
            categories=tuple(entry.get("categories", ())),
            properties={k: float(v) for k, v in (entry.get("properties") or {}).items()},
            receptacle=entry.get("receptacle"),
            cover=bool(entry.get("cover", False)),
            capacity=int(entry.get("capacity", 0)),
            graspable=bool(entry.get("graspable", True)),
            size_class=entry.get("size_class", "medium"),
            footprint=entry.get("footprint", "box"),
        )
        if kind.footprint not in FOOTPRINTS:
            raise ValueError(f"knowledge kind {name!r}: footprint {kind.footprint!r}; known: {', '.join(FOOTPRINTS)}")
        kinds[name] = kind
        for phrase in (name, *kind.synonyms):
            nouns.setdefault(_words(phrase), name)
        for cat in kind.categories:
            categories.setdefault(" ".join(_words(cat)), set()).add(name)
    # a kind's own name wins over another kind's synonym (a "dish" listed twice goes to the first)
    for name in kinds:
        nouns[_words(name)] = name
    rules = tuple(
        PhraseRule(tuple(tuple(singular(w) for w in alt) for alt in r["words"]), tuple(r["predicates"]))
        for r in data["phrases"]
    )
    return Knowledge(kinds, rules, nouns, categories)
