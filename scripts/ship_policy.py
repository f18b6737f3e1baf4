"""Package a finished run as a shipped policy: policy.pt (weights, config, meta; no optimiser),
config.yaml, metrics.csv, training_curves.png and run.json (command, machine, wall-clock).

    .venv/bin/python scripts/ship_policy.py runs/paper_s2024 policies/paper_s2024 \
        --command "passnav train --out runs/paper_s2024 --envs 2"

Given several runs of one recipe (one seed each), it ships the one the seed rule picks
(``passnav.training.selection.pick_run``: the best last validation on the runs' own
validation corridors, drawn from the training stream; never an evaluation set), and
``{seed}`` in OUT is that seed. ``--pick-only`` prints the rule's figures and its pick and
ships nothing (it reads only config.yaml and metrics.csv, so it runs on published run
folders without weights). The DAgger pilot's three seeds::

    .venv/bin/python scripts/ship_policy.py --pick-only docs/data/pilot/s202[456]
    .venv/bin/python scripts/ship_policy.py runs/pilot/s202[456] policies/dagger_s{seed} \
        --command "passnav sweep --config experiments/dagger/confirm.yaml --out runs/pilot"
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import platform
import shutil
import time
from pathlib import Path

from passnav.rl.checkpoint import write_policy
from passnav.rl.formats import PASSNAV_CHECKPOINT
from passnav.rl.run_folder import RunFolder
from passnav.training.config import resolve_resume_config
from passnav.training.selection import TIE_BREAK_ROUNDS, pick_run


def pick(runs: list[Path]) -> tuple[int, Path]:
    """The seed rule on ``runs``: print each seed's figures and the pick; (seed, its run)."""
    seed, run, scores = pick_run(runs)
    print(f"seed  last validation  mean of the last {TIE_BREAK_ROUNDS}")
    for s, (last, tail) in scores.items():
        print(f"{s:<6}{last:<17.3f}{tail:.3f}" + ("  <- picked" if s == seed else ""))
    return seed, run


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("paths", type=Path, nargs="+", metavar="RUN [RUN ...] OUT",
                    help="the run folder(s), then the policy folder to write")
    ap.add_argument("--command", help="the exact command that made the run(s)")
    ap.add_argument("--pick-only", action="store_true",
                    help="every path is a run: print the seed rule's pick, ship nothing")
    args = ap.parse_args()
    if args.pick_only:
        pick(args.paths)
        return
    if len(args.paths) < 2 or not args.command:
        ap.error("give RUN [RUN ...] OUT and --command")
    *runs, out = args.paths
    seed, run = pick(runs) if len(runs) > 1 else (resolve_resume_config(runs[0]).run.seed,
                                                  runs[0])
    out = Path(str(out).format(seed=seed))
    folder = RunFolder(run)
    final = folder.final_policy(PASSNAV_CHECKPOINT.suffix)
    out.mkdir(parents=True, exist_ok=True)
    write_policy(final, out / "policy.pt")
    for path in (folder.config, folder.metrics, folder.curves):
        shutil.copy2(path, out / path.name)
    with folder.metrics.open() as fh:
        rows = list(csv.DictReader(fh))
    started = folder.config.stat().st_mtime
    info = {
        "command": args.command,
        "machine": f"{platform.platform()}, {os.cpu_count()} cores, CPU only",
        "date": time.strftime("%Y-%m-%d", time.gmtime(final.stat().st_mtime)),
        "wall_clock_min": round((final.stat().st_mtime - started) / 60, 1),
        "global_step": int(rows[-1]["global_step"]),
        "updates": len(rows),
        "final_rollout_success": float(rows[-1]["success_rate"]),
        "final_rollout_collision": float(rows[-1]["collision_rate"]),
    }
    (out / "run.json").write_text(json.dumps(info, indent=2) + "\n")
    print(json.dumps(info, indent=2))


if __name__ == "__main__":
    main()
