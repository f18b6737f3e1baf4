"""Copy the finished Table 2 runs into docs/data/table2_100k/ and tabulate them.

``passnav compare`` writes its table only when every row of its config has run; the 100k
rows take several sessions, and ``runs/`` is not committed. This copies each finished run's
``config.yaml``, ``metrics.csv``, ``result.json`` and ``training_curves.png`` (never a
checkpoint) to ``docs/data/table2_100k/per_run/<arm>/<run>/`` as soon as it exists, and writes
the table of everything copied so far (``per_run``, not ``runs``: the repository ignores
every ``runs/`` folder) (``compare.{json,csv,md}``, ``compare_curves.png``,
via :mod:`passnav.studies.compare`, and ``by_stack.png``: evaluation success by stack size
beside the paper's figures), one arm per compare output directory.

    python experiments/table2/collect.py runs/table2_paper runs/table2_offpolicy ...
"""

from __future__ import annotations

import io
import json
import shutil
import sys
from pathlib import Path

import numpy as np

from passnav.core.files import atomic_write_bytes
from passnav.studies.compare import aggregate, plot_curves, write_table

DEST = Path("docs/data/table2_100k")
FILES = ("config.yaml", "metrics.csv", "result.json", "training_curves.png", "train_time.json")
#: The paper's Table 2: rollout success at 100k steps, PPO by stack size and the baselines,
#: keyed by :func:`table_key`, in the paper's order.
PAPER = {1: 0.00, 2: 0.74, 3: 0.79, 4: 0.67, 5: 0.67, "SAC": 0.75, "TD3": 0.53, "DDPG": 0.40}
SETS = ("levels/main", "levels/gen1", "levels/gen2")


def committed_results() -> list[dict]:
    """The copied runs' results, rows named ``<arm>: <row>``, ``out`` at the copy (curves)."""
    results = []
    for result in sorted((DEST / "per_run").glob("*/*/result.json")):
        r = json.loads(result.read_text())
        r["row"] = f"{result.parent.parent.name}: {r['row']}"
        r["out"] = str(result.parent)
        results.append(r)
    return results


#: Compare output directories whose runs join another arm's folder: the off-policy recipe's
#: sweeps (issue 24) are the ``offpolicy`` rows; the first rows are ``offpolicy_shared_cnn``.
ARMS = {"offpolicy_sac": "offpolicy", "offpolicy_sac_ratio2": "offpolicy",
        "offpolicy_td3_ddpg_preact": "offpolicy"}


def collect(compare_dirs: list[Path]) -> list[dict]:
    for compare_dir in compare_dirs:
        arm = compare_dir.name.removeprefix("table2_")
        arm = ARMS.get(arm, arm)
        for run in sorted((compare_dir / "runs").glob("*")):
            result = run / "result.json"
            if not result.exists():
                continue  # still training (or never started)
            dest = DEST / "per_run" / arm / run.name
            dest.mkdir(parents=True, exist_ok=True)
            for name in FILES:
                if (run / name).exists():
                    shutil.copy2(run / name, dest / name)
    return committed_results()


def table_key(r: dict) -> int | str:
    """A run's column of the paper's Table 2: PPO's stack size, or the baseline's name."""
    return r["frame_stack"] if r["algo"] == "ppo" else r["algo"].upper()


def paper_value(r: dict) -> float | None:
    """The paper's rollout success for a run's row (None for rows it has not: depth)."""
    return PAPER.get(table_key(r)) if r["obs_mode"] == "gray" else None


