"""The reader's first layer: the words as typed, token by token, against a closed vocabulary
(``lexicon.yaml`` and ``knowledge.yaml``).

1. texting forms and common slips of function words ("u", "pls", "da", "teh", "2 me", "4 me") and
   contractions written without an apostrophe ("dont", "theres", "thats"; "its" by the word after it);
2. spelling tolerance: a word no dictionary knows ("bananna", "scisors", "baskit", "dolll") is read as
   the one vocabulary word within a small edit distance (optimal string alignment: 1 edit for words of
   up to 5 letters, 2 beyond), when exactly one is nearest. A real word is never corrected: the system
   dictionary (``/usr/share/dict/words``, Debian's wamerican, when installed) and the lexicon's
   ``known_words`` keep "jug" a jug, so it is refused as an unknown object instead of read as "mug".
   :func:`suggest` gives the "did you mean" of a refusal.

:func:`typed_words` is the layer's entry: the text with each token read, and the corrections made (typed
word -> word read), which the reader notes for the trace.
"""

from __future__ import annotations

import functools
import re
from pathlib import Path

from rapidfuzz import process
from rapidfuzz.distance import OSA

from . import lexicon
from .knowledge import load as load_knowledge

DICTIONARY_FILE = Path("/usr/share/dict/words")
# grammar words worth correcting towards, beside the lexicon's and the object knowledge's
_GRAMMAR_WORDS = (
    "empty full except then first after before otherwise unless behind front next beside there table other every "
    "each where which again already basket inside outside everything something anything nothing between left right "
    "bottom middle smallest biggest largest please thanks could would should pick place from with over under top "
    "side move stack hand give grab"
).split()
_ITS_IS = frozenset(
    "empty full in on inside under underneath beneath there not hidden covered already a an the gone out done ok okay "
    "still fallen over behind next".split()
)


@functools.lru_cache(maxsize=1)
def _dictionary() -> frozenset[str]:
    try:
        text = DICTIONARY_FILE.read_text(errors="ignore")
    except OSError:
        return frozenset()
    return frozenset(w.lower() for w in text.split() if "'" not in w)


@functools.lru_cache(maxsize=1)
def _vocabulary() -> tuple[frozenset[str], tuple[str, ...]]:
    """(every word known as a word, the words a misspelling may be read as)."""
    lex = lexicon.load()
    k = load_knowledge()
    objects: set[str] = set()
    for kind in k.kinds.values():
        for phrase in (kind.name, *kind.synonyms, *kind.categories):
            objects.update(re.findall(r"[a-z]+", phrase))
    for rule in k.rules:
        for alt in rule.words:
            objects.update(alt)
    targets = set(objects) | set(_GRAMMAR_WORDS)
    for frame in ("hold", "place", "stack"):
        for phrase in lex.verbs[frame]:
            targets.update(re.findall(r"[a-z]+", phrase))
    for group in (lex.colours, lex.sizes, lex.superlatives, lex.sides, lex.generic, lex.universal):
        targets.update(w for w in group if " " not in w)
    for words in lex.prepositions.values():
        targets.update(words)
    plurals = {lexicon_plural(t) for t in objects}
    targets |= plurals
    targets = {t for t in targets if len(t) >= 3}
    known = _dictionary() | lex.words() | targets | set(lex.texting) | set(lex.contractions)
    return frozenset(known), tuple(sorted(targets))


@functools.lru_cache(maxsize=1)
def attribute_words() -> frozenset[str]:
    """The colour and size words of the lexicon (what "the blck cup" may mean before a kind)."""
    lex = lexicon.load()
    return frozenset(w for kind in ("colours", "sizes") for w in getattr(lex, kind))


def lexicon_plural(noun: str) -> str:
    if noun in lexicon.INVARIANT:  # "scissors": the same word
        return noun
    if noun.endswith(("s", "x", "ch", "sh")):
        return noun + "es"
    if noun.endswith("y") and noun[-2:-1] not in "aeiou":
        return noun[:-1] + "ies"
    if noun.endswith("fe"):
        return noun[:-2] + "ves"
    return noun + "s"


def _max_edits(word: str) -> int:
    return 1 if len(word) <= 5 else 2


def correct(word: str, next_word: str = "") -> str | None:
    """The vocabulary word a misspelt ``word`` stands for, or None (a known word, or no single nearest).

    Nearest by edit distance; candidates that are one word in two numbers ("mug", "mugs" for "mugg") are
    one candidate, in the number the typed word has. A word with at most one vowel may also be an
    abbreviation: the one target whose letters it keeps in order ("blks" -> blocks, "nxt" -> next).
    ``next_word``: the word after it; where that names a kind, of several nearest a colour or size is meant
    ("the blck cup": black, not block)."""
    known, targets = _vocabulary()
    if len(word) < 3 or word in known or not word.isalpha():
        return None
    for fewer in (re.sub(r"(.)\1{2,}", r"\1\1", word), re.sub(r"(.)\1{2,}", r"\1", word)):
        if fewer != word and fewer in targets:  # a key held down: "dolll", "boxxx"
            return fewer
    limit = _max_edits(word)
    found = process.extract(word, targets, scorer=OSA.distance, score_cutoff=limit, limit=12)
    if found:
        best = min(d for _, d, _ in found)
        nearest = [t for t, d, _ in found if d == best]
        if len({lexicon.singular(t) for t in nearest}) == 1:
            nearest = [_in_number_of(word, nearest)]
        if len(word) == 3 and (best > 1 or len(nearest[0]) < 4):
            return _abbreviation(word, targets)  # three letters: only an obvious slip of a longer word ("bol")
        if len(nearest) > 1:  # a letter left out is the likeliest slip ("frm": from, not fry)
            kept = [t for t in nearest if _keeps_in_order(word, t)]
            same_start = [t for t in nearest if t[0] == word[0]]
            attributes = [t for t in kept if t in attribute_words()]
            attributes = attributes if next_word and _names_kind(next_word) else []
            for group in (attributes, kept, same_start):
                if len({lexicon.singular(t) for t in group}) == 1:
                    return _in_number_of(word, group)
            return None
        return _in_number_of(word, [nearest[0], lexicon.singular(nearest[0])], limit)
    return _abbreviation(word, targets)


