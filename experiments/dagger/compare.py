"""One comparison on the same episodes (seed 0, episodes 0-299 of each set: the first three
sets of 100): the teacher, the DAgger students, the fine-tuned student and the PPO-from-
scratch recipe, per seed, with env steps and training time (``train_min``: the sum of the
run's logged collection and update phases, wall clock, so it grows when runs share the
cores). Reads committed files only:

    docs/data/teachers/eval_3x100_teacher.json             the teacher (no training)
    docs/data/pilot/sSEED/eval_10x100.json                 the DAgger students (first 3 sets)
    docs/data/dagger/finetune_sSEED/eval_screen.json       PPO fine-tuning of a student
    docs/data/recipe/control_sSEED/eval_3x100.json         PPO from scratch (pilot_ppo)

    .venv/bin/python experiments/dagger/compare.py   # writes docs/data/pilot/comparison.*
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

from passnav.core.figures import figure_png
from passnav.core.files import atomic_write_bytes, table_csv

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "docs" / "data"
SETS = ("main", "gen1", "gen2", "heldout")


def first_sets(path: Path, sets: int = 3) -> dict[str, float]:
    """Success over the first ``sets`` sets of 100 of each level set in an eval JSON."""
    out = {}
    for r in json.loads(path.read_text())["results"]:
        rows = r["per_set"][:sets]
        if len(rows) == sets:
            out[r["levels"].split("/")[-1]] = sum(x["success"] for x in rows) / sets
    return out


def _metrics(path: Path) -> list[dict]:
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def rows() -> list[dict]:
    out = []
    teacher = DATA / "teachers" / "eval_3x100_teacher.json"
    if teacher.is_file():
        out.append({"pilot": "teacher (scripted, privileged)", "seed": "-", "env_steps": 0,
                    "train_min": 0.0, **first_sets(teacher)})
    for run in sorted((DATA / "pilot").glob("s[0-9]*")):
        ev = run / "eval_10x100.json"
        if not ev.is_file():
            continue
        m = _metrics(run / "metrics.csv")
        minutes = sum(float(x["collect_s"]) + float(x["fit_s"]) for x in m) / 60
        out.append({"pilot": "DAgger student (pilot preset)", "seed": run.name[1:],
                    "env_steps": int(m[-1]["global_step"]), "train_min": round(minutes, 1),
                    **first_sets(ev)})
    for run in sorted((DATA / "dagger").glob("finetune_s*")):
        m = _metrics(run / "metrics.csv")
        ppo_min = sum(float(x["rollout_s"]) + float(x["optimize_s"]) for x in m) / 60
        seed = run.name.rpartition("_s")[2]
        student = next((r for r in out if r["seed"] == seed and r["pilot"].startswith("DAgger")),
                       None)
        out.append({"pilot": "student + PPO fine-tuning", "seed": seed,
                    "env_steps": int(m[-1]["global_step"]) + (student or {}).get("env_steps", 0),
                    "train_min": round(ppo_min + (student or {}).get("train_min", 0.0), 1),
                    **first_sets(run / "eval_screen.json")})
    for run in sorted((DATA / "recipe").glob("control_s*")):
        m = _metrics(run / "metrics.csv")
        minutes = sum(float(x["rollout_s"]) + float(x["optimize_s"]) for x in m) / 60
        out.append({"pilot": "PPO from scratch (pilot_ppo)", "seed": run.name.rpartition("_s")[2],
                    "env_steps": int(float(m[-1]["global_step"])), "train_min": round(minutes, 1),
                    **first_sets(run / "eval_3x100.json")})
    return out


def markdown(table: list[dict]) -> str:
    lines = ["| pilot | seed | env steps | training min | " + " | ".join(SETS) + " |",
             "|---" * (4 + len(SETS)) + "|"]
    for r in table:
        cells = [f"{r[s]:.3f}" if s in r else "–" for s in SETS]
        lines.append(f"| {r['pilot']} | {r['seed']} | {r['env_steps']:,} | {r['train_min']} | "
                     + " | ".join(cells) + " |")
    return "\n".join(lines)


def figure(table: list[dict]) -> bytes:
    import matplotlib.pyplot as plt

    kinds = list(dict.fromkeys(r["pilot"] for r in table))
    fig, ax = plt.subplots(figsize=(8, 3.6))
    for j, s in enumerate(SETS):
        for i, kind in enumerate(kinds):
            vals = [r[s] for r in table if r["pilot"] == kind and s in r]
            x = j + (i - (len(kinds) - 1) / 2) * 0.18
            ax.plot([x] * len(vals), vals, "o", color=f"C{i}", alpha=0.8,
                    label=kind if j == 0 or (s == "gen1" and not any(
                        r["pilot"] == kind and "main" in r for r in table)) else None)
    ax.set_xticks(range(len(SETS)))
    ax.set_xticklabels(SETS)
    ax.set_ylabel("deterministic success (episodes 0-299)")
    ax.set_ylim(0, 1.02)
    ax.legend(fontsize=7, loc="lower left")
    ax.set_title("the same 300 episodes per set: each dot is one seed")
    fig.tight_layout()
    return figure_png(fig)


def main() -> None:
    table = rows()
    out = DATA / "pilot"
    atomic_write_bytes(out / "comparison.csv", table_csv(table))
    atomic_write_bytes(out / "comparison.json", json.dumps(table, indent=1).encode())
    atomic_write_bytes(out / "comparison.png", figure(table))
    print(markdown(table))


if __name__ == "__main__":
    main()
