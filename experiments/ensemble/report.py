"""The ensemble screen's table: single seed pilots of the recipe against the mean action of two
and of three of them, on the same episodes.

    .venv/bin/python experiments/ensemble/report.py    # writes docs/data/ensemble/summary.*

Reads the single pilots' committed evaluations (docs/data/recipe/control_sSEED/eval_3x100.json
and noise_3x100/robustness.json) and the screen's files in docs/data/ensemble/ (written by
the shell scripts that experiments/ensemble/study.yaml replaced, then copied there; a rerun of
the study writes per-condition files the report does not read yet). Every figure is a
deterministic evaluation with episode k seeded k: ``first100`` is episodes 0-99 (the first set
of the single pilots' 3 x 100), ``300`` is episodes 0-299 where all of them were flown. Writes
``summary.csv`` (a row per pilot, every column), ``summary.json`` and ``summary.png``; prints
docs/results.md's table.
"""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

from passnav.core.figures import figure_png
from passnav.core.files import write_summary
from passnav.evaluation.breakdown import success_by_narrowest_passage

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "docs" / "data" / "ensemble"
RECIPE = ROOT / "docs" / "data" / "recipe"
BEST = ROOT / "docs" / "data" / "best_checkpoint"  # was best_checkpoint/run.sh; recipe study now
SETS = ("main", "gen1", "gen2", "heldout")
NOISE = ("0.05", "0.1", "0.15")


def _by_set(results: list[dict]) -> dict[str, dict]:
    return {Path(r["levels"]).name: r for r in results}


def _read(path: Path) -> dict[str, dict]:
    return _by_set(json.loads(path.read_text())["results"])


def single_row(seed: int, recipe: Path = RECIPE) -> dict:
    """One recipe seed: success on episodes 0-99 and 0-299 of each set, and under noise."""
    run = recipe / f"control_s{seed}"
    ev = _read(run / "eval_3x100.json")
    row: dict = {"pilot": f"s{seed}", "kind": "final", "members": 1}
    for s in SETS:
        per = [p["success"] for p in ev[s]["per_set"]]
        row[f"{s}_first100"], row[f"{s}_300"] = per[0], round(sum(per) / len(per), 4)
    noise = json.loads((run / "noise_3x100" / "robustness.json").read_text())["results"]
    for r in noise:
        row[f"noise_{r['noise']:g}_first100"] = r["per_set"][0]["success"]
    row["heldout_narrow_300"] = _narrow(ev["heldout"]["per_level"])
    return row


def _narrow(per_level: dict) -> float | None:
    """Held-out success where the narrowest passage is below 1.7 m (all episodes given)."""
    got = success_by_narrowest_passage(per_level, ROOT / "levels" / "heldout")
    return next((v for k, v in got.items() if k.startswith("1.6")), None)


def _merged(a: dict, b: dict) -> dict:
    """The per-corridor figures of two evaluations of the same corridors, as one."""
    out = {}
    for name in sorted({*a, *b}):
        rows = [r for r in (a.get(name), b.get(name)) if r]
        n = sum(r["episodes"] for r in rows)
        out[name] = {"episodes": n, "success": sum(r["success"] * r["episodes"] for r in rows) / n}
    return out


def screen_row(row: dict, first: dict[str, dict], rest: dict[str, dict] | None = None) -> dict:
    """``row`` with the figures of one of this screen's evaluations: ``first`` (episodes 0-99,
    by set name) and, if given, ``rest`` (episodes 100-299) for the 0-299 columns."""
    for s in SETS:
        row[f"{s}_first100"] = first[s]["success"]
    row["heldout_narrow_first100"] = _narrow(first["heldout"]["per_level"])
    if rest:
        for s in SETS:
            a, b = first[s], rest[s]
            row[f"{s}_300"] = round((a["success"] * a["episodes"] + b["success"] * b["episodes"])
                                    / (a["episodes"] + b["episodes"]), 4)
        row["heldout_narrow_300"] = _narrow(_merged(first["heldout"]["per_level"],
                                                    rest["heldout"]["per_level"]))
    return row


def _rest(path: Path) -> dict[str, dict] | None:
    """Episodes 100-299 of an evaluation (``NAME_sets23.json`` beside it), if run."""
    more = path.with_name(f"{path.stem}_sets23.json")
    return _read(more) if more.exists() else None


def ensemble_rows(data: Path = DATA) -> list[dict]:
    """The pairs (episodes 0-99) and the three-seed ensemble (0-99 and 0-299, noise 0-99)."""
    rows = [screen_row({"pilot": f.stem.removeprefix("pair_").replace("_", "+"),
                        "kind": "seeds", "members": 2}, _read(f))
            for f in sorted(data.glob("pair_s*_s*.json"))]
    first = {**_read(data / "seeds3_sets.json"), **_read(data / "seeds3_heldout.json")}
    row = screen_row({"pilot": "s2024+s2025+s2026", "kind": "seeds", "members": 3}, first,
                     _rest(data / "seeds3.json"))
    for n in NOISE:
        f = data / f"seeds3_noise{n}.json"
        if f.exists():
            row[f"noise_{n}_first100"] = _read(f)["main"]["success"]
    return rows + [row]


