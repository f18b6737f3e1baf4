"""Success by difficulty: how a pilot does as corridors get narrower, closer, longer, twistier.

Every evaluation reports it (``summary["by_difficulty"]`` of ``passnav eval``'s JSON, a table
with ``passnav eval --by``, a figure beside ``--out``), after FlightBench's difficulty metrics:
the figure to look at before trusting a pilot on one's own levels. Four measures of a
corridor, each read from its ``level.yaml``:

* ``passage``: its narrowest passage opening, m (:meth:`Passage.opening`: a sphere's hole
  is narrowest at the wall faces);
* ``spacing``: the closest centre-to-centre distance of two consecutive walls, m (one wall:
  no spacing, the bin ``single wall``);
* ``walls``: its number of walls;
* ``offset``: the largest (y, z) distance between the centres of consecutive passages, m
  (one wall: 0).

Each episode counts in its corridor's bin, so a bin's success is episode-weighted.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from passnav.core.files import atomic_write_bytes
from passnav.levels.model import Level, load_level

#: The bin edges of each measure ([lo, hi); the last bin is open above). ``walls`` has one bin
#: per count up to 15 (the most validation's default corridor length holds).
EDGES: dict[str, tuple[float, ...]] = {
    "passage": (0.6, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4),
    "spacing": (1.0, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0),
    "walls": tuple(float(n) for n in range(1, 16)),
    "offset": (0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0),
}
MEASURES = tuple(EDGES)
#: What each measure is, for tables and figures.
TITLES = {"passage": "narrowest passage opening, m", "spacing": "closest wall spacing, m",
          "walls": "walls", "offset": "largest offset between consecutive passages, m"}
SINGLE_WALL = "single wall"


def measures(level: Level) -> dict[str, float]:
    """The four difficulty measures of ``level`` (:meth:`Level.difficulty`)."""
    return level.difficulty()


@lru_cache(maxsize=4096)
def _level_measures(path: str) -> tuple[tuple[str, float], ...]:
    return tuple(measures(load_level(path, check_files=False)).items())


def bin_of(measure: str, value: float) -> tuple[str, float | None, float | None]:
    """``(label, lo, hi)`` of the bin of ``value`` (hi None: open above; lo None: below the
    first edge, or a one-wall corridor's spacing)."""
    if math.isnan(value):
        return SINGLE_WALL, None, None
    edges = EDGES[measure]
    if measure == "walls":
        n = int(value)
        return (str(n), float(n), float(n + 1)) if n < edges[-1] else (f"{n}+", edges[-1], None)
    if value < edges[0]:
        return f"<{edges[0]:.1f}", None, edges[0]
    for lo, hi in zip(edges, edges[1:]):
        if lo <= value < hi:
            return f"{lo:.1f}-{hi:.1f}", lo, hi
    return f"{edges[-1]:.1f}+", edges[-1], None


@dataclass
class _Tally:
    lo: float | None
    hi: float | None
    corridors: set
    episodes: int = 0
    successes: int = 0


def success_by_difficulty(outcomes: Iterable[tuple[str, bool]],
                          which: Sequence[str] = MEASURES) -> dict[str, list[dict[str, Any]]]:
    """Episode-weighted success per bin of each measure.

    Args:
        outcomes: ``(level directory, success)`` per episode.
        which: the measures to report (default all four).

    Returns:
        ``{measure: [{"bin", "lo", "hi", "corridors", "episodes", "success"}, ...]}``, bins in
        increasing order, only bins with episodes.
    """
    tallies: dict[str, dict[str, _Tally]] = {m: {} for m in which}
    for level, success in outcomes:
        values = dict(_level_measures(str(Path(level).resolve())))
        for m in which:
            label, lo, hi = bin_of(m, values[m])
            t = tallies[m].setdefault(label, _Tally(lo, hi, set()))
            t.corridors.add(str(level))
            t.episodes += 1
            t.successes += bool(success)

    def order(item):
        t = item[1]
        return (t.lo is not None, -math.inf if t.lo is None else t.lo)

    return {m: [{"bin": label, "lo": t.lo, "hi": t.hi, "corridors": len(t.corridors),
                 "episodes": t.episodes, "success": t.successes / t.episodes}
                for label, t in sorted(tallies[m].items(), key=order)]
            for m in which}


def bin_labels(reports: Iterable[dict[str, list[dict[str, Any]]]], measure: str) -> list[str]:
    """The bins of ``measure`` found in any of ``reports`` (``by_difficulty`` dicts), in
    increasing order."""
    lows: dict[str, float] = {}
    for by in reports:
        for row in by.get(measure, []):
            lows[row["bin"]] = -math.inf if row["lo"] is None else row["lo"]
    return sorted(lows, key=lambda b: (lows[b], b))


def plot_by_difficulty(reports: Sequence[tuple[str, dict[str, list[dict[str, Any]]]]],
                       out_png: str | Path) -> Path:
    """One figure: success per bin of each measure (a panel each), one bar group per
    evaluated level set (``reports``: ``(label, by_difficulty)``), with each bar's corridor
    count above it."""
    import matplotlib.pyplot as plt

    from passnav.core.figures import figure_png

    fig = plt.figure(figsize=(12, 8), layout="constrained")
    axes = fig.subplots(2, 2).flat
    width = 0.8 / max(len(reports), 1)
    for measure, ax in zip(MEASURES, axes):
        labels = bin_labels([by for _, by in reports], measure)
        for k, (name, by) in enumerate(reports):
            rows = {r["bin"]: r for r in by.get(measure, [])}
            present = [(i, b) for i, b in enumerate(labels) if b in rows]
            xs = [i + (k - (len(reports) - 1) / 2) * width for i, _ in present]
            bars = ax.bar(xs, [rows[b]["success"] for _, b in present], width=width, label=name)
            for bar, (_, b) in zip(bars, present):
                ax.annotate(str(rows[b]["corridors"]), (bar.get_x() + bar.get_width() / 2,
                            bar.get_height()), ha="center", va="bottom", fontsize=7)
        ax.set_xticks(range(len(labels)), labels, rotation=30, fontsize=8)
        ax.set(title=TITLES[measure], ylabel="success", ylim=(0, 1.12))
        ax.axhline(1.0, color="gray", lw=0.5)
        ax.grid(alpha=0.3, axis="y")
    if len(reports) > 1:
        fig.axes[0].legend(fontsize=8, loc="lower left")
    fig.suptitle("Success by difficulty (bar labels: corridors in the bin)")
    atomic_write_bytes(Path(out_png), figure_png(fig))
    return Path(out_png)
