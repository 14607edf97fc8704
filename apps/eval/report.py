"""``results.json`` and ``results.md`` from the episode records of one evaluation.

Rates are successes over episodes run: per task, per category (every trial of every task in it,
as the paper's "success rate by capability probe" table) and overall. Episodes not yet run (an
interrupted evaluation) are left out and reported as missing.
"""

from __future__ import annotations

import json
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from .scoring import FAILURE_MODE_TITLES, FAILURE_MODES
from .suite import EvalTask, category_order

CONDITION_TITLES = {
    "direct": "direct (π0.5 row)",
    "open_loop": "open loop (TiPToP row)",
    "agentic": "agentic (Pigey)",
}
PAPER_COLUMN_ORDER = ("direct", "open_loop", "agentic")


def column_order(conditions: Sequence[str]) -> list[str]:
    """The paper's column order (direct, open loop, agentic), then any other condition."""
    return [c for c in PAPER_COLUMN_ORDER if c in conditions] + [c for c in conditions if c not in PAPER_COLUMN_ORDER]


def _rate(successes: int, trials: int) -> float | None:
    return round(successes / trials, 4) if trials else None


def summarise(
    records: Sequence[Mapping[str, Any]],
    tasks: Sequence[EvalTask],
    conditions: Sequence[str],
    trials: int,
    *,
    reasoner: str,
    wall_s: float | None = None,
) -> dict[str, Any]:
    """The ``results.json`` object."""
    by_key = {(r["task"], r["condition"], r["trial"]): r for r in records}
    categories = category_order([t.category for t in tasks])
    out: dict[str, Any] = {
        "reasoner": reasoner,
        "trials": trials,
        "task_ids": [t.id for t in tasks],
        "generated_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "wall_s": None if wall_s is None else round(wall_s, 1),
        "conditions": {},
        "failure_modes": {m: {} for m in FAILURE_MODES},
        "perturbations": {},
        "failures": [
            {
                "task": r["task"],
                "condition": r["condition"],
                "trial": r["trial"],
                "final_status": r["final_status"],
                "failure_mode": r.get("failure_mode"),
                "failed_parts": r.get("predicate_failed_parts", []),
                "message": r.get("message"),
                "trace_dir": r.get("trace_dir"),
            }
            for r in sorted(records, key=lambda r: (r["condition"], r["trial"]))
            if not r["success"]
        ],
    }
    for cond in conditions:
        task_rows: dict[str, Any] = {}
        cat_rows: dict[str, dict[str, Any]] = {c: {"tasks": 0, "successes": 0, "trials": 0} for c in categories}
        modes = dict.fromkeys(FAILURE_MODES, 0)
        missing = 0
        for task in tasks:
            done = [by_key[k] for k in ((task.id, cond, i) for i in range(trials)) if k in by_key]
            missing += trials - len(done)
            successes = sum(1 for r in done if r["success"])
            task_rows[task.id] = {
                "successes": successes,
                "trials": len(done),
                "category": task.category,
                "success_rate": _rate(successes, len(done)),
            }
            cat = cat_rows[task.category]
            cat["tasks"] += 1
            cat["successes"] += successes
            cat["trials"] += len(done)
            for r in done:
                if not r["success"] and r.get("failure_mode") in modes:
                    modes[r["failure_mode"]] += 1
            if task.perturbations:
                fired = sum(1 for r in done if set(task.perturbations) <= set(r.get("perturbations_fired", [])))
                out["perturbations"].setdefault(task.id, {"declared": list(task.perturbations)})[cond] = {
                    "fired": fired,
                    "trials": len(done),
                }
        for cat in cat_rows.values():
            cat["success_rate"] = _rate(cat["successes"], cat["trials"])
        total_s = sum(t["successes"] for t in task_rows.values())
        total_n = sum(t["trials"] for t in task_rows.values())
        out["conditions"][cond] = {
            "success_rate": _rate(total_s, total_n),
            "successes": total_s,
            "episodes": total_n,
            "missing": missing,
            "tasks_solved": sum(1 for t in task_rows.values() if t["trials"] and t["successes"] == t["trials"]),
            "tasks": task_rows,
            "categories": cat_rows,
            "failure_modes": modes,
        }
        for m in FAILURE_MODES:
            out["failure_modes"][m][cond] = modes[m]
    return out


def _pct(rate: float | None) -> str:
    return "–" if rate is None else f"{100 * rate:.0f}"