def _names_kind(word: str) -> bool:
    """``word`` (as typed, perhaps misspelt) names a kind of object: "cup", "cups", "cupp"."""
    k = load_knowledge()
    if k.noun([word]) is not None or k.noun([lexicon.singular(word)]) is not None:
        return True
    fixed = correct(word) if word.isalpha() else None
    return fixed is not None and k.noun([lexicon.singular(fixed)]) is not None


def _in_number_of(word: str, candidates: list[str], limit: int | None = None) -> str:
    """Of candidates naming one word, the singular unless the typed word ends in -s (within ``limit`` edits)."""
    plural = word.endswith("s")
    for c in candidates:
        if (c != lexicon.singular(c)) == plural and (limit is None or OSA.distance(word, c) <= limit):
            return c
    return candidates[0]


def _abbreviation(word: str, targets: tuple[str, ...]) -> str | None:
    if sum(ch in "aeiou" for ch in word) > 1:
        return None
    hits = [t for t in targets if t[0] == word[0] and len(t) > len(word) and _keeps_in_order(word, t)]
    hits = [t for t in hits if len(word) >= 0.6 * len(re.sub("[aeiou]", "", t))]
    if len({lexicon.singular(t) for t in hits}) != 1:
        return None
    return _in_number_of(word, sorted(hits, key=len))


def _keeps_in_order(short: str, long: str) -> bool:
    it = iter(long)
    return all(ch in it for ch in short)


def suggest(word: str) -> str | None:
    """A "did you mean" for a word the reader does not know: the nearest vocabulary word within 2 edits."""
    _, targets = _vocabulary()
    word = word.lower()
    found = process.extractOne(word, targets, scorer=OSA.distance, score_cutoff=2)
    return found[0] if found and found[0] != word else None


_TOKEN = re.compile(r"[a-z0-9]+(?:-[a-z0-9]+)*(?:'[a-z]+)?|->|[^\sa-z0-9]")


def _tokens(text: str) -> list[str]:
    return _TOKEN.findall(text)


def _join(tokens: list[str]) -> str:
    out = ""
    for t in tokens:
        if out and (t[0].isalnum() or t in ("(", "&", "-", "->")) and not out.endswith(("(", " ")):
            out += " "
        out += t
        if t in ("-", "->"):
            out += " "
    return re.sub(r"\s+", " ", out).strip()


def _words_of_tokens(tokens: list[str], corrections: dict[str, str]) -> list[str]:
    lex = lexicon.load()
    out: list[str] = []
    for i, t in enumerate(tokens):
        nxt = tokens[i + 1] if i + 1 < len(tokens) else ""
        start = not out or out[-1] in ".!?;:"
        if (
            t == "2"
            and nxt in ("the", "da", "teh", "a", "my", "your", "me", "us")
            and out
            and out[-1]
            not in (
                "exactly",
                "the",
            )
        ):
            out.append("to")  # "move the cup 2 the basket", "hand it 2 me"
            continue
        if t == "2" and nxt in ("close", "near", "far", "big", "small", "full", "heavy", "much", "many", "messy"):
            out.append("too")  # "its 2 close to the banana"
            continue
        if t == "4" and nxt in ("me", "u", "you", "us") and out and not out[-1].isdigit():
            out.append("for")  # "get it 4 me"
            continue
        if t == "its":
            if nxt in _ITS_IS:
                out.extend(["it", "is"])
            elif nxt in ("been", "got"):  # "its got something in it": it has got
                out.extend(["it", "has"])
            else:
                out.append("its")
            continue
        if t in ("id", "ill", "lets") and not start:
            out.append(t)
            continue
        if t in lex.texting and t not in ("a",):
            out.extend(lex.texting[t].split())
            continue
        if t in lex.contractions:
            out.extend(lex.contractions[t].split())
            continue
        stem, clitic = t.split("'", 1) if "'" in t else (t, None)
        if clitic is not None and stem in lex.texting and len(lex.texting[stem].split()) == 1:
            out.append(f"{lex.texting[stem]}'{clitic}")  # "ther's no banana": there's
            continue
        if t.endswith("'s") or t.endswith("'re") or t.endswith("'ll") or "'" in t:
            out.append(t)
            continue
        fixed = correct(t, next_word=nxt)
        if fixed is not None:
            corrections[t] = fixed
            out.append(fixed)
            continue
        out.append(t)
    return out


def typed_words(text: str) -> tuple[str, dict[str, str]]:
    """``text`` (lower case) with its texting forms, contractions and misspellings read, and the corrections
    made (typed word -> word read)."""
    corrections: dict[str, str] = {}
    return _join(_words_of_tokens(_tokens(text), corrections)), corrections
