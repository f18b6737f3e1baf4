"""A confirmation table: every seed against the issue's bars, the mean and the minimum over
seeds, from the committed files of experiments/recipe/study.yaml in
docs/data/recipe/control_sSEED/ (eval_SETSx100.json, noise_SETSx100/robustness.json or the
study's eval_noise_N_SETSx100.json, metrics.csv), or, with ``--pilot``, of
experiments/dagger/confirm.yaml in docs/data/pilot/sSEED/ (also wind_tilt_SETSx100.json and
train_time.json; the teacher issue's bars).

    .venv/bin/python experiments/recipe/report.py          # writes docs/data/recipe/summary.*
    .venv/bin/python experiments/recipe/report.py --pilot  # writes docs/data/pilot/summary.*

Writes ``summary.csv`` (one row per seed), ``summary.json`` (rows, and per test the mean, the
minimum, the bar and whether the minimum meets it), ``summary.png`` (each seed per test, with
the bars) and ``curves.png`` (the seeds' training curves), and prints the tables as Markdown.
Every figure is a deterministic evaluation (seed 0: episode k uses seed k), mean over sets.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import re
from pathlib import Path

from passnav.core.figures import figure_png
from passnav.core.files import write_summary
from passnav.evaluation.breakdown import (
    success_by_narrowest_passage,
    success_by_shade_pattern,
    success_by_walls,
)

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "docs" / "data" / "recipe"
#: The issue's bars: test -> minimum success over seeds.
BARS = {"main": 0.97, "gen1": 0.97, "gen2": 0.97, "heldout": 0.95,
        "noise_0.05": 0.97, "noise_0.1": 0.96, "noise_0.15": 0.95}
#: The teacher issue's bars for the DAgger pilot (``--pilot``; heldout_wind_tilt: levels/heldout
#: with wind gusts 1.0 m/s^2 and camera tilt 0.1 rad per m/s^2).
PILOT_DATA = ROOT / "docs" / "data" / "pilot"
PILOT_BARS = {"main": 0.99, "gen1": 0.99, "gen2": 0.99, "heldout": 0.97,
              "noise_0.05": 0.98, "noise_0.1": 0.97, "noise_0.15": 0.96,
              "heldout_wind_tilt": 0.95}


def _sets(path: Path) -> int:
    return int(re.search(r"_(\d+)x100", str(path)).group(1))


def _by_sets(paths) -> list[Path]:
    """``.../*_SETSx100*`` evaluations, fewest sets first."""
    return sorted(paths, key=_sets)


def _largest(paths) -> Path | None:
    """The evaluation with the most sets among ``.../eval_SETSx100.json`` or
    ``.../noise_SETSx100/robustness.json``."""
    return max(paths, key=_sets, default=None)


def _noise_results(run: Path) -> list[dict]:
    """The image-noise evaluations of a run, each with its ``noise``: the largest
    ``noise_SETSx100/robustness.json`` (``passnav noise-test``), else a study's conditions
    ``eval_noise_LEVEL_SETSx100.json`` (``passnav sweep``; the level is in its meta)."""
    robustness = _largest(run.glob("noise_*x100/robustness.json"))
    if robustness is not None:
        return json.loads(robustness.read_text())["results"]
    by_noise: dict[float, Path] = {}  # noise level -> its evaluation with the most sets
    for path in _by_sets(run.glob("eval_noise_*x100.json")):
        by_noise[json.loads(path.read_text())["meta"]["noise"]] = path
    return [{**json.loads(p.read_text())["results"][0], "noise": n}
            for n, p in sorted(by_noise.items())]


def rows(data: Path = DATA) -> list[dict]:
    """One dict per seed: success mean/std and sets per test, steps, held-out breakdowns."""
    out = []
    for run in sorted(p for p in data.glob("*s[0-9]*") if p.is_dir()):
        name, seed = re.fullmatch(r"(.*?)_?s(\d+)", run.name).groups()
        row: dict = {"name": name, "seed": int(seed)}
        metrics = run / "metrics.csv"
        steps_at: dict[int, int] = {}  # update -> env steps after it
        if metrics.is_file():
            with metrics.open(newline="") as f:
                steps_at = {int(m["update"]): int(float(m["global_step"]))
                            for m in csv.DictReader(f)}
            row["steps"] = steps_at[max(steps_at)]
        ev = _largest(p for p in run.glob("eval_*x100.json")
                      if re.fullmatch(r"eval_\d+x100\.json", p.name))
        noise = _noise_results(run)
        if ev is None or not noise:
            continue
        for r in json.loads(ev.read_text())["results"]:
            key = r["levels"].split("/")[-1]
            row[f"{key}_success"], row[f"{key}_std"] = r["success"]["mean"], r["success"]["std"]
            row[f"{key}_sets"] = r["sets"]
            if "per_level" in r:
                row[f"{key}_corridors"] = weak_corridors(r["per_level"])
            if key == "heldout" and "per_level" in r:
                for by, breakdown in (("walls", success_by_walls),
                                      ("shade_pattern", success_by_shade_pattern),
                                      ("narrowest_passage", success_by_narrowest_passage)):
                    row[f"heldout_success_by_{by}"] = breakdown(r["per_level"], ROOT / r["levels"])
        for r in noise:  # levels/main at 5, 10, 15 %
            key = f"noise_{r['noise']:g}"
            row[f"{key}_success"], row[f"{key}_std"] = r["success"]["mean"], r["success"]["std"]
            row[f"{key}_sets"] = r["sets"]
        wind = _largest([*run.glob("wind_tilt_*x100.json"), *run.glob("eval_wind_tilt_*x100.json")])
        if wind is not None:
            r = json.loads(wind.read_text())["results"][0]
            row["heldout_wind_tilt_success"] = r["success"]["mean"]
            row["heldout_wind_tilt_std"], row["heldout_wind_tilt_sets"] = (r["success"]["std"],
                                                                           r["sets"])
        if (run / "train_time.json").is_file():
            cost = json.loads((run / "train_time.json").read_text())
            row["train_cpu_min"] = round((cost["train_cpu_s"] + cost["train_sys_s"]) / 60, 1)
            row["train_wall_min"] = round(cost["train_wall_s"] / 60, 1)
        snaps = heldout_over_training(run, steps_at)
        if snaps:
            row["heldout_over_training"] = snaps + [[row["steps"], row["heldout_success"]]]
        out.append(row)
    return out


def heldout_over_training(run: Path, steps_at: dict[int, int]) -> list[list[float]]:
    """``[[env steps, success], ...]`` of the checkpoints kept during training (1 x 100 on
    levels/heldout), by step: the study's ``eval_snap_uUPDATE.json`` (``run.snapshots``), or
    ``snapshots/snap_uUPDATE_heldout.json`` (the copies of last.pt the shell script this
    study replaced took); ``steps_at`` maps an update to the env steps after it."""
    found = {}
    for f in [*run.glob("snapshots/snap_u*_heldout.json"), *run.glob("eval_snap_u*.json")]:
        res = json.loads(f.read_text())["results"][0]
        update = int(re.search(r"snap_u(\d+)", f.name).group(1))
        found[update] = [steps_at[update], res["success"]["mean"]]
    return sorted(found.values())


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


def verdict(table: list[dict], bars: dict[str, float] = BARS) -> dict[str, dict]:
    """Per test: every seed's success, the mean, the minimum, the bar, and min >= bar."""
    out = {}
    for test, bar in bars.items():
        vals = [r[f"{test}_success"] for r in table if f"{test}_success" in r]
        if vals:
            out[test] = {"seeds": vals, "mean": sum(vals) / len(vals), "min": min(vals),
                         "bar": bar, "met": min(vals) >= bar}
    return out


def markdown(table: list[dict], summary: dict[str, dict]) -> str:
    tests = list(summary)
    lines = ["| seed | steps | " + " | ".join(tests) + " |", "|---" * (len(tests) + 2) + "|"]
    for r in table:
        lines.append(f"| {r['seed']} | {r.get('steps', 0):,} | " + " | ".join(
            f"{r[t + '_success']:.3f} ± {r[t + '_std']:.3f}" for t in tests) + " |")
    lines.append("| **mean** | | " + " | ".join(f"{summary[t]['mean']:.3f}" for t in tests) + " |")
    lines.append("| **min** | | " + " | ".join(f"**{summary[t]['min']:.3f}**" for t in tests)
                 + " |")
    lines.append("| bar | | " + " | ".join(f"≥ {summary[t]['bar']:.2f}" for t in tests) + " |")
    lines.append("| met | | " + " | ".join("yes" if summary[t]["met"] else "**no**"
                                             for t in tests) + " |")
    lines += ["", "| seed | set | corridors below 0.8 | worst (success, wall most failures end at) |",
              "|---|---|---|---|"]
    for r in table:
        for t in ("main", "gen1", "gen2", "heldout"):
            c = r.get(f"{t}_corridors")
            if c:
                worst = ", ".join(f"{w['level']} ({w['success']:.2f}, wall {w['fails_at_wall']})"
                                  for w in c["worst"])
                lines.append(f"| {r['seed']} | {t} | {c['weak']} of {c['flown']} | {worst or '–'} |")
    walled = [r for r in table if "heldout_success_by_walls" in r]
    if walled:
        counts = sorted({int(k) for r in walled for k in r["heldout_success_by_walls"]})
        lines += ["", "| held-out by walls | " + " | ".join(map(str, counts))
                  + " | first & last wall same band | different |",
                  "|---" * (len(counts) + 3) + "|"]
        for r in walled:
            w, p = r["heldout_success_by_walls"], r["heldout_success_by_shade_pattern"]
            lines.append(f"| seed {r['seed']} | " + " | ".join(
                f"{w.get(str(c), math.nan):.2f}" for c in counts)
                + f" | {p.get('same', math.nan):.2f} | {p.get('different', math.nan):.2f} |")
        bins = list(dict.fromkeys(k for r in walled for k in r["heldout_success_by_narrowest_passage"]))
        lines += ["", "| held-out by narrowest passage (m) | " + " | ".join(bins) + " |",
                  "|---" * (len(bins) + 1) + "|"]
        for r in walled:
            n = r["heldout_success_by_narrowest_passage"]
            lines.append(f"| seed {r['seed']} | "
                         + " | ".join(f"{n.get(b, math.nan):.2f}" for b in bins) + " |")
    return "\n".join(lines)


def figure(table: list[dict], summary: dict[str, dict], title: str = "the recipe") -> bytes:
    import matplotlib.pyplot as plt

    tests = list(summary)
    fig, ax = plt.subplots(figsize=(8, 3.6))
    for j, t in enumerate(tests):
        for i, r in enumerate(table):
            ax.plot(j + (i - (len(table) - 1) / 2) * 0.12, r[f"{t}_success"], "o",
                    color=f"C{i}", label=f"seed {r['seed']}" if j == 0 else None)
        ax.hlines(summary[t]["bar"], j - 0.35, j + 0.35, color="k", ls="--", lw=1,
                  label="bar (min over seeds)" if j == 0 else None)
    ax.set_xticks(range(len(tests)))
    ax.set_xticklabels([t.replace("noise_", "main, noise ").replace("_wind_tilt", "\nwind+tilt")
                        for t in tests], fontsize=8)
    ax.set_ylabel("deterministic success")
    ax.set_ylim(min(0.5, min(summary[t]["min"] for t in tests) - 0.05), 1.01)
    ax.set_title(f"{title}, every seed against the issue's bars")
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    return figure_png(fig)


def curves(data: Path, table: list[dict], pilot: bool = False) -> bytes:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.4), sharex=True)
    for i, r in enumerate(table):
        path = data / f"{r['name']}_s{r['seed']}" / "metrics.csv"
        if not path.is_file():
            continue
        with path.open(newline="") as f:
            m = list(csv.DictReader(f))
        steps = [float(x["global_step"]) for x in m]
        roll = [float(x["success_rate"] or "nan") for x in m]
        axes[0].plot(steps, roll, color=f"C{i}", lw=1, label=f"seed {r['seed']}")
        key = "val_success_rate" if "val_success_rate" in m[0] else "eval_success_rate"
        ev = [(float(x["global_step"]), float(x[key])) for x in m if x.get(key)]
        axes[1].plot(*zip(*ev), "o-", color=f"C{i}", lw=1, ms=3, label=f"seed {r['seed']}")
        if r.get("heldout_over_training"):
            axes[2].plot(*zip(*r["heldout_over_training"]), "s-", color=f"C{i}", lw=1, ms=4,
                         label=f"seed {r['seed']}")
    axes[0].set_title("rollout success (training levels)", fontsize=9)
    axes[2].set_title("levels/heldout during training (1 x 100; last: 3 x 100)", fontsize=9)
    axes[1].set_title("periodic eval, levels/main (10 episodes)" if not pilot else
                      "validation: 20 training-stream corridors", fontsize=9)
    for ax in axes:
        ax.set_xlabel("env steps")
        ax.set_ylim(0, 1.02)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    fig.tight_layout()
    return figure_png(fig)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", type=Path, default=None)
    ap.add_argument("--pilot", action="store_true",
                    help="the DAgger pilot's confirmation (docs/data/pilot, the teacher bars)")
    args = ap.parse_args(argv)
    data = args.data or (PILOT_DATA if args.pilot else DATA)
    table = rows(data)
    summary = verdict(table, PILOT_BARS if args.pilot else BARS)
    title = "the DAgger pilot" if args.pilot else "the recipe"
    write_summary(data, table, {"seeds": table, "tests": summary},
                  {"summary.png": figure(table, summary, title),
                   "curves.png": curves(data, table, args.pilot)})
    print(markdown(table, summary))


if __name__ == "__main__":
    main()
