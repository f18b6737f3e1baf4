"""The level map: top and side view of a corridor with its passage centres (map.png)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from passnav.core.figures import figure_png  # noqa: E402
from passnav.levels.model import Level  # noqa: E402


def level_map_png(level: Level) -> bytes:
    """Top view (x-y) and side view (x-z) of a level with its passage centres, like the
    paper's map figures. Returns PNG bytes."""
    c = level.corridor
    fig, (top, side) = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    for ax, (lo, hi), axis, label in (
        (top, (-c.width / 2, c.width / 2), "y", "top view: y (m)"),
        (side, (0.0, c.height), "z", "side view: z (m)"),
    ):
        ax.add_patch(Rectangle((0, lo), c.length, hi - lo, fill=False, lw=1.5, ec="0.3"))
        start = level.start.y if axis == "y" else level.start.z
        ax.add_patch(Rectangle((level.start.x - 0.15, start[0]), 0.3, start[1] - start[0],
                               color="tab:green", alpha=0.5, label="start region"))
        ax.axvline(level.exit_x, color="tab:red", ls="--", lw=1.2, label="exit line")
        xs, cs = [level.start.x], [sum(start) / 2]
        for i, w in enumerate(level.walls):
            p = w.passage
            centre = p.y if axis == "y" else p.z
            half = p.size / 2
            shade = str(w.appearance.shade)
            x0 = w.x - w.thickness / 2
            ax.add_patch(Rectangle((x0, lo), w.thickness, centre - half - lo, color=shade))
            ax.add_patch(Rectangle((x0, centre + half), w.thickness, hi - centre - half,
                                   color=shade))
            ax.plot(w.x, centre, "o" if p.shape == "sphere" else "s", color="tab:blue", ms=6,
                    label="passage centre" if i == 0 else None)
            ax.annotate(f"{i + 1}", (w.x, hi), textcoords="offset points", xytext=(0, 3),
                        ha="center", fontsize=8)
            xs.append(w.x)
            cs.append(centre)
        ax.plot(xs, cs, ":", color="tab:blue", lw=1)
        ax.set_ylabel(label)
        ax.set_ylim(lo - 0.3, hi + 0.5)
        ax.set_aspect("equal")
    side.set_xlabel("x along the corridor (m)")
    shapes = "/".join(sorted(level.shapes))
    top.set_title(f"{level.name}: {len(level.walls)} walls, {shapes} passages")
    top.legend(loc="upper right", fontsize=7, ncol=3)
    fig.tight_layout()
    return figure_png(fig)
