"""Which seed to ship: picked on the training stream's validation, never on a held-out set;
and shipping it (``passnav ship``).

A held-out suite (``levels/heldout``, ``levels/heldout_wide``) measures a pilot; choosing the
seed that scores best there would make its figure a maximum over seeds, not a measurement.
The rule reads only the runs' own ``metrics.csv`` (validation corridors drawn from the
training stream and never trained on). :func:`ship_run` packages the picked run as a policy
folder.
"""

from __future__ import annotations

import csv
import json
import math
import os
import platform
import shutil
import time
from pathlib import Path
from typing import Any

from passnav.core.errors import PassnavError
from passnav.storage.run_folder import RunFolder
from passnav.training.curves import read_metrics

#: Validated rounds averaged for the first tie-break.
TIE_BREAK_ROUNDS = 4


def validation_scores(metrics_csv: str | Path) -> tuple[float, float]:
    """(the last validation's success, the mean of the last :data:`TIE_BREAK_ROUNDS`
    validations) of a DAgger run's ``metrics.csv`` (rounds without a validation skipped)."""
    values = [r["eval_success_rate"] for r in read_metrics(metrics_csv)
              if not math.isnan(r.get("eval_success_rate", math.nan))]
    if not values:
        raise ValueError(f"{metrics_csv}: no validated round")
    tail = values[-TIE_BREAK_ROUNDS:]
    return values[-1], sum(tail) / len(tail)


def pick_seed(runs: dict[int, str | Path]) -> int:
    """The seed to ship from ``{seed: metrics.csv}``: the highest last validation; ties go to
    the higher mean of the last validations, then to the lower seed."""
    if not runs:
        raise ValueError("pick_seed: no runs")
    scores = {seed: validation_scores(path) for seed, path in runs.items()}
    return min(scores, key=lambda s: (-scores[s][0], -scores[s][1], s))


def pick_run(run_dirs: list[str | Path]) -> tuple[int, Path, dict[int, tuple[float, float]]]:
    """The run to ship among ``run_dirs`` (run folders of one recipe, one seed each, as
    ``passnav train`` or a sweep writes them, or their published copies): ``(seed, folder,
    {seed: validation_scores})`` by :func:`pick_seed`. Each folder's seed is its recorded
    ``config.yaml``'s ``run.seed``; only its ``metrics.csv`` is read for the choice."""
    from passnav.training.config import resolve_resume_config

    folders: dict[int, Path] = {}
    for run in map(Path, run_dirs):
        seed = resolve_resume_config(run).run.seed
        if seed in folders:
            raise ValueError(f"{run} and {folders[seed]}: both are seed {seed}")
        folders[seed] = run
    seed = pick_seed({s: RunFolder(run).metrics for s, run in folders.items()})
    scores = {s: validation_scores(RunFolder(run).metrics) for s, run in sorted(folders.items())}
    return seed, folders[seed], scores


def ship_run(run: str | Path, out: str | Path, command: str) -> dict[str, Any]:
    """Package the finished run ``run`` as the policy folder ``out``: policy.pt (weights,
    config, meta; no optimiser), config.yaml, metrics.csv, training_curves.png and run.json
    (``command``, the exact command that made the run, the machine, the date, the
    wall-clock minutes, the steps, updates and final rollout figures). Returns run.json's
    content."""
    from passnav.rl.checkpoint import write_policy
    from passnav.rl.formats import PASSNAV_CHECKPOINT

    out = Path(out)
    folder = RunFolder(run)
    final = folder.final_policy(PASSNAV_CHECKPOINT.suffix)
    for path in (final, folder.config, folder.metrics, folder.curves):
        if not path.is_file():
            raise PassnavError(f"{path}: file not found (not a finished run)")
    out.mkdir(parents=True, exist_ok=True)
    write_policy(final, out / "policy.pt")
    for path in (folder.config, folder.metrics, folder.curves):
        shutil.copy2(path, out / path.name)
    with folder.metrics.open() as fh:
        rows = list(csv.DictReader(fh))
    started = folder.config.stat().st_mtime
    info = {
        "command": command,
        "machine": f"{platform.platform()}, {os.cpu_count()} cores, CPU only",
        "date": time.strftime("%Y-%m-%d", time.gmtime(final.stat().st_mtime)),
        "wall_clock_min": round((final.stat().st_mtime - started) / 60, 1),
        "global_step": int(rows[-1]["global_step"]),
        "updates": len(rows),
        "final_rollout_success": float(rows[-1]["success_rate"]),
        "final_rollout_collision": float(rows[-1]["collision_rate"]),
    }
    (out / "run.json").write_text(json.dumps(info, indent=2) + "\n")
    return info
