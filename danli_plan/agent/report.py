"""The evaluation's report: SR, GC, PLW-SR and PLW-GC overall and per task (the paper's table), the failure
reasons of failed episodes, and the exceptions met and handled, from the JSONL records."""

from __future__ import annotations

from collections import Counter
from typing import Any

from danli_plan.agent.executor import FAILURE_CATEGORIES
from danli_plan.jobs import Record
from danli_plan.metrics import Aggregate, EpisodeScore, aggregate


def score_of(record: Record) -> EpisodeScore:
    return EpisodeScore(bool(record["success"]), record["init_total"], record["init_satisfied"], record["final_total"],
                        record["final_satisfied"], record["reference_length"], record["agent_length"])


def _metrics(scores: list[EpisodeScore]) -> dict[str, Any]:
    a: Aggregate = aggregate(scores)
    return {"episodes": a.episodes, "SR": round(100 * a.success_rate, 2), "GC": round(100 * a.goal_condition_rate, 2),
            "PLW-SR": round(100 * a.plw_success_rate, 2), "PLW-GC": round(100 * a.plw_goal_condition_rate, 2)}


def summarize(records: list[Record]) -> dict[str, Any]:
    """Everything the report prints, as a JSON-ready dict. Episodes that could not run count as failures
    with no goal condition met (their reference length from the record when known)."""
    scored = [r for r in records if "success" in r]
    errors = [r for r in records if "success" not in r]
    by_task: dict[str, list[EpisodeScore]] = {}
    for r in scored:
        by_task.setdefault(r["task"], []).append(score_of(r))
    failed = [r for r in scored if not r["success"]]
    reasons = Counter(r.get("failure") or "other" for r in failed)
    reasons.update({"other": len(errors)} if errors else {})
    met: Counter[str] = Counter()
    handled: Counter[str] = Counter()
    for r in scored:
        met.update(r.get("exceptions", {}))
        handled.update(r.get("handled", {}))
    times = [r["time_s"] for r in records if "time_s" in r]
    cpu = [r["cpu_s"] for r in records if "cpu_s" in r]
    return {
        "overall": _metrics([score_of(r) for r in scored]),
        "errors": [{"file": r.get("file"), "error": r.get("error")} for r in errors],
        "per_task": {task: _metrics(scores) for task, scores in sorted(by_task.items())},
        "failures": {c: reasons.get(c, 0) for c in FAILURE_CATEGORIES},
        "failed_episodes": len(failed) + len(errors),
        "exceptions": {k: {"met": met[k], "handled": handled[k]} for k in sorted(met)},
        "mean_episode_s": round(sum(times) / len(times), 3) if times else 0.0,
        "mean_episode_cpu_s": round(sum(cpu) / len(cpu), 3) if cpu else 0.0,
        **({"perception": perception_means(records)} if any("perception" in r for r in records) else {}),
    }


PERCEPTION_FIGURES = ("precision", "recall", "identity_switches", "relation_accuracy", "state_accuracy", "ms_per_frame")


def perception_means(records: list[Record]) -> dict[str, float]:
    """The mean over episodes of each figure of a perception from frames (identity switches per episode;
    the time per frame weighted by frames)."""
    figures = [r["perception"] for r in records if "perception" in r]
    means = {k: round(sum(float(f[k]) for f in figures) / len(figures), 4) for k in PERCEPTION_FIGURES if k != "ms_per_frame"}
    frames = sum(int(f["frames"]) for f in figures)
    means["ms_per_frame"] = round(sum(float(f["ms_per_frame"]) * int(f["frames"]) for f in figures) / frames, 3) if frames else 0.0
    seen = sum(int(f.get("frames_seen", f["frames"])) for f in figures)  # records before keyframes grounded every frame
    return {"episodes": len(figures), **means, "frames": frames, "frames_seen": seen}