def one_run_rows(data: Path = DATA, best: Path = BEST) -> list[dict]:
    """What one training run gives besides final.pt: its best.pt (chosen on 10 main episodes
    during training; episodes 0-99) and the mean action of its own checkpoints at 125k, 152k,
    176k and 200k steps (now experiments/ensemble/own_checkpoints.yaml), with a seed trained
    for this screen only (2027) alone."""
    rows = [screen_row({"pilot": f.stem.removeprefix("final_"), "kind": "final", "members": 1},
                       _read(f), _rest(f))
            for f in sorted(data.glob("final_s*.json")) if not f.stem.endswith("_sets23")]
    for f in sorted(best.glob("s*_sets.json")):
        seed = f.name.split("_")[0]
        ev = {name: {**r, "success": r["success"]["mean"]}  # `passnav eval` JSON: 1 set
              for name, r in {**_read(f), **_read(best / f"{seed}_heldout.json")}.items()}
        rows.append(screen_row({"pilot": f"{seed} best.pt", "kind": "best.pt", "members": 1},
                               ev))
    rows += [screen_row({"pilot": f"{f.stem.removeprefix('snapshots_')} own {_steps(f)}",
                         "kind": "own checkpoints", "members": 4}, _read(f), _rest(f))
             for f in sorted(data.glob("snapshots_s*.json")) if not f.stem.endswith("_sets23")]
    return rows


def _steps(path: Path) -> str:
    """The training steps of an own-checkpoint ensemble's members, e.g. "125k/152k/176k/200k"
    (snap_uN.pt is the copy after update N of 2048 steps; final.pt is 200k)."""
    def one(p: str) -> str:
        m = re.search(r"snap_u(\d+)\.pt$", p)
        return f"{round(int(m.group(1)) * 2048 / 1000)}k" if m else "200k"
    return "/".join(one(p) for p in json.loads(path.read_text())["meta"]["policies"])


def table(data: Path = DATA, recipe: Path = RECIPE, best: Path = BEST) -> list[dict]:
    seeds = sorted(int(p.name.rpartition("_s")[2]) for p in recipe.glob("control_s*"))
    return ([single_row(s, recipe) for s in seeds] + one_run_rows(data, best)
            + ensemble_rows(data))


#: Bar colours by kind of pilot (shades within a kind).
KIND_COLOURS = {"final": "Greys", "best.pt": "Oranges", "own checkpoints": "Greens",
                "seeds": "Blues"}


def markdown(rows: list[dict]) -> str:
    """docs/results.md's table: per set "episodes 0-99 (0-299 where flown)"."""
    cols = [*SETS, "heldout_narrow"]
    lines = ["| pilot | main | gen1 | gen2 | held-out | held-out, passage < 1.7 m |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        cells = []
        for c in cols:
            first, more = r.get(f"{c}_first100"), r.get(f"{c}_300")
            cell = "–" if first is None else f"{first:.2f}"
            cells.append(cell + (f" ({more:.3f})" if more is not None else ""))
        lines.append(f"| {r['pilot']} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def plot(rows: list[dict]) -> bytes:
    import matplotlib.pyplot as plt
    import numpy as np

    fig, ax = plt.subplots(figsize=(10, 4.2))
    width = 0.85 / len(rows)
    kinds = [r["kind"] for r in rows]
    for i, r in enumerate(rows):
        same = [j for j, k in enumerate(kinds) if k == r["kind"]]
        shade = 0.45 + 0.45 * (same.index(i) + 1) / len(same)
        colour = plt.get_cmap(KIND_COLOURS[r["kind"]])(shade)
        label = r["pilot"] if r["kind"] != "final" else f"{r['pilot']} (final, alone)"
        ax.bar(np.arange(len(SETS)) + i * width, [r[f"{s}_first100"] for s in SETS], width,
               label=label, color=colour, edgecolor="white", linewidth=0.3)
    ax.set_xticks(np.arange(len(SETS)) + 0.425 - width / 2)
    ax.set_xticklabels(["main", "gen1", "gen2", "held-out suite"])
    ax.axhline(0.97, color="k", lw=0.8, ls="--")
    ax.set_ylabel("success, episodes 0-99 (deterministic)")
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    ax.set_title("Mean action of several pilots vs each alone (dashed: 0.97)")
    fig.tight_layout()
    return figure_png(fig)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", type=Path, default=DATA)
    args = ap.parse_args(argv)
    rows = table(args.data)
    write_summary(args.data, rows, {"rows": rows}, {"summary.png": plot(rows)})
    print(markdown(rows))


if __name__ == "__main__":
    main()
