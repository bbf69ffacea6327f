"""Summaries of a comparison: per planner solved, failures and why, time p50/p95/max, cost, plan length
and gap to the best cost found; as a terminal table, markdown, CSV and JSON, and a coverage plot."""

from __future__ import annotations

import csv
import io
import json
from collections import Counter
from pathlib import Path
from typing import Any

from danli_plan.comparison.runner import Record
from danli_plan.files import atomic_write

COLUMNS = ("planner", "solved", "failed", "p50_s", "p95_s", "max_s", "mean_cost", "mean_length", "mean_gap_pct", "failures")


def _percentile(values: list[float], q: float) -> float | None:
    if not values:
        return None
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


DISAGREEMENT = "disagreement"
"""The status a claim of `unsolvable` gets in a report when another planner solved the same problem."""


def flag_disagreements(records: list[Record]) -> list[Record]:
    """The records with every `unsolvable` on a problem that another planner solved turned into a disagreement
    (status DISAGREEMENT, the message naming who solved it): a wrong answer, not a proof."""
    solvers: dict[str, list[str]] = {}
    for r in records:
        if r["status"] == "solved":
            solvers.setdefault(r["problem"], []).append(r["planner"])
    flagged = []
    for r in records:
        others = [p for p in solvers.get(r["problem"], []) if p != r["planner"]]
        if r["status"] == "unsolvable" and others:
            r = {**r, "status": DISAGREEMENT, "message": f"claims unsolvable, but {', '.join(sorted(others))} solved it ({r.get('message', '')})"}
        flagged.append(r)
    return flagged


def summarize(records: list[Record], planners: list[str]) -> list[dict[str, Any]]:
    """One row per planner, over the records of those planners (the latest record per task wins); a claim of
    `unsolvable` on a problem another planner solved counts as a disagreement."""
    latest = {(r["problem"], r["planner"]): r for r in flag_disagreements(records) if r["planner"] in planners}
    best: dict[str, float] = {}
    for r in latest.values():
        if r["status"] == "solved" and r["cost"] is not None:
            best[r["problem"]] = min(best.get(r["problem"], r["cost"]), r["cost"])
    rows = []
    for planner in planners:
        mine = [r for (_, p), r in latest.items() if p == planner]
        solved = [r for r in mine if r["status"] == "solved"]
        gaps = [100.0 * (r["cost"] - best[r["problem"]]) / best[r["problem"]] for r in solved if best.get(r["problem"])]
        reasons = Counter(r["status"] for r in mine if r["status"] != "solved")
        times = [r["time_s"] for r in mine]
        rows.append({
            "planner": planner, "solved": len(solved), "failed": len(mine) - len(solved),
            "p50_s": _percentile(times, 0.5), "p95_s": _percentile(times, 0.95), "max_s": max(times, default=None),
            "mean_cost": _mean([r["cost"] for r in solved]), "mean_length": _mean([r["length"] for r in solved]),
            "mean_gap_pct": _mean(gaps), "failures": ", ".join(f"{n} {s}" for s, n in reasons.most_common()),
        })
    return rows


def _mean(values: list[float]) -> float | None:
    return sum(values) / len(values) if values else None


def _cell(value: Any) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.3f}" if value < 10 else f"{value:.1f}"
    return str(value)


def table(rows: list[dict[str, Any]], markdown: bool = False) -> str:
    cells = [list(COLUMNS)] + [[_cell(row[c]) for c in COLUMNS] for row in rows]
    if markdown:
        lines = ["| " + " | ".join(cells[0]) + " |", "|" + "---|" * len(COLUMNS)]
        return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in cells[1:]]) + "\n"
    widths = [max(len(r[i]) for r in cells) for i in range(len(COLUMNS))]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=False)).rstrip() for r in cells) + "\n"


def failure_lines(records: list[Record], planners: list[str], limit: int = 20) -> list[str]:
    """The reasons of the failures, one line each (the first `limit`)."""
    failed = [r for r in flag_disagreements(records) if r["planner"] in planners and r["status"] != "solved"]
    lines = []
    for r in failed[:limit]:
        message = r.get("message", "")
        lines.append(f"{r['planner']} on {r['problem']}: {message if message.startswith(r['status']) else r['status'] + ': ' + message}")
    return lines


def write_reports(records: list[Record], planners: list[str], out: Path) -> list[Path]:
    """summary.{json,csv,md}, results.csv and coverage.png (when matplotlib is installed) in `out`."""
    rows = summarize(records, planners)
    atomic_write(out / "summary.json", json.dumps(rows, indent=1) + "\n")
    atomic_write(out / "summary.csv", _csv(rows, list(COLUMNS)))
    atomic_write(out / "summary.md", table(rows, markdown=True))
    fields = ["problem", "planner", "status", "time_s", "cost", "length", "kept", "total", "message"]
    atomic_write(out / "results.csv", _csv([{k: r.get(k) for k in fields} for r in flag_disagreements(records) if r["planner"] in planners], fields))
    written = [out / n for n in ("summary.json", "summary.csv", "summary.md", "results.csv")]
    plot = coverage_plot(records, planners, out / "coverage.png")
    return written + ([plot] if plot else [])


def _csv(rows: list[dict[str, Any]], fields: list[str]) -> str:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=fields)
    writer.writeheader()
    writer.writerows(rows)
    return buffer.getvalue()


def coverage_plot(records: list[Record], planners: list[str], path: Path) -> Path | None:
    """Problems solved within t seconds, per planner (log time axis); None without matplotlib."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    figure = coverage_figure(records, planners)
    tmp = path.with_suffix(".tmp.png")
    figure.savefig(tmp, dpi=120)
    plt.close(figure)
    tmp.replace(path)
    return path


def coverage_figure(records: list[Record], planners: list[str]) -> Any:
    """The coverage plot as a matplotlib figure: every planner in the legend with its solved count, so that a
    planner that solved nothing reads "0 solved", not "not run"."""
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    many = len(planners) > 6
    figure, axes = plt.subplots(figsize=(8.5, 4.5) if many else (6, 4))
    for i, planner in enumerate(planners):
        times = sorted(r["time_s"] for r in records if r["planner"] == planner and r["status"] == "solved")
        label = f"{planner} ({len(times)} solved)"
        style = ("-", "--", ":")[i // 10 % 3]  # the colour cycle has 10 colours
        if times:
            axes.step(times, range(1, len(times) + 1), where="post", label=label, linestyle=style)
        else:
            axes.plot([], [], label=label, linestyle=style)
    axes.set_xscale("log")
    axes.yaxis.set_major_locator(MaxNLocator(integer=True))
    axes.set_ylim(bottom=0)
    axes.set_xlabel("time per problem (s, compile + plan + validate)")
    axes.set_ylabel("problems solved")
    if many:
        axes.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize="small")
    else:
        axes.legend()
    axes.grid(True, alpha=0.3)
    figure.tight_layout()
    return figure
