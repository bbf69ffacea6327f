"""What the compiler did and why, for `danli plan --explain` and for tests."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field


@dataclass
class Explanation:
    """Decisions of the passes, in order: kept, pruned, added and excluded instances with reasons."""

    kept: dict[str, str] = field(default_factory=dict)
    pruned: dict[str, str] = field(default_factory=dict)
    dummies: dict[str, str] = field(default_factory=dict)
    excluded: dict[str, str] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)

    def keep(self, instance_id: str, reason: str) -> bool:
        """Record `instance_id` as kept; False when it already was (the first reason stays)."""
        if instance_id in self.kept:
            return False
        self.kept[instance_id] = reason
        return True

    def to_dict(self) -> dict[str, object]:
        return {"kept": self.kept, "pruned": self.pruned, "dummies": self.dummies,
                "excluded": self.excluded, "notes": self.notes}

    def render(self, classes: dict[str, str]) -> str:
        """Readable text: kept and added instances with reasons; pruned ones counted by class."""
        total = len(self.kept) + len(self.pruned)
        lines = [f"kept {len(self.kept)} of {total} instances"]
        lines += [f"  {i:<28} {why}" for i, why in self.kept.items()]
        if self.dummies:
            lines.append(f"added {len(self.dummies)} unobserved instance(s)")
            lines += [f"  {i:<28} {why}" for i, why in self.dummies.items()]
        if self.excluded:
            lines.append("not candidates (they already satisfy the subgoal, so another one is planned)")
            lines += [f"  {i:<28} {why}" for i, why in self.excluded.items()]
        if self.pruned:
            by_class = Counter(classes.get(i, "?") for i in self.pruned)
            lines.append(f"pruned {len(self.pruned)} instance(s) of classes no subgoal needs: "
                         + ", ".join(f"{c} x{n}" if n > 1 else c for c, n in sorted(by_class.items())))
        lines += [f"note: {n}" for n in self.notes]
        return "\n".join(lines)