def render(summary: dict[str, Any], title: str) -> str:
    """The report as text tables."""
    lines = [f"{title}: {summary['overall']['episodes']} episode(s)"]
    header = f"| {'task':<28} | {'N':>4} | {'SR':>6} | {'GC':>6} | {'PLW-SR':>6} | {'PLW-GC':>6} |"
    lines += [header, "|" + "|".join("-" * (len(c) + 0) for c in header.split("|")[1:-1]) + "|"]
    rows = [*summary["per_task"].items(), ("all", summary["overall"])]
    for name, m in rows:
        lines.append(f"| {name:<28} | {m['episodes']:>4} | {m['SR']:>6.2f} | {m['GC']:>6.2f} | {m['PLW-SR']:>6.2f} | {m['PLW-GC']:>6.2f} |")
    failed = summary["failed_episodes"]
    lines.append(f"failure reasons ({failed} failed episode(s)):")
    for category, count in summary["failures"].items():
        share = f"{100 * count / failed:5.1f}%" if failed else "    -"
        lines.append(f"  {category:<20} {count:>4}  {share}")
    if summary["exceptions"]:
        lines.append("exceptions met / handled by the agent:")
        for kind, c in summary["exceptions"].items():
            lines.append(f"  {kind:<20} {c['met']:>5} / {c['handled']:<5}")
    if "perception" in summary:
        p = summary["perception"]
        lines.append(f"perception ({p['episodes']} episode(s)): instance precision {p['precision']:.3f}, recall {p['recall']:.3f} "
                     f"(0.5 m), identity switches {p['identity_switches']:.1f} per episode, relation accuracy "
                     f"{p['relation_accuracy']:.3f}, state accuracy {p['state_accuracy']:.3f}, {p['ms_per_frame']:.1f} ms per frame, "
                     f"{p['frames']:,} of {p['frames_seen']:,} frames grounded")
    for error in summary["errors"][:5]:
        lines.append(f"could not run {error['file']}: {error['error']}")
    if len(summary["errors"]) > 5:
        lines.append(f"... and {len(summary['errors']) - 5} more episode(s) that could not run")
    return "\n".join(lines) + "\n"


def render_trace(record: Record) -> str:
    """One episode's trace as text: subgoals, plans, actions, exceptions, decisions, outcomes, then the scores."""
    lines = [f"episode {record.get('episode', record.get('file'))} ({record.get('task', '?')}), agent {record.get('settings')}"]
    for event in record.get("trace", []):
        kind = event["event"]
        if kind == "subgoal":
            lines.append(f"{'  clear first: ' if event['nested'] else 'subgoal '}{event['subgoal']}")
        elif kind == "plan":
            steps = "; ".join(event["steps"]) if event["steps"] else event["message"]
            lines.append(f"  plan {event['status']} in {event['time_s']:.2f} s: {steps}")
        elif kind == "action":
            target = f" {event['target']}" if event["target"] else ""
            result = "" if event["success"] else f"  FAILED: {event['reason']}"
            lines.append(f"    {event['step']:>4} {event['action']}{target}{result}")
        elif kind == "exception":
            lines.append(f"  ! {event['error']} ({event['action'] or 'planning'} {event['target'] or ''}): {event['detail']}")
        elif kind == "decision":
            path = ", ".join(f"{q} {'yes' if a else 'no'}" for q, a in event["path"])
            lines.append(f"  -> {event['strategy']}: {event['reason']} [{path}]")
        elif kind == "bound":
            lines.append(f"  ({event['subgoal']} means {event['bound']} here)")
        elif kind == "unbound":
            lines.append(f"  (trying {event['subgoal']} with any instance: {event['reason']})")
        elif kind == "found":
            lines.append(f"  found {event['instance']} for {event['searched']}")
        elif kind == "outcome":
            lines.append("  = achieved" if event["achieved"] else f"  = not achieved ({event['category']}): {event['reason']}")
        elif kind == "limit":
            lines.append(f"episode ended: {event['message']}")
    if "error" in record:
        lines.append(f"could not run: {record['error']}")
    else:
        score = score_of(record)
        lines.append(f"success {record['success']}, goal conditions {record['final_satisfied']}/{record['final_total']} "
                     f"(GC {100 * score.goal_condition_success:.1f}), {record['agent_length']} actions for a reference of "
                     f"{record['reference_length']} (PLW {score.path_length_weight:.2f}), {record['failed_actions']} failed"
                     + (f"; failure: {record['failure']}" if record.get("failure") else ""))
        lines += [f"  unmet: {line}" for line in record.get("unsatisfied", []) if not record["success"]]
        if "perception" in record:
            lines.append("perception: " + ", ".join(f"{k.replace('_', ' ')} {v}" for k, v in record["perception"].items()))
    if record.get("object_ids"):
        lines.append("TEACh objectIds: " + ", ".join(f"{ident} = {oid}" for ident, oid in record["object_ids"].items()))
    return "\n".join(lines) + "\n"