def plot_by_stack(results: list[dict], out_png: Path) -> Path:
    """Evaluation success by stack size, one panel per PPO arm: a bar per set (main, gen1,
    gen2; the mean over seeds, each seed a dot), the final rollout success (mean over seeds)
    and the paper's rollout success at 100k; the off-policy rows beside the paper's."""
    from matplotlib.figure import Figure

    arms = ("paper", "pilot_ppo", "offpolicy")
    titles = {"paper": "paper preset (Table 1), trained on main",
              "pilot_ppo": "PPO recipe (pilot_ppo: PLR on generated corridors)",
              "offpolicy": "SAC, TD3, DDPG recipe (3 frames), on main"}
    fig = Figure(figsize=(14, 3.8), layout="constrained")
    axes = fig.subplots(1, 3, sharey=True, width_ratios=(5, 5, 4))
    for ax, arm in zip(axes, arms, strict=True):
        by_key: dict = {}
        for r in results:
            if r["row"].split(": ")[0] == arm and r["obs_mode"] == "gray":
                # PPO by stack size; an off-policy row by its name (SAC has two ratios)
                key = table_key(r) if r["algo"] == "ppo" else r["row"].split(": ")[1]
                by_key.setdefault(key, []).append(r)
        keys = [k for k in PAPER if k in by_key] + sorted(k for k in by_key if k not in PAPER)
        paper = [PAPER[k] if k in PAPER else paper_value(by_key[k][0]) for k in keys]
        x = np.arange(len(keys))
        for j, levels in enumerate(SETS):
            per_key = [[r["eval"][levels]["success_rate"] for r in by_key[k]] for k in keys]
            ax.bar(x + (j - 1) * 0.25, [np.mean(v) for v in per_key], 0.25,
                   label=levels.split("/")[-1] + " (eval)")
            for i, v in enumerate(per_key):
                ax.plot([x[i] + (j - 1) * 0.25] * len(v), v, "k.", ms=4)
        rollout = [np.mean([r["final_rollout_success"] for r in by_key[k]]) for k in keys]
        ax.plot(x, rollout, "s", color="0.4", mfc="none", label="final rollout success")
        ax.plot(x, paper, "D", color="crimson",
                label="paper: rollout success at 100k")
        ax.set_xticks(x, [f"{k} frame{'s' if k != 1 else ''}" if isinstance(k, int)
                          else k.replace("_", "\n") for k in keys], fontsize=8)
        seeds = sorted({r["seed"] for runs in by_key.values() for r in runs})
        ax.set_title(f"{titles[arm]}\nseeds {', '.join(map(str, seeds))}", fontsize=9)
        ax.set_ylim(0, 1.05)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("success rate")
    axes[0].legend(fontsize=7, loc="upper left")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    atomic_write_bytes(out_png, buf.getvalue())
    return out_png


#: The rows of the learning-speed figure: Table 2's PPO row (3 frames) in both PPO arms, and
#: every off-policy row; (arm, row name) -> label.
SPEED_ROWS = {("paper", "PPO-3"): "PPO, paper preset (3 frames)",
              ("pilot_ppo", "PPO-3"): "PPO recipe (3 frames, 2 env processes)",
              ("offpolicy", "SAC_ratio2"): "SAC, recipe, ratio 1/2",
              ("offpolicy", "SAC"): "SAC, recipe, ratio 1/4",
              ("offpolicy", "TD3_preact"): "TD3, recipe + pre-tanh penalty",
              ("offpolicy", "DDPG_preact"): "DDPG, recipe + pre-tanh penalty",
              ("offpolicy_shared_cnn", "SAC"): "SAC, shared CNN, ratio 1/16"}