def markdown(results: Mapping[str, Any], tasks: Sequence[EvalTask]) -> str:
    """``results.md``: per-task table, category x condition table, failure modes, perturbations."""
    conds = column_order(list(results["conditions"]))
    heads = [CONDITION_TITLES.get(c, c) for c in conds]
    lines = [
        "# Pigey evaluation",
        "",
        f"Reasoner `{results['reasoner']}`, {results['trials']} trial(s) per task and condition "
        f"(seed = trial index), {len(tasks)} task(s). Generated {results['generated_at']}"
        + (f", wall time {results['wall_s']:.0f} s." if results.get("wall_s") is not None else "."),
        "",
        'Scoring (paper, Appendix "Scoring Protocol"): binary; success = the episode ended `done` and the '
        "task's success predicate holds on the simulator's ground truth.",
        "",
    ]
    missing = {c: results["conditions"][c]["missing"] for c in conds if results["conditions"][c]["missing"]}
    if missing:
        lines += [f"**Incomplete**: episodes not yet run: {missing}. Rerun the same command to finish.", ""]

    lines += ["## Success rate by capability probe (%)", ""]
    lines += ["| Category | Tasks | " + " | ".join(heads) + " |", "|---|---:|" + "---:|" * len(conds)]
    first = results["conditions"][conds[0]]["categories"]
    for cat, row in first.items():
        cells = [_pct(results["conditions"][c]["categories"][cat]["success_rate"]) for c in conds]
        lines.append(f"| {cat} | {row['tasks']} | " + " | ".join(cells) + " |")
    overall = [_pct(results["conditions"][c]["success_rate"]) for c in conds]
    lines.append(f"| **Overall** | {len(tasks)} | " + " | ".join(f"**{v}**" for v in overall) + " |")
    lines.append("")

    lines += ["## Per task (successes / trials)", ""]
    lines += ["| ID | Category | Instruction | " + " | ".join(heads) + " |", "|---|---|---|" + "---:|" * len(conds)]
    for task in tasks:
        cells = []
        for c in conds:
            row = results["conditions"][c]["tasks"][task.id]
            cells.append(f"{row['successes']}/{row['trials']}")
        text = task.instruction if len(task.instruction) <= 70 else task.instruction[:67] + "..."
        lines.append(f"| {task.id} | {task.category} | {text.replace('|', '/')} | " + " | ".join(cells) + " |")
    solved = [f"{results['conditions'][c]['tasks_solved']}" for c in conds]
    lines.append("| | | **tasks solved in every trial** | " + " | ".join(solved) + " |")
    lines.append("")

    lines += [
        "## First-failure modes (counts of failed episodes)",
        "",
        "Classified from each failed episode's trace and the simulator's grasp events (rules: `apps/eval/scoring.py`).",
        "",
    ]
    lines += ["| First-failure mode | " + " | ".join(heads) + " |", "|---|" + "---:|" * len(conds)]
    for m in FAILURE_MODES:
        counts = [results["failure_modes"][m].get(c, 0) for c in conds]
        if m == "system error" and not any(counts):
            continue
        lines.append(f"| {FAILURE_MODE_TITLES[m]} | " + " | ".join(str(n) for n in counts) + " |")
    totals = [results["conditions"][c]["episodes"] - results["conditions"][c]["successes"] for c in conds]
    lines.append("| **Total failures** | " + " | ".join(f"**{n}**" for n in totals) + " |")
    lines.append("")

    if results["perturbations"]:
        lines += ["## Perturbations fired (episodes where every declared perturbation fired / trials)", ""]
        lines += ["| ID | Perturbation | " + " | ".join(heads) + " |", "|---|---|" + "---:|" * len(conds)]
        for task_id, row in results["perturbations"].items():
            cells = [f"{row[c]['fired']}/{row[c]['trials']}" if c in row else "–" for c in conds]
            lines.append(f"| {task_id} | {', '.join(row['declared'])} | " + " | ".join(cells) + " |")
        lines.append("")
    if results.get("failures"):
        lines += [
            "## Failed episodes",
            "",
            "| ID | Condition | Trial | Final status | First-failure mode | False parts of the predicate |",
            "|---|---|---:|---|---|---|",
        ]
        order = {t.id: i for i, t in enumerate(tasks)}
        for f in sorted(results["failures"], key=lambda f: (order.get(f["task"], 0), f["condition"], f["trial"])):
            parts = "; ".join(f"`{p}`" for p in f["failed_parts"]) or "–"
            lines.append(
                f"| {f['task']} | {f['condition']} | {f['trial']} | {f['final_status']} | {f['failure_mode']} | "
                f"{parts.replace('|', '/')} |"
            )
        lines.append("")
    return "\n".join(lines)


def write_results(out_dir: Path, results: Mapping[str, Any], tasks: Sequence[EvalTask]) -> tuple[Path, Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    json_path, md_path = out_dir / "results.json", out_dir / "results.md"
    json_path.write_text(json.dumps(results, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
    md_path.write_text(markdown(results, tasks), encoding="utf-8")
    return json_path, md_path
