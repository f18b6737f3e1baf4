"""Success broken down by what a corridor looks like: its wall count, and whether its first
and last walls share a shade band (as in every 5-wall corridor of the default generator).

Both read the per-corridor figures of an evaluation (``summary["per_level"]`` of
:func:`passnav.evaluation.evaluate.evaluate`, ``{name: {"episodes": n, "success": rate}}``)
and the corridors' ``level.yaml`` files, and weight each corridor by its episodes; the
``*_markdown`` functions write their tables.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from functools import lru_cache
from pathlib import Path
from typing import Any

from passnav.levels.model import Level, load_level


@lru_cache(maxsize=1024)
def _level(path: Path) -> Level:
    """A corridor's level.yaml, read once for all the breakdowns of a report."""
    return load_level(path, check_files=False)


def _grouped(per_level: Mapping[str, Mapping[str, Any]], levels_dir: str | Path,
             key: Callable[[Level], str]) -> dict[str, float]:
    totals: dict[str, list[float]] = {}
    for name, row in per_level.items():
        group = key(_level(Path(levels_dir) / name))
        n = totals.setdefault(group, [0.0, 0.0])
        n[0] += row["success"] * row["episodes"]
        n[1] += row["episodes"]
    return {k: round(s / e, 4) for k, (s, e) in totals.items() if e}


def success_by_walls(per_level: Mapping[str, Mapping[str, Any]],
                     levels_dir: str | Path) -> dict[str, float]:
    """Episode-weighted success per wall count, ``{"3": rate, ...}`` in increasing order."""
    got = _grouped(per_level, levels_dir, lambda lv: str(len(lv.walls)))
    return {k: got[k] for k in sorted(got, key=int)}


def success_by_shade_pattern(per_level: Mapping[str, Mapping[str, Any]],
                             levels_dir: str | Path) -> dict[str, float]:
    """Episode-weighted success where the first and last walls share a shade band
    (``"same"``: dark-dark or light-light) and where they do not (``"different"``)."""
    def pattern(lv: Level) -> str:
        first, last = lv.walls[0].appearance.shade, lv.walls[-1].appearance.shade
        return "same" if (first > 0.5) == (last > 0.5) else "different"

    got = _grouped(per_level, levels_dir, pattern)
    return {k: got[k] for k in ("same", "different") if k in got}


#: Bins of :func:`success_by_narrowest_passage`, metres: [lo, hi).
PASSAGE_BINS = ((1.6, 1.7), (1.7, 1.8), (1.8, 2.0), (2.0, 2.5))


def success_by_narrowest_passage(per_level: Mapping[str, Mapping[str, Any]],
                                 levels_dir: str | Path) -> dict[str, float]:
    """Episode-weighted success by the corridor's narrowest passage, in
    :data:`PASSAGE_BINS` (``{"1.6-1.7": rate, ...}``; 2 m is the default generator's size)."""
    def narrowest(lv: Level) -> str:
        size = min(w.passage.size for w in lv.walls)
        return next((f"{lo:g}-{hi:g}" for lo, hi in PASSAGE_BINS if lo <= size < hi), "other")

    got = _grouped(per_level, levels_dir, narrowest)
    order = [f"{lo:g}-{hi:g}" for lo, hi in PASSAGE_BINS] + ["other"]
    return {k: got[k] for k in order if k in got}


def weak_corridors(per_level: dict, below: float = 0.8) -> dict:
    """How many corridors the seed flies below ``below``, of how many flown, and the worst
    three: name, success, and the wall most failures ended at (1-based)."""
    weak = sorted((v["success"], k) for k, v in per_level.items() if v["success"] < below)
    worst = []
    for rate, name in weak[:3]:
        fails = per_level[name]["failed_after_passages"]
        wall = int(max(fails, key=fails.get)) + 1 if fails else None
        worst.append({"level": name, "success": round(rate, 3), "fails_at_wall": wall})
    return {"flown": len(per_level), "below": below, "weak": len(weak), "worst": worst}


#: The breakdowns of :func:`breakdowns`, by name.
BREAKDOWNS = {"walls": success_by_walls, "shade_pattern": success_by_shade_pattern,
              "narrowest_passage": success_by_narrowest_passage}


def breakdowns(per_level: Mapping[str, Mapping[str, Any]],
               levels_dir: str | Path) -> dict[str, dict[str, float]]:
    """Every one of :data:`BREAKDOWNS`: ``{"walls": ..., "shade_pattern": ...,
    "narrowest_passage": ...}``."""
    return {name: by(per_level, levels_dir) for name, by in BREAKDOWNS.items()}


def weak_corridors_markdown(found: list[tuple[Any, str, dict]]) -> list[str]:
    """The Markdown lines of a table of :func:`weak_corridors` results, one per
    ``(seed, test, result)``."""
    lines = ["| seed | test | corridors below 0.8 | worst (success, wall most failures end at) |",
             "|---|---|---|---|"]
    for seed, test, c in found:
        worst = ", ".join(f"{w['level']} ({w['success']:.2f}, wall {w['fails_at_wall']})"
                          for w in c["worst"])
        lines.append(f"| {seed} | {test} | {c['weak']} of {c['flown']} | {worst or '–'} |")
    return lines


def breakdowns_markdown(test: str, found: list[tuple[str, dict[str, dict[str, float]]]]
                        ) -> list[str]:
    """The Markdown lines of two tables of :func:`breakdowns` of ``test``, a line per
    ``(row label, breakdowns)``: by walls (and shade pattern), then by narrowest passage."""
    counts = sorted({int(k) for _, b in found for k in b["walls"]})
    lines = ["", f"| {test} by walls | " + " | ".join(map(str, counts))
             + " | first & last wall same band | different |", "|---" * (len(counts) + 3) + "|"]
    for label, b in found:
        w, p = b["walls"], b["shade_pattern"]
        lines.append(f"| {label} | " + " | ".join(f"{w.get(str(c), math.nan):.2f}" for c in counts)
                     + f" | {p.get('same', math.nan):.2f} | {p.get('different', math.nan):.2f} |")
    bins = list(dict.fromkeys(k for _, b in found for k in b["narrowest_passage"]))
    lines += ["", f"| {test} by narrowest passage (m) | " + " | ".join(bins) + " |",
              "|---" * (len(bins) + 1) + "|"]
    for label, b in found:
        n = b["narrowest_passage"]
        lines.append(f"| {label} | " + " | ".join(f"{n.get(x, math.nan):.2f}" for x in bins) + " |")
    return lines
