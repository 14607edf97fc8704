"""Object knowledge (``knowledge.yaml``): kinds, synonyms, categories, properties, and the rules
that map words of an instruction onto knowledge predicates.

A perception label ("small blue bowl", "toy figure", "cleaner bottle") names a kind by its
longest known noun phrase at its end; the kind's entry says what a person knows about it. The
phrase rules turn a descriptive clause ("something you would put in ratatouille") into predicates
("cooking_ingredient") by keywords, so new wordings with the same keywords work too. For a clause
no rule covers, :meth:`Knowledge.predicates_by_meaning` is the optional embedding fallback: it
compares the clause with each predicate's description (``predicates:``), never with object labels.
"""

from __future__ import annotations

import dataclasses
import functools
import re
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from pigey.settings import offline_knowledge

from .embedding import Embedder
from .embedding import embedder as process_embedder
from .goal import OPERATE_VERBS
from .lexicon import singular

KNOWLEDGE_FILE = Path(__file__).with_name("knowledge.yaml")
DOMAINS = {"tabletop": KNOWLEDGE_FILE, "libero": Path(__file__).with_name("knowledge_libero.yaml")}
STRONG = 0.5  # a property at least this strong makes an object a member
FOOTPRINTS = ("box", "round")
# The embedding fallback answers only when the clause is this close (cosine) to the best
# predicate's description and this much closer to it than to the best description of a predicate
# with other members. Measured with minilm on the clauses of tests/test_knowledge_embeddings.py:
# the 18 held-out paraphrases score 0.47-0.73 on their predicate, margins 0.057-0.36; the 13
# off-topic ones ("the capital of France", "xyzzy plugh") at most 0.426 (margin 0.012), and at
# most 0.417 among those whose margin passes.
MEANING_THRESHOLD = 0.45
MEANING_MARGIN = 0.05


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
    operations: tuple[str, ...] = ()  # skills it affords besides pick and place ("open", "turn on"; goal.Operate)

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
    descriptions: dict[str, str] = dataclasses.field(default_factory=dict)  # predicate -> plain words
    # embedder -> (predicate names, their description vectors (n, dim)); filled on first use
    _meaning_vectors: dict[Any, tuple[tuple[str, ...], np.ndarray]] = dataclasses.field(
        default_factory=dict, compare=False, repr=False
    )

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
        span = self.noun_span(phrase_words)
        return span[0] if span else None

    def noun_span(self, phrase_words: list[str]) -> tuple[str, int] | None:
        """The kind a noun phrase's longest known ending names, and how many words that ending is."""
        ws = [singular(w) for w in phrase_words]
        for n in range(min(3, len(ws)), 0, -1):
            name = self.nouns.get(tuple(ws[-n:]))
            if name is not None:
                return name, n
        return None

    def category_members(self, word: str) -> set[str] | None:
        return self.categories.get(singular(word))

    def predicates_for(self, text: str) -> tuple[str, ...]:
        """Knowledge predicates a descriptive clause asks for, by the phrase rules, in the order their
        words occur ("for cutting vegetables": cutting, then cooking_ingredient). Words match in their
        plain, singular and -ing-less forms (cutting -> cut, wrapping -> wrap)."""
        raw = re.findall(r"[a-z]+", text.lower())
        position: dict[str, int] = {}
        for i, w in enumerate(raw):
            for form in (w, singular(w), *_stems(w)):
                position.setdefault(form, i)
        found: list[tuple[int, str]] = []
        for rule in self.rules:
            hits = [max(position[w] for w in alt) for alt in rule.words if all(w in position for w in alt)]
            if hits:
                found.extend((min(hits), p) for p in rule.predicates)
        ordered: list[str] = []
        for _, p in sorted(found, key=lambda item: item[0]):
            if p not in ordered:
                ordered.append(p)
        return tuple(ordered)

    def members(self, predicate: str) -> frozenset[str]:
        """The kinds that have ``predicate`` at least :data:`STRONG`ly."""
        return frozenset(name for name, kind in self.kinds.items() if kind.has(predicate) >= STRONG)

    def predicates_by_meaning(self, clause: str, embedder: Embedder | None = None) -> tuple[str, ...]:
        """The one predicate a descriptive clause means, by sentence embedding; ``()`` when unsure.

        The fallback for a clause :meth:`predicates_for` finds nothing in ("something to stick the
        pieces of a shattered mug back" -> ``("repair",)``). The clause is compared with each
        predicate's *description*, so it picks object knowledge and the knowledge strengths rank
        the objects (glue before tape before a cup that merely resembles "mug"). The answer is the
        best predicate when its similarity is at least :data:`MEANING_THRESHOLD` and beats by
        :data:`MEANING_MARGIN` the best predicate that would select other objects (a near-synonym
        with the same members, adhesive for repair, is no rival). ``()`` when the embedder knows
        no meanings (``PIGEY_EMBEDDINGS=none``, or ``auto`` without sentence-transformers).

        ``embedder`` defaults to the process's (:func:`.embedding.embedder`).
        """
        if not re.search(r"[a-z]", clause.lower()) or not self.descriptions:
            return ()
        if embedder is None:
            embedder = process_embedder()
        names, table = self._description_vectors(embedder)
        if table.shape[1] == 0:
            return ()
        text = " ".join(clause.split())
        if not re.match(r"(?:something|anything)\b", text.lower()):
            text = f"something {text}"  # the descriptions are noun phrases too ("something to ...")
        sims = table @ embedder.embed([text])[0]  # (n,) cosines
        order = np.argsort(-sims, kind="stable")
        best = names[order[0]]
        best_members = self.members(best)
        rival = next((float(sims[i]) for i in order[1:] if self.members(names[i]) != best_members), -1.0)
        if sims[order[0]] >= MEANING_THRESHOLD and sims[order[0]] - rival >= MEANING_MARGIN:
            return (best,)
        return ()

    def _description_vectors(self, embedder: Embedder) -> tuple[tuple[str, ...], np.ndarray]:
        cached = self._meaning_vectors.get(embedder)
        if cached is None:
            names = tuple(self.descriptions)
            cached = (names, embedder.embed([self.descriptions[n] for n in names]))  # (n, dim)
            self._meaning_vectors[embedder] = cached
        return cached


