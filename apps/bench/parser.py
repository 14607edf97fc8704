"""``pigey bench parser``: how long the offline reasoner takes to read an instruction into a goal.

Every instruction of the paraphrase batteries (``tests/paraphrases/battery_*.yaml``, cases and
refusals; not the blind ones waiting for their first run in ``tests/paraphrases/blind/``) is
parsed ``rounds`` times, interleaved instruction by instruction with its front end alone
(:func:`reader.read`: texting, spelling, corrections), the baseline measured in the same run, so
machine noise hits both alike. Knowledge, lexicon and dictionary are loaded before timing (as in
a running reasoner). Goal: a median parse of at most 5 ms.
"""

from __future__ import annotations

import os
import statistics
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
GOAL_MEDIAN_MS = 5.0


def _instructions() -> list[str]:
    files = sorted((ROOT / "tests" / "paraphrases").glob("battery_*.yaml"))
    texts: list[str] = []
    for path in files:
        data = yaml.safe_load(path.read_text())
        texts += [row["text"] for row in data.get("cases", [])] + [row["text"] for row in data.get("refuse", [])]
    return texts


def _percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(q * (len(ordered) - 1))))]


def run_parser_bench(rounds: int = 3) -> dict:
    os.environ.setdefault("PIGEY_EMBEDDINGS", "none")  # the keyword rules alone: no model in the timing
    # imported after that default is set, and only when this benchmark runs (start-up cost of `pigey bench`)
    from services.orchestrator.errors import ReasonerError
    from services.orchestrator.reasoners.instruction import parse
    from services.orchestrator.reasoners.reader import read

    texts = _instructions()
    if not texts:
        raise SystemExit(f"pigey bench parser: no battery files under {ROOT / 'tests' / 'paraphrases'}")
    for t in texts[:5]:  # load knowledge, lexicon and the dictionary before timing
        try:
            parse(t)
        except ReasonerError:
            pass
    parse_ms: list[float] = []
    read_ms: list[float] = []
    refused = 0
    for _ in range(rounds):
        for text in texts:
            t0 = time.perf_counter()
            read(text)
            t1 = time.perf_counter()
            try:
                parse(text)
            except ReasonerError:
                refused += 1
            t2 = time.perf_counter()
            read_ms.append((t1 - t0) * 1e3)
            parse_ms.append((t2 - t1) * 1e3)
    median = statistics.median(parse_ms)
    return {
        "benchmark": "parser",
        "instructions": len(texts),
        "rounds": rounds,
        "parse_median_ms": round(median, 3),
        "parse_p99_ms": round(_percentile(parse_ms, 0.99), 3),
        "parse_max_ms": round(max(parse_ms), 3),
        "baseline_read_median_ms": round(statistics.median(read_ms), 3),
        "baseline_read_p99_ms": round(_percentile(read_ms, 0.99), 3),
        "refused_fraction": round(refused / len(parse_ms), 4),
        "goal_median_ms": GOAL_MEDIAN_MS,
        "meets_goal": median <= GOAL_MEDIAN_MS,
    }