def training_minutes(metrics_csv: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A run's (env steps, training minutes, rollout success) per metrics row; minutes are
    the logged throughput's integral, sum(steps between rows / steps_per_s), so periodic
    evaluations are left out (every run here ran beside one other run on the 2 cores)."""
    import csv

    rows = list(csv.DictReader(metrics_csv.open()))
    steps = np.array([float(r["global_step"]) for r in rows])
    rate = np.array([float(r["steps_per_s"]) for r in rows])
    success = np.array([float(r["success_rate"] or "nan") for r in rows])
    minutes = np.cumsum(np.diff(steps, prepend=0.0) / rate) / 60
    return steps, minutes, success


def plot_learning_speed(results: list[dict], out_png: Path) -> Path | None:
    """Rollout success against env steps and against training minutes on one core, every
    :data:`SPEED_ROWS` row in one figure (each seed a line; success smoothed over 3 rows)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(12, 4.2), layout="constrained")
    by_steps, by_minutes = fig.subplots(1, 2, sharey=True)
    drawn = 0
    for i, ((arm, name), label) in enumerate(SPEED_ROWS.items()):
        runs = [r for r in results if r["row"] == f"{arm}: {name}"]
        for k, r in enumerate(sorted(runs, key=lambda r: r["seed"])):
            steps, minutes, success = training_minutes(Path(r["out"]) / "metrics.csv")
            smooth = np.convolve(np.nan_to_num(success), np.ones(3) / 3, mode="same")
            kw = {"color": f"C{i}", "lw": 1.3, "label": label if k == 0 else None}
            by_steps.plot(steps / 1000, smooth, **kw)
            by_minutes.plot(minutes, smooth, **kw)
            drawn += 1
    if not drawn:
        return None
    by_steps.set_xlabel("env steps (k)")
    by_minutes.set_xlabel("training minutes on one core (logged throughput)")
    by_steps.set_ylabel("training-rollout success (3-row mean)")
    for ax in (by_steps, by_minutes):
        ax.grid(alpha=0.3)
        ax.set_ylim(0, 1.0)
    by_steps.legend(fontsize=7, loc="upper left")
    fig.suptitle("Table 2 rows at 100k env steps: learning against steps and against time "
                 "(levels/main; each seed a line)", fontsize=10)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    atomic_write_bytes(out_png, buf.getvalue())
    return out_png


def markdown_rows(results: list[dict]) -> list[str]:
    """The results.md table's rows: one per run (success mean over the 3 x 100 episodes, ±
    the std over the 3 sets), then per row with several seeds their mean and minimum."""
    by_row: dict[str, list[dict]] = {}
    for r in sorted(results, key=lambda r: (r["row"], r["seed"])):
        by_row.setdefault(r["row"], []).append(r)
    lines = []
    for row, runs in by_row.items():
        arm, name = row.split(": ", 1)
        for r in runs:
            cells = [f"{r['eval'][s]['success_rate']:.3f} ± "
                     f"{r['eval'][s]['success_std_over_sets']:.3f}" for s in SETS]
            lines.append(f"| {arm} | {name} | {r['seed']} | " + " | ".join(cells)
                         + f" | {r['final_rollout_success']:.3f} | "
                         + ("–" if paper_value(r) is None else f"{paper_value(r):.2f}") + " |")
        if len(runs) < 2:
            continue
        for label, fn in (("mean", np.mean), ("**min**", np.min)):
            cells = [f"{fn([r['eval'][s]['success_rate'] for r in runs]):.3f}" for s in SETS]
            lines.append(f"| {arm} | {name} | {label} of {len(runs)} | " + " | ".join(cells)
                         + f" | {fn([r['final_rollout_success'] for r in runs]):.3f} | |")
    return lines


def main() -> None:
    dirs = [Path(p) for p in sys.argv[1:]]
    if not dirs:
        raise SystemExit(__doc__)
    results = collect(dirs)
    if not results:
        raise SystemExit("no finished run yet")
    write_table(aggregate(results), DEST / "compare")
    plot_curves(results, DEST / "compare_curves.png")
    plot_by_stack(results, DEST / "by_stack.png")
    plot_learning_speed(results, DEST / "learning_speed.png")
    for r in results:
        ev = ", ".join(f"{Path(k).name} {v['success_rate']:.3f}" for k, v in r["eval"].items())
        print(f"{r['row']:24s} seed {r['seed']}  steps {r['steps']:>6}  {ev}")
    print("\nresults.md rows (arm | row | seed | main | gen1 | gen2 | final rollout | paper):")
    print("\n".join(markdown_rows(results)))


if __name__ == "__main__":
    main()