def _stems(word: str) -> tuple[str, ...]:
    """-ing and -ed forms back to the verb: cutting -> cut, wrapping -> wrap, glued -> glue."""
    for suffix in ("ing", "ed"):
        if word.endswith(suffix) and len(word) > len(suffix) + 2:
            base = word[: -len(suffix)]
            forms = [base, base + "e"]
            if len(base) > 2 and base[-1] == base[-2]:
                forms.append(base[:-1])
            return tuple(forms)
    return ()


def _words(text: str) -> tuple[str, ...]:
    return tuple(singular(w) for w in re.findall(r"[a-z]+", text.lower()))


def domain_files(setting: str) -> tuple[str, ...]:
    """The knowledge files a ``PIGEY_OFFLINE_KNOWLEDGE`` value names: built-in domains
    (:data:`DOMAINS`) or YAML paths, comma-separated."""
    files = []
    for item in (part.strip() for part in setting.split(",")):
        if not item:
            continue
        if item in DOMAINS:
            files.append(str(DOMAINS[item]))
        elif item.endswith((".yaml", ".yml")) and Path(item).is_file():
            files.append(item)
        else:
            raise ValueError(
                f"PIGEY_OFFLINE_KNOWLEDGE: unknown knowledge {item!r}; use {', '.join(DOMAINS)} or a YAML file"
            )
    return tuple(files) or (str(KNOWLEDGE_FILE),)


def load(path: str | None = None) -> Knowledge:
    """The knowledge in ``path``, or (None) in the domains ``PIGEY_OFFLINE_KNOWLEDGE`` names (default
    ``tabletop``: our simulator's objects; ``tabletop,libero`` adds LIBERO-PRO's)."""
    if path is not None:
        return _load((path,))
    return _load(domain_files(offline_knowledge()))


@functools.lru_cache(maxsize=8)
def _load(paths: tuple[str, ...]) -> Knowledge:
    data: dict[str, Any] = {"kinds": {}, "phrases": [], "predicates": None}
    for file in paths:
        part = yaml.safe_load(Path(file).read_text()) or {}
        twice = sorted(set(part.get("kinds") or {}) & set(data["kinds"]))
        if twice:
            raise ValueError(f"{file}: knowledge kind {twice[0]!r} is already defined by an earlier knowledge file")
        data["kinds"].update(part.get("kinds") or {})
        data["phrases"].extend(part.get("phrases") or [])
        if isinstance(part.get("predicates"), dict):  # a file without the section leaves it to the others
            data["predicates"] = {**(data["predicates"] or {}), **part["predicates"]}
    path = ", ".join(paths)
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
            operations=tuple(entry.get("operations", ())),
        )
        unknown = [op for op in kind.operations if op not in OPERATE_VERBS]
        if unknown:
            raise ValueError(f"knowledge kind {name!r}: operation {unknown[0]!r}; known: {', '.join(OPERATE_VERBS)}")
        if kind.receptacle not in (None, "in", "on"):
            raise ValueError(f'knowledge kind {name!r}: receptacle {kind.receptacle!r}; known: in, on (quote "on")')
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
    return Knowledge(kinds, rules, nouns, categories, _descriptions(data.get("predicates"), kinds, path))


def _descriptions(section: Any, kinds: dict[str, Kind], path: str | None) -> dict[str, str]:
    """The ``predicates:`` section, checked: a non-empty description for each predicate a kind uses."""
    where = path or KNOWLEDGE_FILE.name
    if not isinstance(section, dict):
        raise ValueError(f"{where}: needs a `predicates:` mapping (predicate: description of it in plain words)")
    used: dict[str, str] = {}  # predicate -> first kind that has it
    for name, kind in kinds.items():
        for predicate in kind.properties:
            used.setdefault(predicate, name)
    missing = [p for p in used if not (isinstance(section.get(p), str) and section[p].strip())]
    if missing:
        listed = ", ".join(f"{p} (used by {used[p]})" for p in missing)
        raise ValueError(f"{where}: `predicates:` has no description for {listed}; add `<predicate>: <plain words>`")
    unused = [p for p in section if p not in used]
    if unused:
        raise ValueError(f"{where}: `predicates:` describes {', '.join(map(str, unused))}, which no kind has (a typo?)")
    return {p: " ".join(section[p].split()) for p in used}
